// Refinement oracles (a zig-zag shortcuts to the straight line; relax lowers a cost-map path's
// exact cost) and its integration in the planner: the refined path is in the graph (the best goal
// vertex's lmc is the refined cost) and planning with refinement is no worse for the same seed and
// iteration budget.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "lesplan/core/partial_shortcut_refinement.h"
#include "lesplan/core/reduce_refinement.h"
#include "lesplan/core/relax_refinement.h"
#include "lesplan/core/shortcut_refinement.h"
#include "lesplan/lesplan.h"
#include "lesplan/testing/test_problems.h"
#include "lesplan/testing/tree_checks.h"

namespace lesplan {
namespace {

using testing::state2;
using testing::state3;

const Registries& builtins() { return builtinRegistries(); }

std::vector<State> zigzag() {
  std::vector<State> path;
  for (int i = 0; i <= 8; ++i) {
    const double t = 0.1 + 0.1 * i;
    path.push_back(state2(t, i == 0 || i == 8 ? t : t + (i % 2 ? 0.08 : -0.08)));
  }
  return path;
}

TEST(RefinementOracle, ShortcutAndReduceStraightenAZigZagInFreeSpace) {
  const Problem problem = testing::unitSquareProblem(2);
  NoCollisionChecker free;
  const RefinementContext context{problem.space, *problem.objective, free};
  const std::vector<State> path = zigzag();
  const double distance = (path.back() - path.front()).norm();
  Rng rng(1);
  ShortcutRefinement shortcut(ShortcutOptions{500});
  const RefinedPath a = shortcut.refine(path, context, rng, Deadline::never());
  EXPECT_EQ(a.states.size(), 2u);
  EXPECT_NEAR(a.cost, distance, 1e-12);
  ReduceRefinement reduce;
  const RefinedPath b = reduce.refine(path, context, rng, Deadline::never());
  EXPECT_EQ(b.states.size(), 2u);
  EXPECT_NEAR(b.cost, distance, 1e-12);
  // Relax under path length (an exact gradient) straightens it too, to within its tolerance.
  RelaxRefinement relax(RelaxOptions{.sweeps = 2000, .tolerance = 0.0});
  const RefinedPath c = relax.refine(path, context, rng, Deadline::never());
  EXPECT_LT(c.cost, a.cost + 1e-4);
  EXPECT_LT(c.cost, c.inputCost);
}

// The detour a shortcut replaces is the whole sub-path, its last edge included: on a three-state
// path whose first edge is short (0.05) and whose last is long (|(0.75, 0.8)| = 1.0966), the
// detour costs 1.1466 and the direct segment |(0.8, 0.8)| = 1.1314, so the only pair (0, 2) is
// cut. Without the last edge the detour would cost 0.05 and nothing would be cut.
TEST(RefinementOracle, ShortcutCountsTheDetourUpToItsLastEdge) {
  const Problem problem = testing::unitSquareProblem(2);
  NoCollisionChecker free;
  const RefinementContext context{problem.space, *problem.objective, free};
  const std::vector<State> path{state2(0.1, 0.1), state2(0.15, 0.1), state2(0.9, 0.9)};
  Rng rng(1);
  ShortcutRefinement shortcut(ShortcutOptions{200});
  const RefinedPath refined = shortcut.refine(path, context, rng, Deadline::never());
  ASSERT_EQ(refined.states.size(), 2u);
  EXPECT_NEAR(refined.inputCost, 0.05 + std::hypot(0.75, 0.8), 1e-12);
  EXPECT_NEAR(refined.cost, 0.8 * std::numbers::sqrt2, 1e-12);
}

/// A motion along x through the free unit cube from (0.1, 0.5, 0.5) to (0.9, 0.5, 0.5) with a
/// detour in z only (z = 0.5 + 0.3 sin(pi t), 9 waypoints): the optimum is the straight segment.
std::vector<State> detourInZ() {
  std::vector<State> path;
  for (int i = 0; i <= 8; ++i) {
    const double t = i / 8.0;
    path.push_back(state3(0.1 + 0.8 * t, 0.5, 0.5 + 0.3 * std::sin(std::numbers::pi * t)));
  }
  return path;
}

TEST(RefinementOracle, PartialShortcutFlattensADetourInOneCoordinate) {
  const Problem problem = testing::unitSquareProblem(3);
  NoCollisionChecker free;
  const RefinementContext context{problem.space, *problem.objective, free};
  const std::vector<State> path = detourInZ();
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Rng rng(seed);
    PartialShortcutRefinement partial(PartialShortcutOptions{.attempts = 2000, .joints = 1});
    const RefinedPath out = partial.refine(path, context, rng, Deadline::never());
    EXPECT_NEAR(out.cost, 0.8, 1e-3) << "seed " << seed;
    double maxDeviation = 0.0;  // from the straight segment, in y and z
    for (const State& x : out.states) {
      maxDeviation = std::max({maxDeviation, std::abs(x[1] - 0.5), std::abs(x[2] - 0.5)});
    }
    EXPECT_LT(maxDeviation, 0.02) << "seed " << seed;
  }
}

/// boxWorld(3) (boxes extruded along z): a valid path with a needless detour in every coordinate.
/// Under path length the optimum goes round the wall's corner (0.45, 0.7) in (x, y), with z
/// linear in the (x, y) arc length: sqrt(L^2 + 0.8^2), L = |(0.35, 0.6)| + |(0.45, 0.2)|.
TEST(RefinementOracle, PartialShortcutApproachesTheOptimumRoundAWall) {
  const auto env = testing::boxWorld(3);
  const Problem& p = env->problem;
  const auto checker = builtins().collision.create(env->defaultCollision, {}, *env);
  const RefinementContext context{p.space, *p.objective, *checker};
  const std::vector<State> path{state3(0.1, 0.1, 0.1), state3(0.35, 0.6, 0.8),
                                state3(0.4, 0.95, 0.3), state3(0.6, 0.95, 0.7),
                                state3(0.9, 0.9, 0.9)};
  for (std::size_t i = 1; i < path.size(); ++i) {
    ASSERT_TRUE(testing::segmentMissesEveryBox(*env, path[i - 1], path[i])) << i;
  }
  const double planar = std::hypot(0.35, 0.6) + std::hypot(0.45, 0.2);
  const double optimum = std::hypot(planar, 0.8);
  Rng rng(1);
  ShortcutRefinement shortcut(ShortcutOptions{1000});
  const double byShortcut = shortcut.refine(path, context, rng, Deadline::never()).cost;
  EXPECT_GT(byShortcut, 1.15 * optimum);  // waypoint shortcuts keep the detour's corners
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    Rng r(seed);
    PartialShortcutRefinement partial(PartialShortcutOptions{.attempts = 3000, .joints = 0});
    const RefinedPath out = partial.refine(path, context, r, Deadline::never());
    EXPECT_LT(out.cost, 1.01 * optimum) << "seed " << seed;
    EXPECT_GE(out.cost, optimum * (1.0 - 1e-9)) << "seed " << seed;
    for (std::size_t i = 1; i < out.states.size(); ++i) {
      EXPECT_TRUE(testing::segmentMissesEveryBox(*env, out.states[i - 1], out.states[i])) << i;
    }
  }
}

