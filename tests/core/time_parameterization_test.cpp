#include "lesplan/core/time_parameterization.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lesplan/core/rng.h"

namespace lesplan {
namespace {

State vec(std::initializer_list<double> v) {
  State x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double e : v) x[i++] = e;
  return x;
}

MotionLimits limits(const State& v, const State& a, double vs = 1.0, double as = 1.0) {
  return MotionLimits{v, a, vs, as};
}

/// Distance from x to the polyline.
double distanceToPolyline(const std::vector<State>& path, const State& x) {
  double best = (x - path.front()).norm();
  for (std::size_t k = 1; k < path.size(); ++k) {
    const State d = path[k] - path[k - 1];
    const double n2 = d.squaredNorm();
    const double u = n2 > 0 ? std::clamp((x - path[k - 1]).dot(d) / n2, 0.0, 1.0) : 0.0;
    best = std::min(best, (x - (path[k - 1] + u * d)).norm());
  }
  return best;
}

/// Brute force: the duration of the fastest motion along the polyline at rest where the
/// direction changes, by a fine discretisation of s (n steps per segment) with the largest s_dot
/// reachable from both ends (forward and backward integration of |s_ddot| <= a under s_dot <= v,
/// the limits of the segment holding the step), integrated as dt = 2 ds / (s_dot_i + s_dot_i+1).
double bruteForceDuration(const std::vector<State>& path, const MotionLimits& l, int n) {
  struct Step {
    double ds, v, a;
    bool stopAfter;
  };
  std::vector<Step> steps;
  State previous;
  for (std::size_t k = 1; k < path.size(); ++k) {
    const State d = path[k] - path[k - 1];
    const double len = d.norm();
    if (!(len > 0)) continue;
    if (!steps.empty() && d.normalized().dot(previous) < 1 - 1e-9) steps.back().stopAfter = true;
    previous = d.normalized();
    double v = kInfinity, a = kInfinity;
    for (Eigen::Index i = 0; i < d.size(); ++i) {
      const double c = std::abs(d[i]) / len;
      if (c > 0) {
        v = std::min(v, l.velocityScaling * l.maxVelocity[i] / c);
        a = std::min(a, l.accelerationScaling * l.maxAcceleration[i] / c);
      }
    }
    for (int i = 0; i < n; ++i) steps.push_back({len / n, v, a, false});
  }
  if (steps.empty()) return 0;
  steps.back().stopAfter = true;
  const std::size_t m = steps.size();
  std::vector<double> fwd(m + 1, 0.0), bwd(m + 1, 0.0);
  for (std::size_t i = 0; i < m; ++i) {
    const Step& s = steps[i];
    fwd[i + 1] = s.stopAfter ? 0 : std::min(s.v, std::sqrt(fwd[i] * fwd[i] + 2 * s.a * s.ds));
  }
  for (std::size_t i = m; i-- > 0;) {
    const Step& s = steps[i];
    const bool stop = i == 0 || steps[i - 1].stopAfter;
    bwd[i] = stop ? 0 : std::min(s.v, std::sqrt(bwd[i + 1] * bwd[i + 1] + 2 * s.a * s.ds));
  }
  double total = 0;
  for (std::size_t i = 0; i < m; ++i) {
    const double s0 = std::min(fwd[i], bwd[i]), s1 = std::min(fwd[i + 1], bwd[i + 1]);
    total += 2 * steps[i].ds / (s0 + s1);
  }
  return total;
}

TEST(TimeParameterization, SingleSegmentTrapezoidClosedForm) {
  // One joint moving 2 rad with v = 1, a = 2: ramps of 0.5 s over 0.25 rad, cruise 1.5 s.
  const std::vector<State> path{vec({0, 0}), vec({2, 0})};
  const Trajectory t = Trajectory::timeOptimal(path, limits(vec({1, 1}), vec({2, 2})));
  EXPECT_NEAR(t.duration(), 2.0 / 1.0 + 1.0 / 2.0, 1e-12);
  EXPECT_NEAR(t.sample(0.25).velocity[0], 0.5, 1e-12);
  EXPECT_NEAR(t.sample(1.0).velocity[0], 1.0, 1e-12);
  EXPECT_NEAR(t.sample(1.0).position[0], 0.25 + 0.5, 1e-12);
  EXPECT_NEAR(t.sample(2.25).acceleration[0], -2.0, 1e-12);
}

TEST(TimeParameterization, SingleSegmentTriangleClosedForm) {
  // 0.1 rad with v = 1, a = 2: the velocity limit is not reached, T = 2 sqrt(L / a).
  const std::vector<State> path{vec({0}), vec({0.1})};
  const Trajectory t = Trajectory::timeOptimal(path, limits(vec({1}), vec({2})));
  EXPECT_NEAR(t.duration(), 2 * std::sqrt(0.1 / 2), 1e-12);
  EXPECT_NEAR(t.sample(t.duration() / 2).velocity[0], std::sqrt(0.1 * 2), 1e-12);
}

TEST(TimeParameterization, SlowestJointAndScalingBoundTheSegment) {
  // Both joints move 1 rad; joint 1 is the slower one (v 0.5, a 1). Scaling 0.5 and 0.25.
  const std::vector<State> path{vec({0, 0}), vec({1, 1})};
  const MotionLimits l = limits(vec({2, 0.5}), vec({4, 1}), 0.5, 0.25);
  const Trajectory t = Trajectory::timeOptimal(path, l);
  EXPECT_NEAR(t.duration(), restToRestDuration(1.0, 0.25, 0.25), 1e-12);  // per joint: L = 1
  EXPECT_NEAR(t.duration(), 1.0 / 0.25 + 0.25 / 0.25, 1e-12);
}

TEST(TimeParameterization, StopsAtCornersAndPassesCollinearWaypoints) {
  const std::vector<State> path{vec({0, 0}), vec({1, 0}), vec({2, 0}), vec({2, 1}), vec({2, 1})};
  const Trajectory t = Trajectory::timeOptimal(path, limits(vec({1, 1}), vec({1, 1})));
  // Segments [0, 2] (through the collinear waypoint 1) and [2, 3], each rest to rest.
  EXPECT_NEAR(t.duration(), restToRestDuration(2, 1, 1) + restToRestDuration(1, 1, 1), 1e-12);
  const std::vector<double>& w = t.waypointTimes();
  ASSERT_EQ(w.size(), 5u);
  EXPECT_NEAR(w[1], restToRestDuration(2, 1, 1) / 2, 1e-12);  // the middle, by symmetry
  EXPECT_GT(t.sample(w[1]).velocity.norm(), 0.5);             // not a stop
  EXPECT_NEAR(t.sample(w[2]).velocity.norm(), 0, 1e-12);      // a corner
  EXPECT_EQ(w[3], w[4]);
}

TEST(TimeParameterization, RandomPathsKeepLimitsAndPathAndMatchBruteForce) {
  Rng rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const int d = 1 + trial % 6;
    std::vector<State> path;
    const int n = 2 + trial % 5;
    for (int k = 0; k < n; ++k) {
      State x(d);
      for (int i = 0; i < d; ++i) x[i] = rng.uniform(-2.0, 2.0);
      path.push_back(x);
    }
    State v(d), a(d);
    for (int i = 0; i < d; ++i) v[i] = rng.uniform(0.2, 3.0), a[i] = rng.uniform(0.5, 10.0);
    const MotionLimits l = limits(v, a, rng.uniform(0.1, 1.0), rng.uniform(0.1, 1.0));
    const Trajectory t = Trajectory::timeOptimal(path, l);
    EXPECT_NEAR(t.duration(), bruteForceDuration(path, l, 20000), 1e-3 * t.duration());
    const int samples = 4000;
    TrajectoryPoint prev = t.sample(0);
    for (int j = 1; j <= samples; ++j) {
      const TrajectoryPoint p = t.sample(t.duration() * j / samples);
      for (int i = 0; i < d; ++i) {
        EXPECT_LE(std::abs(p.velocity[i]), l.velocityScaling * v[i] * (1 + 1e-9));
        EXPECT_LE(std::abs(p.acceleration[i]), l.accelerationScaling * a[i] * (1 + 1e-9));
      }
      EXPECT_LT(distanceToPolyline(path, p.position), 1e-9);
      // The same velocity two ways: the mean of the sampled velocities is the chord's slope.
      const double h = p.time - prev.time;
      EXPECT_LT(((p.position - prev.position) / h - 0.5 * (p.velocity + prev.velocity)).norm(),
                0.5 * l.accelerationScaling * a.maxCoeff() * h + 1e-6);
      prev = p;
    }
    EXPECT_LT((t.sample(t.duration()).position - path.back()).norm(), 1e-12);
  }
}

