// Informed samples lie in the prolate hyperspheroid and are uniform there (fixed seeds).
#include "lesplan/samplers/informed_sampler.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lesplan/testing/constant_cost_objective.h"

namespace lesplan {
namespace {

/// A PlannerView over a start vertex only, with a chosen c_best.
struct ViewFixture {
  ViewFixture(State lower, State upper, State start, State goal, double bestCost)
      : space(std::move(lower), std::move(upper)),
        objective(static_cast<int>(start.size())),
        goalSet(goal, 0.0),
        graph(static_cast<int>(start.size())),
        startState(std::move(start)),
        best(bestCost) {
    graph.addVertex(startState);
  }
  PlannerView view() const {
    return PlannerView{space,       objective, goalSet,   graph, startState,
                       VertexId(0), {},        kNoVertex, best,  1.0};
  }
  RealVectorSpace space;
  PathLengthObjective objective;
  GoalState goalSet;
  ConnectivityGraph graph;
  State startState;
  double best;
};

/// Kolmogorov-Smirnov statistic of samples against U(0, 1).
double ksUniform(std::vector<double> u) {
  std::sort(u.begin(), u.end());
  double d = 0.0;
  const double n = static_cast<double>(u.size());
  for (std::size_t i = 0; i < u.size(); ++i) {
    d = std::max({d, (i + 1) / n - u[i], u[i] - i / n});
  }
  return d;
}

void expectUniformInHyperspheroid(int d, std::uint64_t seed) {
  State start = State::Constant(d, 4.0), goal = State::Constant(d, 6.0);
  goal[0] = 5.0;  // a direction that is not an axis
  const double cmin = (goal - start).norm();
  const double cbest = 1.3 * cmin;
  ViewFixture f(State::Constant(d, -100.0), State::Constant(d, 100.0), start, goal, cbest);
  InformedSampler sampler;
  const PlannerView view = f.view();
  sampler.setup(view);
  Rng rng(seed);
  State x(d);
  const int n = 20000;
  // Coordinates in the hyperspheroid's own frame: a1 along the foci, the rest orthonormal.
  const State a1 = (goal - start) / cmin;
  const State centre = 0.5 * (start + goal);
  const double r1 = cbest / 2.0, r2 = std::sqrt(cbest * cbest - cmin * cmin) / 2.0;
  std::vector<double> radialU, axialU;
  for (int i = 0; i < n; ++i) {
    sampler.sample(view, rng, x);
    ASSERT_LT((x - start).norm() + (x - goal).norm(), cbest);
    const State y = x - centre;
    const double along = y.dot(a1);
    const State perp = y - along * a1;
    // Map to the unit ball: ||z|| ^ d must be U(0,1) for a uniform ball sample.
    const double rz2 = (along / r1) * (along / r1) + perp.squaredNorm() / (r2 * r2);
    radialU.push_back(std::pow(std::sqrt(rz2), d));
    // The axial coordinate z1 of a uniform ball sample has a known CDF only in 1-D; use the
    // symmetry instead: sign of z1 is a fair coin.
    axialU.push_back(along > 0 ? 1.0 : 0.0);
  }
  // KS critical value at alpha = 0.001 for n = 20000 is about 1.95 / sqrt(n) = 0.0138.
  EXPECT_LT(ksUniform(radialU), 0.0138) << "d = " << d;
  double heads = 0;
  for (double a : axialU) heads += a;
  EXPECT_NEAR(heads / n, 0.5, 4.0 * 0.5 / std::sqrt(n)) << "d = " << d;
}

TEST(InformedSampler, UniformInTheHyperspheroid) {
  expectUniformInHyperspheroid(2, 1);
  expectUniformInHyperspheroid(3, 2);
  expectUniformInHyperspheroid(6, 3);
}

TEST(InformedSampler, QuadrantsOfTheEllipseAreEquallyLikely) {
  // In 2-D the four quadrants of the ellipse's own frame each hold a quarter of the area.
  State start(2), goal(2);
  start << 2.0, 2.0;
  goal << 6.0, 5.0;
  ViewFixture f(State::Constant(2, -50.0), State::Constant(2, 50.0), start, goal, 6.0);
  InformedSampler sampler;
  sampler.setup(f.view());
  Rng rng(4);
  State x(2);
  const State a1 = (goal - start).normalized();
  State a2(2);
  a2 << -a1[1], a1[0];
  int counts[4] = {};
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    sampler.sample(f.view(), rng, x);
    const State y = x - 0.5 * (start + goal);
    ++counts[(y.dot(a1) > 0 ? 1 : 0) + (y.dot(a2) > 0 ? 2 : 0)];
  }
  double chi2 = 0;
  for (int c : counts) chi2 += (c - n / 4.0) * (c - n / 4.0) / (n / 4.0);
  EXPECT_LT(chi2, 16.27);  // chi-square, 3 degrees of freedom, alpha = 0.001
}

TEST(InformedSampler, ClippedByTheBoundsAndUniformBeforeASolution) {
  State start = State::Constant(3, 1.0), goal = State::Constant(3, 9.0);
  ViewFixture f(State::Zero(3), State::Constant(3, 10.0), start, goal, 16.0);
  InformedSampler sampler;
  sampler.setup(f.view());
  Rng rng(6);
  State x(3);
  for (int i = 0; i < 5000; ++i) {
    sampler.sample(f.view(), rng, x);
    ASSERT_TRUE(f.space.contains(x));
    ASSERT_LT((x - start).norm() + (x - goal).norm(), 16.0);
  }
  f.best = kInfinity;
  double farthest = 0;
  for (int i = 0; i < 5000; ++i) {
    sampler.sample(f.view(), rng, x);
    farthest = std::max(farthest, (x - start).norm() + (x - goal).norm());
  }
  EXPECT_GT(farthest, 20.0);  // uniform in the box reaches far outside any small ellipse
}

// With C_min != 1 the informed set is {x : C_min (||x - x_s|| + ||x - x_g||) < c_best}: dividing
// c_best by C_min and multiplying by it differ. Every sample must lie in the set and the samples
// must reach its boundary, on both branches (the hyperspheroid when it is smaller than the
// bounds, box rejection when it is larger) and for C_min above and below 1.
// The informed set of a goal region is {x : ||x - x_start|| + dist(x, X_goal) < c / C_min}: with
// a goal ball of radius 2 around (9, 1) and c = 9, x = (5, 4) is in it (5 + (5 - 2) = 8), though
// its distances to start and goal centre sum to 10; x = (5, 6.5) is not (5.85 + 4.38 > 9).
TEST(InformedSampler, AGoalBallEntersTheInformedSetByItsDistance) {
  const State start = (State(2) << 1.0, 1.0).finished(), goal = (State(2) << 9.0, 1.0).finished();
  const RealVectorSpace space(State::Zero(2), State::Constant(2, 10.0));
  const PathLengthObjective objective(2);
  const GoalState goalSet(goal, 2.0);
  ConnectivityGraph graph(2);
  graph.addVertex(start);
  const double cbest = 9.0;
  const PlannerView view{space,       objective, goalSet,   graph, start,
                         VertexId(0), {},        kNoVertex, cbest, 1.0};
  InformedSampler sampler;
  sampler.setup(view);
  EXPECT_TRUE(sampler.inInformedSet(view, (State(2) << 5.0, 4.0).finished(), cbest));
  EXPECT_FALSE(sampler.inInformedSet(view, (State(2) << 5.0, 6.5).finished(), cbest));
}

TEST(InformedSampler, ScalesTheInformedSetByTheMinimumStateCost) {
  const State start = (State(2) << 4.0, 4.0).finished(), goal = (State(2) << 5.0, 6.0).finished();
  const double distance = (goal - start).norm();
  for (double cmin : {0.25, 4.0}) {
    // Transverse diameters c_best / C_min: 1.3 d (hyperspheroid), 12 (its area 102 > 100: box).
    for (double transverse : {1.3 * distance, 12.0}) {
      SCOPED_TRACE("C_min " + std::to_string(cmin) + ", transverse " + std::to_string(transverse));
      const double cbest = cmin * transverse;
      const RealVectorSpace space(State::Zero(2), State::Constant(2, 10.0));
      const testing::ConstantCostObjective objective(2, cmin);
      const GoalState goalSet(goal, 0.0);
      ConnectivityGraph graph(2);
      graph.addVertex(start);
      const PlannerView view{space,       objective, goalSet,   graph, start,
                             VertexId(0), {},        kNoVertex, cbest, 1.0};
      InformedSampler sampler;
      sampler.setup(view);
      const State axis = (goal - start) / distance, centre = 0.5 * (start + goal);
      EXPECT_TRUE(sampler.inInformedSet(view, centre + 0.49 * transverse * axis, cbest));
      EXPECT_FALSE(sampler.inInformedSet(view, centre + 0.51 * transverse * axis, cbest));
      Rng rng(11);
      State x(2);
      double largest = 0.0;
      for (int i = 0; i < 4000; ++i) {
        sampler.sample(view, rng, x);
        const double cost = cmin * ((x - start).norm() + (x - goal).norm());
        ASSERT_LT(cost, cbest) << "sample " << i;
        largest = std::max(largest, cost);
      }
      EXPECT_GT(largest, 0.97 * cbest) << "the samples do not fill the informed set";
      CounterList counters;
      sampler.counters(counters);
      for (const auto& [key, value] : counters) {
        if (key == "informed_fallbacks") {
          EXPECT_EQ(value, 0) << key;
        }
      }
    }
  }
}

}  // namespace
}  // namespace lesplan