std::vector<State> plannerPath(const Environment& env, std::uint64_t iterations) {
  PipelineSpec spec;
  spec.sampler = {"uniform", {}};
  spec.seed = 2;
  const auto planner = buildPlanner(builtins(), env, spec);
  Termination t;
  t.iterations = iterations;
  planner->run(t);
  return planner->solutionPath();
}

TEST(RefinementOracle, RelaxLowersTheExactCostOfAPotentialPath) {
  const auto env = builtins().environments.create("potential-2d", {});
  const Problem& p = env->problem;
  ASSERT_TRUE(p.objective->hasAnalyticGradient());
  const std::vector<State> path = plannerPath(*env, 1500);
  ASSERT_GE(path.size(), 3u);
  const auto checker = builtins().collision.create(env->defaultCollision, {}, *env);
  const RefinementContext context{p.space, *p.objective, *checker};
  Rng rng(1);
  RelaxRefinement relax;
  const RefinedPath out = relax.refine(path, context, rng, Deadline::never());
  EXPECT_LT(out.cost, out.inputCost * 0.999) << "relax should lower a 1500-iteration path's cost";
  EXPECT_DOUBLE_EQ(out.cost, pathCost(*p.objective, out.states));
  double recomputed = 0.0;
  for (std::size_t i = 1; i < out.states.size(); ++i)
    recomputed += p.objective->numericalEdgeCost(out.states[i - 1], out.states[i]);
  EXPECT_NEAR(recomputed, out.cost, 1e-6 * out.cost);  // the closed form against Simpson's rule
  EXPECT_GT(out.cost, 17.7989 * (1 - 1e-4));           // never below the optimum in the bounds
}

