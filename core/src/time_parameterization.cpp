#include "lesplan/core/time_parameterization.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "time_parameterization_blend.h"

namespace lesplan {
namespace {

/// Directions whose cosine is at least this are one straight line (no stop between them).
constexpr double kCollinearCosine = 1.0 - 1e-9;
/// Grid points of resample() this close to a waypoint time are left out (seconds).
constexpr double kGridGap = 1e-6;

void requireLimits(const State& limit, Eigen::Index d, const std::string& what) {
  if (limit.size() != d) {
    throw Error(what + " has " + std::to_string(limit.size()) +
                " entries for a path of dimension " + std::to_string(d));
  }
  for (Eigen::Index i = 0; i < d; ++i) {
    if (!(std::isfinite(limit[i]) && limit[i] > 0)) {
      throw Error(what + "[" + std::to_string(i) + "] = " + std::to_string(limit[i]) +
                  " is not finite and > 0");
    }
  }
}

void requireScaling(double s, const std::string& what) {
  if (!(s > 0 && s <= 1)) throw Error(what + " must be in (0, 1], got " + std::to_string(s));
}

void requireInputs(const std::vector<State>& waypoints, const MotionLimits& limits) {
  if (waypoints.empty()) throw Error("time parameterisation: the path has no waypoint");
  const Eigen::Index d = waypoints.front().size();
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    requireFiniteState(waypoints[k], d, "time parameterisation: waypoint " + std::to_string(k));
  }
  requireLimits(limits.maxVelocity, d, "time parameterisation: maxVelocity");
  requireLimits(limits.maxAcceleration, d, "time parameterisation: maxAcceleration");
  requireScaling(limits.velocityScaling, "time parameterisation: velocity scaling");
  requireScaling(limits.accelerationScaling, "time parameterisation: acceleration scaling");
}

/// The peak path velocity of the rest-to-rest profile (below maxSpeed when it is not reached).
double peakSpeed(double length, double maxSpeed, double maxAcceleration) {
  return std::min(maxSpeed, std::sqrt(length * maxAcceleration));
}

/// The time at which the rest-to-rest profile over `length` has covered arc length s.
double timeAtArcLength(double s, double length, double maxSpeed, double maxAcceleration) {
  const double v = peakSpeed(length, maxSpeed, maxAcceleration);
  const double ramp = v / maxAcceleration;
  const double rampLength = 0.5 * v * ramp;
  const double total = restToRestDuration(length, maxSpeed, maxAcceleration);
  if (s <= rampLength) return std::sqrt(2.0 * std::max(s, 0.0) / maxAcceleration);
  if (s < length - rampLength) return ramp + (s - rampLength) / v;
  return total - std::sqrt(2.0 * std::max(length - s, 0.0) / maxAcceleration);
}

}  // namespace

double restToRestDuration(double length, double maxSpeed, double maxAcceleration) {
  if (!(length > 0)) return 0.0;
  if (length * maxAcceleration >= maxSpeed * maxSpeed) {
    return length / maxSpeed + maxSpeed / maxAcceleration;  // trapezoid: the limit is reached
  }
  return 2.0 * std::sqrt(length / maxAcceleration);  // triangle
}

Trajectory Trajectory::timeOptimal(const std::vector<State>& waypoints, const MotionLimits& limits,
                                   double maxDeviation) {
  requireInputs(waypoints, limits);
  if (!(maxDeviation >= 0) || !std::isfinite(maxDeviation)) {
    throw Error("time parameterisation: the blend deviation must be finite and >= 0, got " +
                std::to_string(maxDeviation));
  }
  Trajectory exact = exactPolyline(waypoints, limits);
  if (maxDeviation > 0) {
    Trajectory t;
    t.waypoints_ = waypoints;
    t.waypointTimes_.assign(waypoints.size(), 0.0);
    t.blendedCorner_.assign(waypoints.size(), false);
    t.blended_ =
        Blended::build(waypoints, limits, maxDeviation, t.blendedCorner_, t.waypointTimes_);
    // Blends are kept where they shorten the motion (planned kBlendLimitMargin below the limits,
    // a blend over a slight corner may not).
    if (t.blended_ && t.duration() < exact.duration()) {
      t.maxDeviation_ = maxDeviation;
      return t;
    }
  }
  return exact;
}

Trajectory Trajectory::exactPolyline(const std::vector<State>& waypoints,
                                     const MotionLimits& limits) {
  Trajectory t;
  t.waypoints_ = waypoints;
  t.waypointTimes_.assign(waypoints.size(), 0.0);
  t.blendedCorner_.assign(waypoints.size(), false);
  // Stops: the first waypoint, every corner, the last one; repeated waypoints are skipped.
  std::size_t first = 0;
  State direction;
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    const State step = waypoints[k] - waypoints[k - 1];
    const double n = step.norm();
    if (!(n > 0)) continue;
    const State u = step / n;
    if (direction.size() > 0 && u.dot(direction) < kCollinearCosine) {
      t.addSegment(first, k - 1, limits);
      first = k - 1;
    }
    direction = u;
  }
  t.addSegment(first, waypoints.size() - 1, limits);
  return t;
}

