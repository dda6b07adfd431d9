// Moving a solution's end within a goal region (shortenGoalEnd): against a brute-force oracle over
// the waypoints of a path round the box world's wall, point goals untouched, and in the planner
// (the moved end is a goal vertex of the graph and the reported cost is its path's).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "lesplan/core/goal_end_shortcut.h"
#include "lesplan/lesplan.h"
#include "lesplan/testing/test_problems.h"

namespace lesplan {
namespace {

using testing::state2;

const Registries& builtins() { return builtinRegistries(); }

/// X_goal = {x : x_0 >= edge} in the box world's square; sampleNear projects onto it
/// (x_0 raised to the edge), the exact nearest goal state.
class HalfPlaneGoal final : public Goal {
 public:
  explicit HalfPlaneGoal(double edge) : edge_(edge), representative_(state2(0.9, 0.9)) {}
  [[nodiscard]] const State& representative() const override { return representative_; }
  [[nodiscard]] bool isPointGoal() const override { return false; }
  [[nodiscard]] int dimension() const override { return 2; }

 protected:
  double doDistance(ConstStateRef x) const override { return std::max(0.0, edge_ - x[0]); }
  void doSample(Rng& rng, StateRef out) const override {
    out[0] = rng.uniform(edge_, 1.0);
    out[1] = rng.uniform(0.0, 1.0);
  }
  bool doSampleNear(ConstStateRef seed, Rng& /*rng*/, StateRef out) const override {
    out = seed;
    out[0] = std::max(seed[0], edge_);
    return true;
  }

 private:
  double edge_;
  State representative_;
};

/// The box world (wall x0 in [0.45, 0.55], x1 in [0, 0.7]) with the half-plane goal x0 >= 0.85.
std::unique_ptr<Environment> halfPlaneWorld() {
  auto env = testing::boxWorld(2);
  env->problem.goal = std::make_unique<HalfPlaneGoal>(0.85);
  return env;
}

TEST(GoalEnd, MovesTheEndToTheCheapestReachableGoalStateOfTheOracle) {
  const auto env = halfPlaneWorld();
  const Problem& p = env->problem;
  const auto checker = builtins().collision.create(env->defaultCollision, {}, *env);
  const RefinementContext context{p.space, *p.objective, *checker};
  // Round the wall: from below it, over its top, down to (0.9, 0.1).
  const std::vector<State> path{state2(0.1, 0.1), state2(0.35, 0.75), state2(0.6, 0.8),
                                state2(0.9, 0.1)};
  // Oracle: over the seeds (each edge's start and the points at k / kGoalEndSeedsPerEdge), the
  // cost along the path to the seed plus the straight way to its projection, where that segment
  // misses every box.
  double best = pathCost(*p.objective, path);
  State bestEnd;
  double prefix = 0.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    for (int k = 0; k < kGoalEndSeedsPerEdge; ++k) {
      const State seed = path[i] + (double(k) / kGoalEndSeedsPerEdge) * (path[i + 1] - path[i]);
      const State g = state2(std::max(seed[0], 0.85), seed[1]);
      const double through = prefix + (seed - path[i]).norm() + (g - seed).norm();
      if (testing::segmentMissesEveryBox(*env, seed, g) && through < best) {
        best = through;
        bestEnd = g;
      }
    }
    prefix += (path[i + 1] - path[i]).norm();
  }
  // (0.1, 0.1) sees the wall on its way; from (0.35, 0.75), above the wall, the way is free and
  // cheaper than from any later seed.
  ASSERT_EQ(bestEnd, state2(0.85, 0.75));
  std::vector<State> shortened = path;
  Rng rng(1);
  ASSERT_TRUE(shortenGoalEnd(shortened, *p.goal, context, rng, Deadline::never()));
  ASSERT_EQ(shortened.size(), 3u);
  EXPECT_EQ(shortened[1], path[1]);
  EXPECT_EQ(shortened.back(), state2(0.85, 0.75));
  EXPECT_NEAR(pathCost(*p.objective, shortened), best, 1e-12);
  // Once at the cheapest end, nothing is left to gain.
  EXPECT_FALSE(shortenGoalEnd(shortened, *p.goal, context, rng, Deadline::never()));
}

TEST(GoalEnd, PointGoalsAndRegionsWithoutALocalSearchKeepTheirEnd) {
  for (const auto goal : {testing::BoxWorldGoal::kState, testing::BoxWorldGoal::kRegion}) {
    const auto env = testing::boxWorld(2, goal);
    const Problem& p = env->problem;
    const auto checker = builtins().collision.create(env->defaultCollision, {}, *env);
    const RefinementContext context{p.space, *p.objective, *checker};
    std::vector<State> path{state2(0.1, 0.1), state2(0.6, 0.8), state2(0.9, 0.9)};
    Rng rng(3), untouched(3);
    EXPECT_FALSE(shortenGoalEnd(path, *p.goal, context, rng, Deadline::never()));
    EXPECT_EQ(path.back(), state2(0.9, 0.9));
    EXPECT_EQ(rng.nextU64(), untouched.nextU64());  // nothing drawn
  }
}

TEST(GoalEnd, ThePlannerKeepsTheMovedEndInItsGraph) {
  const auto env = halfPlaneWorld();
  PipelineSpec spec;
  spec.sampler = {"uniform", {}};
  spec.processing = {"rrt-sharp", {}};
  spec.refinement = {"reduce+partial-shortcut", {}};
  spec.refineShare = 1.0;
  spec.goalBias = 0.05;
  spec.seed = 2;
  const auto planner = buildPlanner(builtins(), *env, spec);
  Termination t;
  t.iterations = 600;
  const PlannerStats& s = planner->run(t);
  ASSERT_TRUE(std::isfinite(s.bestCost));
  EXPECT_GT(s.refinement.goalEndMoves, 0u);
  const std::vector<State> path = planner->solutionPath();
  EXPECT_TRUE(env->problem.goal->isSatisfied(path.back()));
  EXPECT_EQ(planner->graph().lmc(planner->bestGoalVertex()), s.bestCost);
  EXPECT_NEAR(planner->solutionPathCost(), s.bestCost, 1e-9 * s.bestCost);
  for (std::size_t i = 1; i < path.size(); ++i) {
    EXPECT_TRUE(testing::segmentMissesEveryBox(*env, path[i - 1], path[i])) << i;
  }
  // The way over the wall's top (0.5, 0.7) to the goal's edge is the optimum's shape: from
  // (0.1, 0.1) to the corner (0.45, 0.7), over the top to (0.55, 0.7), then straight to x0 = 0.85.
  const double optimum = std::hypot(0.35, 0.6) + 0.1 + 0.3;
  EXPECT_LT(s.bestCost, 1.1 * optimum);
  EXPECT_GE(s.bestCost, optimum - 1e-9);
}

}  // namespace
}  // namespace lesplan