// potential-2d's optimum runs along the bound x = 0 (the peaks at x = 2 push it out). Relaxed
// with `project`, waypoints that press against the bound slide along it: they end exactly on it,
// and the path ends cheaper than with rejected moves (which stall next to the bound). Both stay
// inside the space and above the optimum (17.7988 in the bounds).
TEST(RefinementOracle, RelaxWithProjectionSlidesAlongTheBound) {
  const auto env = builtins().environments.create("potential-2d", {});
  const Problem& p = env->problem;
  const auto checker = builtins().collision.create(env->defaultCollision, {}, *env);
  const RefinementContext context{p.space, *p.objective, *checker};
  std::vector<State> path(4, State(2));
  path[0] << 1, 1;
  path[1] << 0.3, 5;
  path[2] << 0.8, 9.3;
  path[3] << 9, 9;
  Rng rng(1);
  const auto relaxed = [&](bool project) {
    RelaxRefinement relax(RelaxOptions{.sweeps = 3000, .tolerance = 0.0, .project = project});
    return relax.refine(path, context, rng, Deadline::never());
  };
  const RefinedPath rejected = relaxed(false);
  const RefinedPath projected = relaxed(true);
  std::size_t onBound = 0;
  for (const RefinedPath* out : {&rejected, &projected}) {
    for (const State& x : out->states) ASSERT_TRUE(p.space.contains(x)) << x.transpose();
    EXPECT_GT(out->cost, 17.7988 * (1 - 1e-5));
  }
  for (const State& x : projected.states) onBound += x[0] == 0.0 ? 1 : 0;
  EXPECT_GE(onBound, 3u);
  EXPECT_LT(projected.cost, rejected.cost - 1e-4);
  std::printf("relaxed: %.6f with rejected moves, %.6f projected (%zu waypoints on x = 0)\n",
              rejected.cost, projected.cost, onBound);
}

/// An objective with only the numerical gradient (no closed form).
class NumericOnlyObjective final : public Objective {
 public:
  NumericOnlyObjective() : Objective(2, 1.0) {}
  [[nodiscard]] std::string name() const override { return "numeric-only"; }

 protected:
  double doStateCost(ConstStateRef x) const override { return 1.0 + x.squaredNorm(); }
};

TEST(RefinementOracle, RelaxIsANoOpWithoutAnAnalyticGradient) {
  const Problem problem = testing::unitSquareProblem(2);
  NumericOnlyObjective objective;
  NoCollisionChecker free;
  const RefinementContext context{problem.space, objective, free};
  const std::vector<State> path = zigzag();
  Rng rng(1);
  RelaxRefinement relax;
  const RefinedPath out = relax.refine(path, context, rng, Deadline::never());
  ASSERT_EQ(out.states.size(), path.size());
  for (std::size_t i = 0; i < path.size(); ++i) EXPECT_TRUE(out.states[i] == path[i]);
}