/// Appends the straight segment from waypoint `first` to waypoint `last` (the waypoints between
/// lie on it, in order) and sets the times of waypoints first+1 .. last.
void Trajectory::addSegment(std::size_t first, std::size_t last, const MotionLimits& limits) {
  const double start = waypointTimes_[first];
  Segment g;
  g.start = waypoints_[first];
  const State chord = waypoints_[last] - g.start;
  g.length = chord.norm();
  g.startTime = start;
  g.endWaypoint = last;
  if (!(g.length > 0)) {
    for (std::size_t k = first + 1; k <= last; ++k) waypointTimes_[k] = start;
    return;
  }
  g.direction = chord / g.length;
  g.maxSpeed = kInfinity;
  g.maxAcceleration = kInfinity;
  for (Eigen::Index i = 0; i < g.direction.size(); ++i) {
    const double c = std::abs(g.direction[i]);
    if (c == 0) continue;
    g.maxSpeed = std::min(g.maxSpeed, limits.velocityScaling * limits.maxVelocity[i] / c);
    g.maxAcceleration =
        std::min(g.maxAcceleration, limits.accelerationScaling * limits.maxAcceleration[i] / c);
  }
  g.duration = restToRestDuration(g.length, g.maxSpeed, g.maxAcceleration);
  double s = 0.0;
  for (std::size_t k = first + 1; k <= last; ++k) {
    s += (waypoints_[k] - waypoints_[k - 1]).norm();
    waypointTimes_[k] = k == last ? start + g.duration
                                  : start + timeAtArcLength(std::min(s, g.length), g.length,
                                                            g.maxSpeed, g.maxAcceleration);
  }
  segments_.push_back(std::move(g));
}

TrajectoryPoint Trajectory::sampleSegment(const Segment& g, double tau) const {
  const double a = g.maxAcceleration;
  const double v = peakSpeed(g.length, g.maxSpeed, a);
  const double ramp = v / a;
  double s = 0, sd = 0, sdd = 0;
  if (tau < ramp) {
    s = 0.5 * a * tau * tau, sd = a * tau, sdd = a;
  } else if (tau <= g.duration - ramp) {
    s = 0.5 * v * ramp + v * (tau - ramp), sd = v;
  } else {
    const double r = std::max(g.duration - tau, 0.0);
    s = g.length - 0.5 * a * r * r, sd = a * r, sdd = -a;
  }
  s = std::clamp(s, 0.0, g.length);
  TrajectoryPoint p;
  p.time = g.startTime + tau;
  p.position = g.start + s * g.direction;
  p.velocity = sd * g.direction;
  p.acceleration = sdd * g.direction;
  return p;
}

TrajectoryPoint Trajectory::sample(double t) const {
  t = std::clamp(t, 0.0, duration());
  const Eigen::Index d = waypoints_.front().size();
  if (blended_ && t < duration()) return blended_->sample(t);
  // The last segment starting at or before t; at its end (the trajectory's end) it is at rest.
  auto it = std::upper_bound(segments_.begin(), segments_.end(), t,
                             [](double x, const Segment& g) { return x < g.startTime; });
  if (it == segments_.begin() || t >= duration()) {
    TrajectoryPoint p;
    p.time = t;
    p.position = t >= duration() ? waypoints_.back() : waypoints_.front();
    p.velocity = State::Zero(d);
    p.acceleration = State::Zero(d);
    return p;
  }
  return sampleSegment(*std::prev(it), t - std::prev(it)->startTime);
}

std::vector<TrajectoryPoint> Trajectory::resample(double dt) const {
  if (!(dt > 0) || !std::isfinite(dt)) {
    throw Error("resample: dt must be finite and > 0, got " + std::to_string(dt));
  }
  std::vector<TrajectoryPoint> points;
  std::size_t next = 0;  // the next waypoint not yet emitted
  const auto emitWaypointsUpTo = [&](double t) {
    for (; next < waypoints_.size() && waypointTimes_[next] <= t; ++next) {
      if (!points.empty() && waypointTimes_[next] <= points.back().time) continue;  // repeated
      TrajectoryPoint p = sample(waypointTimes_[next]);
      p.time = waypointTimes_[next];
      if (onPath(next)) p.position = waypoints_[next];
      points.push_back(std::move(p));
    }
  };
  const double total = duration();
  for (std::size_t i = 1;; ++i) {
    const double t = static_cast<double>(i) * dt;
    if (t >= total) break;
    emitWaypointsUpTo(t + kGridGap);
    if (t - points.back().time < kGridGap) continue;
    if (next < waypoints_.size() && waypointTimes_[next] - t < kGridGap) continue;
    points.push_back(sample(t));
  }
  emitWaypointsUpTo(kInfinity);
  return points;
}

}  // namespace lesplan