TEST(TimeParameterization, ResampleHitsEveryWaypointInIncreasingTime) {
  const std::vector<State> path{vec({0, 0}), vec({1, 0.5}), vec({1, 0.5}), vec({-1, 2})};
  const Trajectory t = Trajectory::timeOptimal(path, limits(vec({1, 2}), vec({3, 1})));
  const std::vector<TrajectoryPoint> pts = t.resample(0.1);
  ASSERT_GE(pts.size(), 3u);
  EXPECT_EQ(pts.front().time, 0.0);
  EXPECT_EQ(pts.back().time, t.duration());
  for (std::size_t i = 1; i < pts.size(); ++i) {
    EXPECT_GT(pts[i].time, pts[i - 1].time + 1e-7);
    EXPECT_LE(pts[i].time - pts[i - 1].time, 0.1 + 1e-12);
  }
  for (std::size_t k = 0; k < path.size(); ++k) {
    bool found = false;
    for (const TrajectoryPoint& p : pts) {
      found = found || (p.time == t.waypointTimes()[k] && p.position == path[k]);
    }
    EXPECT_TRUE(found) << "waypoint " << k;
  }
  EXPECT_EQ(pts.back().velocity.norm(), 0.0);
}

/// The largest ratio |q_dot_i| / limit_i and |q_ddot_i| / limit_i over `n` samples of `t`, and
/// the largest distance of a sample from the polyline.
struct SampledBounds {
  double velocity = 0, acceleration = 0, deviation = 0;
};
SampledBounds sampledBounds(const Trajectory& t, const std::vector<State>& path,
                            const MotionLimits& l, int n) {
  SampledBounds b;
  for (int j = 0; j <= n; ++j) {
    const TrajectoryPoint p = t.sample(t.duration() * j / n);
    for (Eigen::Index i = 0; i < p.position.size(); ++i) {
      b.velocity =
          std::max(b.velocity, std::abs(p.velocity[i]) / (l.velocityScaling * l.maxVelocity[i]));
      b.acceleration = std::max(b.acceleration, std::abs(p.acceleration[i]) /
                                                    (l.accelerationScaling * l.maxAcceleration[i]));
    }
    b.deviation = std::max(b.deviation, distanceToPolyline(path, p.position));
  }
  return b;
}