// ---- The Halton sequence (uninformed=halton) ----

namespace lesplan {
namespace {

// Closed forms: the radical inverse mirrors the digits about the point.
TEST(HaltonSequence, RadicalInverseMirrorsTheDigits) {
  EXPECT_DOUBLE_EQ(radicalInverse(0, 3), 0.0);
  EXPECT_DOUBLE_EQ(radicalInverse(1, 3), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(radicalInverse(2, 3), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(radicalInverse(3, 3), 1.0 / 9.0);               // 10 in base 3 -> 0.01
  EXPECT_DOUBLE_EQ(radicalInverse(5, 3), 7.0 / 9.0);               // 12 -> 0.21
  EXPECT_DOUBLE_EQ(radicalInverse(7, 5), 2.0 / 5.0 + 1.0 / 25.0);  // 12 in base 5 -> 0.21
}

// Unshifted: VAMP's sequence, bases 3, 5, 7; the first 3^4 points fill each of the 81 strata of
// the first coordinate exactly once and the first 5^2 each of the 25 of the second (the
// low-discrepancy property a random sample lacks); every point lies in the box.
TEST(HaltonSequence, UnshiftedPointsStratifyEachCoordinate) {
  const RealVectorSpace space(State::Constant(3, -2.0), State::Constant(3, 2.0));
  HaltonSequence halton(3, false);
  Rng rng(1);
  State x(3);
  std::vector<int> first(81, 0), second(25, 0);
  for (int i = 1; i <= 81; ++i) {
    halton.next(space, rng, x);
    EXPECT_TRUE(space.contains(x)) << x.transpose();
    ++first[static_cast<std::size_t>(std::floor((x[0] + 2.0) / 4.0 * 81.0 + 1e-9))];
    if (i <= 25) ++second[static_cast<std::size_t>(std::floor((x[1] + 2.0) / 4.0 * 25.0 + 1e-9))];
  }
  EXPECT_TRUE(std::all_of(first.begin(), first.end(), [](int c) { return c == 1; }));
  EXPECT_TRUE(std::all_of(second.begin(), second.end(), [](int c) { return c == 1; }));
  EXPECT_EQ(halton.index(), 81u);
  EXPECT_THROW(HaltonSequence(65, true), Error);
}

// Shifted: a seed gives its own sequence, the same seed the same one.
TEST(HaltonSequence, TheShiftComesFromTheGenerator) {
  const RealVectorSpace space(State::Zero(2), State::Ones(2));
  auto points = [&](std::uint64_t seed) {
    HaltonSequence halton(2, true);
    Rng rng(seed);
    std::vector<State> out(5, State(2));
    for (State& x : out) halton.next(space, rng, x);
    return out;
  };
  EXPECT_EQ(points(3), points(3));
  EXPECT_NE(points(3), points(4));
}

namespace union_test {

/// A goal ball whose distance() is half the true one (a valid lower bound, not exact), like a
/// pose goal's workspace bound.
class LooseBall final : public Goal {
 public:
  LooseBall(State centre, double radius) : centre_(std::move(centre)), radius_(radius) {}
  [[nodiscard]] const State& representative() const override { return centre_; }
  [[nodiscard]] bool isPointGoal() const override { return false; }
  [[nodiscard]] int dimension() const override { return static_cast<int>(centre_.size()); }

 protected:
  bool doDistanceIsExact() const override { return false; }
  double doDistance(ConstStateRef x) const override {
    return std::max(0.0, (x - centre_).norm() - radius_) / 2.0;
  }
  void doSample(Rng&, StateRef out) const override { out = centre_; }

 private:
  State centre_;
  double radius_;
};

/// In 2-D, with the start (1, 5) and goal vertices (8, 5) and (6, 8) in [0, 10]^2 and c = 9,
/// the union of the two ellipses {||x - s|| + ||x - g_i|| < c}: the samples' shares in the first
/// ellipse only, the second only and both against the areas counted on a 1,000 x 1,000 grid.
void expectUniformOnTheUnion(const Goal& goal, InformedOptions options) {
  const State start = (State(2) << 1.0, 5.0).finished();
  const std::vector<State> foci = {(State(2) << 8.0, 5.0).finished(),
                                   (State(2) << 6.0, 8.0).finished()};
  const RealVectorSpace space(State::Zero(2), State::Constant(2, 10.0));
  const PathLengthObjective objective(2);
  ConnectivityGraph graph(2);
  graph.addVertex(start);
  std::vector<VertexId> goals;
  for (const State& g : foci) goals.push_back(graph.addVertex(g));
  const double c = 9.0;
  const PlannerView view{space,       objective, goal,     graph, start,
                         VertexId(0), goals,     goals[0], c,     1.0};
  const auto cell = [&](ConstStateRef x) {
    const double s = (x - start).norm();
    return (s + (x - foci[0]).norm() < c ? 1 : 0) + (s + (x - foci[1]).norm() < c ? 2 : 0);
  };
  double area[4] = {};
  State x(2);
  for (int i = 0; i < 1000; ++i) {
    for (int j = 0; j < 1000; ++j) {
      x << 0.005 + 0.01 * i, 0.005 + 0.01 * j;
      ++area[cell(x)];
    }
  }
  const double union_ = area[1] + area[2] + area[3];
  InformedSampler sampler(options);
  sampler.setup(view);
  Rng rng(21);
  double count[4] = {};
  const int n = 40000;
  for (int i = 0; i < n; ++i) {
    sampler.sample(view, rng, x);
    ASSERT_TRUE(space.contains(x));
    ++count[cell(x)];
  }
  EXPECT_EQ(count[0], 0) << "a sample outside both ellipses";
  for (int k = 1; k < 4; ++k) {
    // 4 standard deviations of a share of n samples.
    const double p = area[k] / union_;
    EXPECT_NEAR(count[k] / n, p, 4.0 * std::sqrt(p * (1 - p) / n)) << "part " << k;
  }
}

}  // namespace union_test

TEST(InformedSampler, GoalVertexFocusIsUniformOnTheUnionOfTheirEllipses) {
  const GoalStates goal({(State(2) << 8.0, 5.0).finished(), (State(2) << 6.0, 8.0).finished()},
                        0.0);
  InformedOptions options;
  options.regionFocus = RegionFocus::kGoalVertices;
  union_test::expectUniformOnTheUnion(goal, options);
}

TEST(InformedSampler, AutoFocusesOnGoalVerticesWhereTheDistanceIsABound) {
  const union_test::LooseBall goal((State(2) << 7.0, 6.5).finished(), 2.0);
  union_test::expectUniformOnTheUnion(goal, InformedOptions{});
}

TEST(InformedSampler, AutoKeepsTheDistanceWhereItIsExact) {
  // A goal ball of exact distance: the informed set reaches points outside both ellipses of the
  // goal vertices (x = (5, 2): 5 + dist to the ball around (7, 6.5) = 5 + 2.92 < 9, while
  // 5 + 3.6 and 5 + 6.08 are not below 9 with the goal vertices (8, 5) and (6, 8)).
  const State start = (State(2) << 1.0, 5.0).finished();
  const GoalStates goal({(State(2) << 7.0, 6.5).finished()}, 2.0);
  const RealVectorSpace space(State::Zero(2), State::Constant(2, 10.0));
  const PathLengthObjective objective(2);
  ConnectivityGraph graph(2);
  graph.addVertex(start);
  const std::vector<VertexId> goals = {graph.addVertex((State(2) << 8.0, 5.0).finished()),
                                       graph.addVertex((State(2) << 6.0, 8.0).finished())};
  const PlannerView view{space,       objective, goal,     graph, start,
                         VertexId(0), goals,     goals[0], 9.0,   1.0};
  InformedSampler sampler;
  sampler.setup(view);
  Rng rng(5);
  State x(2);
  int outside = 0;
  for (int i = 0; i < 20000; ++i) {
    sampler.sample(view, rng, x);
    const double s = (x - start).norm();
    if (s + (x - view.graph.state(goals[0])).norm() >= 9.0 &&
        s + (x - view.graph.state(goals[1])).norm() >= 9.0) {
      ++outside;
    }
  }
  EXPECT_GT(outside, 100) << "the admissible set was narrowed to the goal vertices";
}

}  // namespace
}  // namespace lesplan