TEST(RefinementRegistry, NamesChainsAndParametersAreChecked) {
  const Registries& r = builtins();
  EXPECT_EQ(r.refinement.names(),
            (std::vector<std::string>{"none", "partial-shortcut", "reduce", "relax", "shortcut"}));
  try {
    (void)makeRefinement(r, {"smooth", {}});
    ADD_FAILURE() << "unknown name accepted";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("known: none, partial-shortcut, reduce, relax, shortcut"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW((void)makeRefinement(r, {"shortcut+", {}}), Error);
  EXPECT_THROW((void)makeRefinement(r, {"shortcut+relax", {{"attempts", 3}}}), Error);
  EXPECT_THROW((void)makeRefinement(r, {"shortcut", {{"attempts", -1}}}), Error);
  EXPECT_NO_THROW((void)makeRefinement(r, {"shortcut+relax", {{"shortcut.attempts", 3}}}));
  const Params p = resolvedRefinementParams(r, {"shortcut+relax", {{"shortcut.attempts", 3}}});
  EXPECT_EQ(p.getInt("shortcut.attempts"), 3);
  EXPECT_EQ(p.getInt("relax.sweeps"), 50);
}

TEST(RefinementPlanner, RefineShareMustBeInItsRange) {
  const auto env = builtins().environments.create("boxes-2d", {});
  PipelineSpec spec;
  spec.refinement = {"shortcut", {}};
  for (double bad : {0.0, -0.5, 1.5}) {
    spec.refineShare = bad;
    EXPECT_THROW((void)buildPlanner(builtins(), *env, spec), Error) << bad;
  }
  spec.refineShare = 1.0;
  EXPECT_NO_THROW((void)buildPlanner(builtins(), *env, spec));
}

/// One iteration at a time, checking after each refinement that the graph holds the refined
/// path: the best goal vertex's lmc is the refined cost, and the tree's path costs it.
void expectRefinedPathsInTheGraph(const std::string& envName, const std::string& processing,
                                  const std::string& refinement) {
  const auto env = builtins().environments.create(envName, {});
  PipelineSpec spec;
  spec.sampler = {"informed", {}};
  spec.processing = {processing, {}};
  spec.refinement = {refinement, {}};
  spec.refineShare = 1.0;
  spec.seed = 4;
  const auto planner = buildPlanner(builtins(), *env, spec);
  Termination one;
  one.iterations = 1;
  std::uint64_t improvements = 0;
  for (int i = 0; i < 1500; ++i) {
    planner->run(one);
    const PlannerStats& s = planner->stats();
    if (s.refinement.improvements == improvements) continue;
    improvements = s.refinement.improvements;
    const double refined = s.refinement.lastRefinedCost;
    EXPECT_NEAR(s.refinement.lastBestCost, refined, 1e-9 * refined)
        << envName << " " << processing << " iteration " << s.iterations;
    EXPECT_EQ(planner->graph().lmc(planner->bestGoalVertex()), s.bestCost);
    EXPECT_NEAR(planner->solutionPathCost(), s.bestCost, 1e-9 * s.bestCost);
  }
  const PlannerStats& s = planner->stats();
  EXPECT_GT(s.refinement.improvements, 0u) << envName << " " << processing;
  EXPECT_GT(s.refinement.insertedVertices, 0u);
  EXPECT_LE(s.bestCost, s.bestUnrefinedCost);
}

TEST(RefinementPlanner, TheRefinedPathIsInTheGraphUnderRrtSharp) {
  expectRefinedPathsInTheGraph("potential-2d", "rrt-sharp", "shortcut+relax");
  expectRefinedPathsInTheGraph("boxes-2d", "rrt-sharp", "shortcut");
  expectRefinedPathsInTheGraph("boxes-2d", "rrt-sharp", "reduce+partial-shortcut");
}

TEST(RefinementPlanner, TheRefinedPathIsInTheGraphUnderRrtStar) {
  expectRefinedPathsInTheGraph("potential-2d", "rrt-star", "relax");
  expectRefinedPathsInTheGraph("boxes-2d", "rrt-star", "reduce+shortcut");
  expectRefinedPathsInTheGraph("potential-2d", "rrt-star", "partial-shortcut");
}

double plannedCost(const std::string& envName, const std::string& refinement, std::uint64_t seed,
                   PlannerStats* stats = nullptr) {
  const auto env = builtins().environments.create(envName, {});
  PipelineSpec spec;
  spec.sampler = {"les", {}};
  spec.refinement = {refinement, {}};
  spec.refineShare = 1.0;
  spec.seed = seed;
  const auto planner = buildPlanner(builtins(), *env, spec);
  Termination t;
  t.iterations = 2000;
  planner->run(t);
  if (stats) *stats = planner->stats();
  return planner->stats().bestCost;
}

TEST(RefinementPlanner, PlanningWithRefinementIsNoWorse) {
  for (const char* envName : {"boxes-2d", "potential-2d"}) {
    for (std::uint64_t seed : {1, 2}) {
      PlannerStats plain;
      const double without = plannedCost(envName, "none", seed, &plain);
      EXPECT_EQ(plain.bestUnrefinedCost, plain.bestCost);
      EXPECT_EQ(plain.refinement.calls, 0u);
      for (const char* refinement : {"shortcut", "relax", "shortcut+relax"}) {
        PlannerStats s;
        const double with = plannedCost(envName, refinement, seed, &s);
        EXPECT_LE(with, without) << envName << " seed " << seed << " " << refinement;
        EXPECT_LE(s.bestCost, s.bestUnrefinedCost);
        EXPECT_GT(s.refinement.calls, 0u);
      }
    }
  }
}

/// Two runs of one refined pipeline under an iteration budget, with a share small enough that some
/// new best solutions are refined and some are skipped.
void expectRefinedRunsAreReproducible(const std::string& envName, const std::string& growth,
                                      const std::string& refinement, double share,
                                      std::uint64_t iterations) {
  const auto env = builtins().environments.create(envName, {});
  PipelineSpec spec;
  spec.sampler = {"informed", {}};
  spec.growth = {growth, {}};
  spec.refinement = {refinement, {}};
  spec.refineShare = share;
  spec.seed = 3;
  Termination t;
  t.iterations = iterations;
  const auto a = buildPlanner(builtins(), *env, spec);
  const auto b = buildPlanner(builtins(), *env, spec);
  a->run(t);
  b->run(t);
  const RefinementStats& ra = a->stats().refinement;
  const RefinementStats& rb = b->stats().refinement;
  EXPECT_GT(ra.calls, 1u) << envName;
  EXPECT_GT(ra.skipped, 0u) << envName;
  EXPECT_EQ(ra.calls, rb.calls);
  EXPECT_EQ(ra.skipped, rb.skipped);
  EXPECT_EQ(ra.motionChecks, rb.motionChecks);
  EXPECT_EQ(a->stats().bestCost, b->stats().bestCost);
  EXPECT_EQ(a->stats().motionChecks, b->stats().motionChecks);
  testing::expectSameGraph(a->graph(), b->graph());
  // The share holds but for the first call (in full) and the last one (checked before it ran).
  EXPECT_LT(ra.motionChecks, a->stats().motionChecks);
}

TEST(RefinementPlanner, RefinedRunsUnderAnIterationBudgetAreReproducedBitForBit) {
  expectRefinedRunsAreReproducible("boxes-2d", "extend", "reduce+partial-shortcut", 0.05, 3000);
  expectRefinedRunsAreReproducible("potential-2d", "extend", "shortcut+relax", 0.5, 3000);
  expectRefinedRunsAreReproducible("boxes-2d", "lean-connect", "reduce+shortcut", 0.05, 3000);
}

}  // namespace
}  // namespace lesplan