TEST(TimeParameterization, BlendsKeepLimitsAndDeviationAndAreFaster) {
  Rng rng(11);
  int blendedTrials = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const int d = 2 + trial % 6;
    std::vector<State> path;
    for (int k = 0; k < 3 + trial % 4; ++k) {
      State x(d);
      for (int i = 0; i < d; ++i) x[i] = rng.uniform(-2.0, 2.0);
      path.push_back(x);
    }
    State v(d), a(d);
    for (int i = 0; i < d; ++i) v[i] = rng.uniform(0.5, 3.0), a[i] = rng.uniform(0.5, 10.0);
    const MotionLimits l = limits(v, a, rng.uniform(0.3, 1.0), rng.uniform(0.3, 1.0));
    const double deviation = trial % 2 ? 0.05 : 0.3;
    const Trajectory exact = Trajectory::timeOptimal(path, l);
    const Trajectory blended = Trajectory::timeOptimal(path, l, deviation);
    blendedTrials += blended.maxDeviation() > 0;
    if (blended.maxDeviation() > 0) EXPECT_EQ(blended.maxDeviation(), deviation);
    EXPECT_LE(blended.duration(), exact.duration() * (1 + 1e-9));
    const SampledBounds b = sampledBounds(blended, path, l, 20000);
    // The limits hold at every sample (the blended profile is planned kBlendLimitMargin below).
    EXPECT_LE(b.velocity, 1.0) << "trial " << trial;
    EXPECT_LE(b.acceleration, 1.0) << "trial " << trial;
    EXPECT_LE(b.deviation, deviation + 1e-9) << "trial " << trial;
    EXPECT_LT((blended.sample(blended.duration()).position - path.back()).norm(), 1e-12);
    EXPECT_EQ(blended.sample(0).position, path.front());
    EXPECT_EQ(blended.onPath(1), blended.maxDeviation() == 0);
    EXPECT_TRUE(blended.onPath(0));
  }
  EXPECT_GE(blendedTrials, 15);
}

// A blend too small to make up for its lowered limits (kBlendLimitMargin) is not used: the
// trajectory is then the exact polyline's; a larger one is, and is faster.
TEST(TimeParameterization, BlendsAreUsedOnlyWhereTheyShortenTheMotion) {
  const std::vector<State> path{vec({0, 0}), vec({1, 0}), vec({1, 1}), vec({2, 1.5})};
  const MotionLimits l = limits(vec({1, 1}), vec({2, 2}));
  const Trajectory exact = Trajectory::timeOptimal(path, l);
  const Trajectory tiny = Trajectory::timeOptimal(path, l, 1e-7);
  EXPECT_EQ(tiny.maxDeviation(), 0.0);
  EXPECT_EQ(tiny.duration(), exact.duration());
  const Trajectory blended = Trajectory::timeOptimal(path, l, 0.1);
  EXPECT_EQ(blended.maxDeviation(), 0.1);
  EXPECT_LT(blended.duration(), exact.duration());
}

// A right angle from +x to +y with equal limits: on the arc (radius r) the limit curve is
// s_dot^2 <= a r (sin(theta) + cos(theta)) (theta the angle along it), a r at its ends, so the
// path velocity where the arc starts is sqrt(a r) when the legs are long enough to reach it.
TEST(TimeParameterization, RightAngleBlendEntersAtTheCurvatureLimit) {
  const double a = 2.0, deviation = 0.1;
  const std::vector<State> path{vec({0, 0}), vec({5, 0}), vec({5, 5})};
  const Trajectory t = Trajectory::timeOptimal(path, limits(vec({10, 10}), vec({a, a})), deviation);
  const double half = std::acos(-1.0) / 4;
  const double l = deviation * std::sin(half) / (1 - std::cos(half));
  const double r = l / std::tan(half);
  double entry = -1;
  for (int j = 1; j <= 200000 && entry < 0; ++j) {
    const TrajectoryPoint p = t.sample(t.duration() * j / 200000);
    if (p.position[0] >= 5 - l) entry = p.velocity.norm();
  }
  const double planned = (1 - Trajectory::kBlendLimitMargin) * a;  // see kBlendLimitMargin
  EXPECT_NEAR(entry, std::sqrt(planned * r), 2e-3 * std::sqrt(planned * r));
}

TEST(TimeParameterization, DegenerateAndInvalidInputs) {
  const Trajectory still = Trajectory::timeOptimal({vec({1, 2})}, limits(vec({1, 1}), vec({1, 1})));
  EXPECT_EQ(still.duration(), 0.0);
  EXPECT_EQ(still.resample(0.1).size(), 1u);
  EXPECT_THROW((void)Trajectory::timeOptimal({}, limits(vec({1}), vec({1}))), Error);
  EXPECT_THROW((void)Trajectory::timeOptimal({vec({0}), vec({1})}, limits(vec({0}), vec({1}))),
               Error);
  EXPECT_THROW((void)Trajectory::timeOptimal({vec({0}), vec({1})}, limits(vec({1}), vec({1, 1}))),
               Error);
  EXPECT_THROW((void)Trajectory::timeOptimal({vec({0}), vec({1})}, limits(vec({1}), vec({1}), 1.5)),
               Error);
  EXPECT_THROW((void)still.resample(0.0), Error);
}

}  // namespace
}  // namespace lesplan
