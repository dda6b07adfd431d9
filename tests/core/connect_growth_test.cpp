// Connect (RRT-Connect with RRG near sets) and Extend's connect option on point worlds: Connect
// finds a goal in a box in far fewer iterations than Extend; once the trees meet the main graph is
// a valid, start-connected RRG whose solution RRT# improves; several goal states and a goal region
// each root the goal tree; the same seed gives the same graph.
#include "lesplan/core/connect_growth.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "lesplan/core/lean_connect_growth.h"
#include "lesplan/lesplan.h"
#include "lesplan/robot/point_world.h"
#include "lesplan/testing/test_problems.h"
#include "lesplan/testing/tree_checks.h"
#include "test_budget.h"

namespace lesplan {
namespace {

using testing::state2;

AxisBox box2(double x0, double y0, double x1, double y1) {
  return {state2(x0, y0), state2(x1, y1)};
}

/// Walls 0.02 thick around [x0, x1] x [y0, y1], with an opening of `gap` in the middle of the right
/// wall (the side away from the start); closed when gap is 0.
void addBoxWithOpening(std::vector<AxisBox>& boxes, double x0, double y0, double x1, double y1,
                       double gap) {
  const double t = 0.02, yMid = 0.5 * (y0 + y1);
  boxes.push_back(box2(x0 - t, y0 - t, x1 + t, y0));  // bottom
  boxes.push_back(box2(x0 - t, y1, x1 + t, y1 + t));  // top
  boxes.push_back(box2(x0 - t, y0, x0, y1));          // left, facing the start
  if (gap > 0.0) {
    boxes.push_back(box2(x1, y0, x1 + t, yMid - 0.5 * gap));
    boxes.push_back(box2(x1, yMid + 0.5 * gap, x1 + t, y1));
  } else {
    boxes.push_back(box2(x1, y0, x1 + t, y1));
  }
}

/// [0, 1]^2 from (0.1, 0.5) to `goal` among `boxes` (collision "cgal"), eta `eta`.
std::unique_ptr<Environment> pointWorld(std::vector<AxisBox> boxes, std::unique_ptr<Goal> goal,
                                        double eta) {
  return std::make_unique<Environment>(
      Environment{"connect-test",
                  Problem{RealVectorSpace(State::Zero(2), State::Ones(2)), state2(0.1, 0.5),
                          std::move(goal), std::make_unique<PathLengthObjective>(2)},
                  eta, "cgal",
                  std::make_unique<PointWorld>(
                      2, std::move(boxes), std::vector<std::vector<Eigen::Vector2d>>{}, 0.001)});
}

/// The goal (0.8, 0.5) inside the box [0.65, 0.9] x [0.3, 0.7], open by 0.1 on the far side.
std::unique_ptr<Environment> goalInABox() {
  std::vector<AxisBox> boxes;
  addBoxWithOpening(boxes, 0.65, 0.3, 0.9, 0.7, 0.1);
  return pointWorld(std::move(boxes), std::make_unique<GoalState>(state2(0.8, 0.5), 0.0), 0.05);
}

std::unique_ptr<Planner> makePlanner(const Environment& env, std::unique_ptr<Growth> growth,
                                     const std::string& sampler, const std::string& processing,
                                     std::uint64_t seed) {
  const Registries& r = builtinRegistries();
  PlannerModules m;
  m.sampler = r.samplers.create(sampler, {});
  m.growth = std::move(growth);
  m.processing = r.processing.create(processing, {});
  m.collision = r.collision.create("cgal", {}, env);
  PlannerOptions options;
  options.eta = env.defaultEta;
  options.seed = seed;
  return std::make_unique<Planner>(env.problem, std::move(m), options);
}

/// Iterates until the first solution or `budget` iterations; returns the iterations taken.
std::uint64_t iterateToFirstSolution(Planner& planner, std::uint64_t budget) {
  while (!planner.view().hasSolution() && planner.stats().iterations < budget) planner.iterate();
  return planner.stats().iterations;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

/// Two rooms: a wall x in [0.49, 0.51] with a passage of 0.1 at y in [0.45, 0.55], the goal
/// (0.9, 0.9) in the right room; eta 0.05.
std::unique_ptr<Environment> twoRooms() {
  std::vector<AxisBox> boxes{box2(0.49, 0.0, 0.51, 0.45), box2(0.49, 0.55, 0.51, 1.0)};
  return pointWorld(std::move(boxes), std::make_unique<GoalState>(state2(0.9, 0.9), 0.0), 0.05);
}

// Oracle-free: the medians over 10 seeds of the iterations to the first solution, compared
// within the test (Extend needs a vertex within eta of the goal; Connect's goal tree fills the
// right room and greedily connects to the main graph once it is through the passage).
TEST(ConnectGrowth, FindsANarrowPassageSolutionInFarFewerIterationsThanExtend) {
  const auto env = twoRooms();
  const std::uint64_t budget = 20000;
  std::vector<double> extendIterations, connectIterations;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    auto extend = makePlanner(*env, std::make_unique<ExtendGrowth>(), "uniform", "none", seed);
    auto connect = makePlanner(*env, std::make_unique<ConnectGrowth>(), "uniform", "none", seed);
    extendIterations.push_back(static_cast<double>(iterateToFirstSolution(*extend, budget)));
    connectIterations.push_back(static_cast<double>(iterateToFirstSolution(*connect, budget)));
    EXPECT_TRUE(connect->view().hasSolution()) << "seed " << seed;
  }
  const double e = median(extendIterations), c = median(connectIterations);
  RecordProperty("extend_median_iterations", std::to_string(e));
  RecordProperty("connect_median_iterations", std::to_string(c));
  EXPECT_LT(4.0 * c, e) << "median iterations to the first solution: connect " << c << ", extend "
                        << e;
}

/// Every graph edge re-checked by a fresh collision checker and its cached cost by the objective;
/// every vertex reachable from the start.
void expectValidConnectedGraph(const Planner& planner, const Environment& env) {
  const ConnectivityGraph& g = planner.graph();
  auto checker = builtinRegistries().collision.create("cgal", {}, env);
  std::size_t edges = 0;
  for (std::uint32_t i = 0; i < g.numVertices(); ++i) {
    const VertexId v(i);
    EXPECT_TRUE(checker->isValid(g.state(v))) << "vertex " << i;
    g.forEachNeighbor(v, [&](VertexId u, double cost) {
      ++edges;
      EXPECT_TRUE(checker->isValidMotion(g.state(v), g.state(u)))
          << "edge " << i << "-" << u.value();
      EXPECT_DOUBLE_EQ(cost, env.problem.objective->edgeCost(g.state(u), g.state(v)));
      EXPECT_LE((g.state(u) - g.state(v)).norm(), env.defaultEta * (1.0 + 1e-9));
    });
  }
  EXPECT_EQ(edges, 2 * g.numEdges());
  const std::vector<double> d = testing::dijkstra(g, planner.startVertex());
  EXPECT_TRUE(std::all_of(d.begin(), d.end(), [](double x) { return std::isfinite(x); }))
      << "a vertex is not connected to the start";
}

/// The solution's cost is the planner's best cost and the sum of its tree-edge costs.
void expectPathCostIsSumOfEdges(const Planner& planner) {
  const ConnectivityGraph& g = planner.graph();
  double sum = 0.0;
  for (VertexId v = planner.bestGoalVertex(); g.parent(v).valid(); v = g.parent(v)) {
    const auto cost = g.edgeCost(g.parent(v), v);
    ASSERT_TRUE(cost.has_value());
    sum += *cost;
  }
  EXPECT_NEAR(sum, planner.stats().bestCost, 1e-9 * (1.0 + sum));
  EXPECT_NEAR(planner.solutionPathCost(), sum, 1e-9 * (1.0 + sum));
}

TEST(ConnectGrowth, AfterTheTreesMeetTheGraphIsAValidRrgThatRrtSharpImproves) {
  const auto env = goalInABox();
  for (std::uint64_t seed : {1, 2, 3}) {
    auto growth = std::make_unique<ConnectGrowth>();
    const ConnectGrowth& connect = *growth;
    auto planner = makePlanner(*env, std::move(growth), "informed", "rrt-sharp", seed);
    EXPECT_EQ(connect.goalTreeSize(), 0u);  // built on the first call
    iterateToFirstSolution(*planner, 20000);
    ASSERT_TRUE(planner->view().hasSolution()) << "seed " << seed;
    EXPECT_FALSE(connect.bidirectional());
    EXPECT_EQ(connect.goalTreeSize(), 0u);
    ASSERT_EQ(planner->goalVertices().size(), 1u);
    EXPECT_EQ(State(planner->graph().state(planner->goalVertices().front())), state2(0.8, 0.5));
    expectValidConnectedGraph(*planner, *env);
    expectPathCostIsSumOfEdges(*planner);
    const double first = planner->stats().bestCost;
    Termination t;
    t.iterations = 3000;
    planner->run(t);
    EXPECT_LT(planner->stats().bestCost, first) << "seed " << seed;
    expectValidConnectedGraph(*planner, *env);
    expectPathCostIsSumOfEdges(*planner);
    testing::expectAcyclic(planner->graph(), planner->startVertex());
  }
}

/// Three goal states, each in a box; for each, a world where only its box is open: `G`'s solution
/// ends at that state, so each root of the goal tree can meet the main graph.
template <class G>
void expectEachOfSeveralGoalStatesCanBeReached() {
  const std::vector<State> goals{state2(0.8, 0.2), state2(0.8, 0.5), state2(0.8, 0.8)};
  for (std::size_t open = 0; open < goals.size(); ++open) {
    std::vector<AxisBox> boxes;
    for (std::size_t i = 0; i < goals.size(); ++i) {
      addBoxWithOpening(boxes, 0.7, goals[i][1] - 0.08, 0.9, goals[i][1] + 0.08,
                        i == open ? 0.06 : 0.0);
    }
    const auto env = pointWorld(std::move(boxes), std::make_unique<GoalStates>(goals, 0.0), 0.05);
    auto planner = makePlanner(*env, std::make_unique<G>(), "uniform", "rrt-sharp", 4);
    iterateToFirstSolution(*planner, 30000);
    ASSERT_TRUE(planner->view().hasSolution()) << "goal " << open;
    const std::vector<State> path = planner->solutionPath();
    EXPECT_EQ(path.back(), goals[open]);
    expectValidConnectedGraph(*planner, *env);
    expectPathCostIsSumOfEdges(*planner);
  }
}

TEST(ConnectGrowth, EachOfSeveralGoalStatesCanBeReached) {
  expectEachOfSeveralGoalStatesCanBeReached<ConnectGrowth>();
}

/// Two exact goal states, goal bias 0: B = (0.5, 0.5) inside the box [0.4, 0.6]^2 (walls 0.02
/// thick), open by 0.06 on the side away from the start, and A = (0.9, 0.9) in the open. The
/// shortest path to B goes round a corner of the box, along the outer side of the open wall, and
/// through the opening: |S (0.38, 0.62)| + 0.24 + 0.09 + |(0.62, 0.53) B| = 0.7583 (the segments
/// touch the walls at the corners only); to A it is the straight segment, sqrt(0.8) = 0.8944.
/// A's tree meets the main graph first; B can be joined only by B's goal tree, which must still
/// grow after that meet.
std::unique_ptr<Environment> cheaperGoalInABox() {
  std::vector<AxisBox> boxes;
  addBoxWithOpening(boxes, 0.4, 0.4, 0.6, 0.6, 0.06);
  const std::vector<State> goals{state2(0.9, 0.9), state2(0.5, 0.5)};
  return pointWorld(std::move(boxes), std::make_unique<GoalStates>(goals, 0.0), 0.05);
}

// Oracle: the closed-form optimum through the opening. Without the goal tree after the first meet
// (goal bias 0, a goal of several states: no goal connection) the cost could not go below the
// first meet's root A, 0.8944.
TEST(ConnectGrowth, KeepsGrowingTheOtherGoalRootsAfterTheTreesMeet) {
  const auto env = cheaperGoalInABox();
  const double viaB = std::hypot(0.28, 0.12) + 0.24 + 0.09 + std::hypot(0.12, 0.03);
  const double toA = std::sqrt(0.8);
  int firstAtA = 0;
  const std::uint64_t seeds = testing::testBudget(4, 2);
  for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
    auto growth = std::make_unique<ConnectGrowth>();
    const ConnectGrowth& connect = *growth;
    auto planner = makePlanner(*env, std::move(growth), "informed", "rrt-sharp", seed);
    iterateToFirstSolution(*planner, 20000);
    ASSERT_TRUE(planner->view().hasSolution()) << "seed " << seed;
    if (planner->solutionPath().back() == state2(0.9, 0.9)) {
      ++firstAtA;
      EXPECT_GE(planner->stats().bestCost, toA);
      EXPECT_TRUE(connect.bidirectional()) << "seed " << seed;
      EXPECT_EQ(connect.unsettledRoots(), 1u) << "seed " << seed;
    }
    Termination t;
    t.iterations = 10000;
    planner->run(t);
    RecordProperty("cost_seed_" + std::to_string(seed), std::to_string(planner->stats().bestCost));
    EXPECT_EQ(planner->solutionPath().back(), state2(0.5, 0.5)) << "seed " << seed;
    EXPECT_GE(planner->stats().bestCost, viaB * (1.0 - 1e-9)) << "seed " << seed;
    EXPECT_LE(planner->stats().bestCost, viaB * 1.03) << "seed " << seed;
    EXPECT_EQ(planner->goalVertices().size(), 2u) << "seed " << seed;
    EXPECT_FALSE(connect.bidirectional()) << "seed " << seed;
    EXPECT_EQ(connect.goalTreeSize(), 0u) << "seed " << seed;
    expectValidConnectedGraph(*planner, *env);
    expectPathCostIsSumOfEdges(*planner);
    testing::expectAcyclic(planner->graph(), planner->startVertex());
  }
  RecordProperty("first_solutions_at_a", std::to_string(firstAtA));
  EXPECT_GE(firstAtA, 2)
      << "the first meet should mostly be at the open goal A: the test would not "
         "exercise the goal tree after the meet";
}

TEST(ConnectGrowth, RootsTheGoalTreeAtSamplesOfAGoalRegion) {
  auto env = pointWorld({box2(0.45, 0.0, 0.55, 0.7)},
                        std::make_unique<GoalBox>(state2(0.8, 0.4), state2(0.9, 0.6)), 0.05);
  ConnectOptions options;
  options.goalSamples = 5;
  auto growth = std::make_unique<ConnectGrowth>(options);
  const ConnectGrowth& connect = *growth;
  auto planner = makePlanner(*env, std::move(growth), "uniform", "rrt-sharp", 3);
  planner->iterate();
  EXPECT_GE(connect.goalTreeSize(), 5u);
  iterateToFirstSolution(*planner, 20000);
  ASSERT_TRUE(planner->view().hasSolution());
  EXPECT_TRUE(env->problem.goal->isSatisfied(planner->solutionPath().back()));
  expectValidConnectedGraph(*planner, *env);
}

/// 1500 iterations of `G` (uniform, RRT#) on goalInABox with seeds 7, 7 and 8: the same graph
/// and results for the same seed, others for another.
template <class G>
void expectSameSeedGivesTheSameGraph() {
  const auto env = goalInABox();
  auto run = [&](std::uint64_t seed) {
    auto planner = makePlanner(*env, std::make_unique<G>(), "uniform", "rrt-sharp", seed);
    Termination t;
    t.iterations = 1500;
    planner->run(t);
    return planner;
  };
  const auto a = run(7), b = run(7), c = run(8);
  testing::expectSameGraph(a->graph(), b->graph());
  EXPECT_EQ(a->stats().firstSolutionIteration, b->stats().firstSolutionIteration);
  EXPECT_EQ(a->stats().bestCost, b->stats().bestCost);
  EXPECT_FALSE(a->graph().numVertices() == c->graph().numVertices() &&
               a->stats().bestCost == c->stats().bestCost);
}

/// One extend() of a bidirectional Connect: whether its first new main-graph vertex is the Extend
/// step from the main graph's nearest vertex towards the sample (found by brute force), whether
/// that step is free, and whether the goal tree grew.
struct ConnectTurn {
  bool mainSteppedTowardsSample = false;
  bool stepFree = false;
  bool goalTreeGrew = false;
};

/// Connect, recording each call made while the goal tree exists (the calls that must alternate).
class TurnRecordingGrowth final : public Growth {
 public:
  explicit TurnRecordingGrowth(double eta) : eta_(eta) {}
  std::vector<ConnectTurn> turns;

 protected:
  std::span<const NewVertex> doExtend(ConstStateRef sample, GraphContext& context,
                                      Rng& rng) override {
    const ConnectivityGraph& g = context.graph;
    VertexId nearest(0);
    for (std::uint32_t i = 1; i < g.numVertices(); ++i) {
      if ((g.state(VertexId(i)) - sample).norm() < (g.state(nearest) - sample).norm()) {
        nearest = VertexId(i);
      }
    }
    const State from = g.state(nearest);
    const double d = (sample - from).norm();
    const State step = d <= eta_ ? State(sample) : State(from + (eta_ / d) * (sample - from));
    const bool wasBidirectional = inner_.bidirectional() || turns.empty();
    const std::size_t goalTree = inner_.goalTreeSize();
    const std::span<const NewVertex> added = inner_.extend(sample, context, rng);
    if (!wasBidirectional || !inner_.bidirectional()) return added;  // not a turn of both trees
    ConnectTurn t;
    t.mainSteppedTowardsSample =
        !added.empty() && (g.state(added.front().id) - step).norm() <= 1e-9;
    t.stepFree = context.collision.isValidMotion(from, step);
    t.goalTreeGrew = inner_.goalTreeSize() > goalTree;
    turns.push_back(t);
    return added;
  }

 private:
  double eta_;
  ConnectGrowth inner_;
};

// RRT-Connect's trees take turns (Kuffner & LaValle 2000): on even calls the main graph steps
// towards the sample (when that step is free), on odd calls the goal tree does, and the main
// graph then steps towards the goal tree's new vertex, not towards the sample.
TEST(ConnectGrowth, BothTreesTakeTurnsExtendingTowardsTheSamples) {
  const auto env = twoRooms();
  for (std::uint64_t seed : {1, 2, 3}) {
    auto growth = std::make_unique<TurnRecordingGrowth>(env->defaultEta);
    const TurnRecordingGrowth& recorder = *growth;
    auto planner = makePlanner(*env, std::move(growth), "uniform", "none", seed);
    iterateToFirstSolution(*planner, 400);
    const std::vector<ConnectTurn>& turns = recorder.turns;
    ASSERT_GE(turns.size(), 8u) << "seed " << seed;
    std::size_t mainFree = 0, goalGrew = 0;
    for (std::size_t i = 0; i < turns.size(); ++i) {
      if (i % 2 == 0) {
        if (turns[i].stepFree) ++mainFree;
        EXPECT_EQ(turns[i].mainSteppedTowardsSample, turns[i].stepFree)
            << "seed " << seed << " call " << i << ": the main graph's turn";
      } else {
        EXPECT_FALSE(turns[i].mainSteppedTowardsSample)
            << "seed " << seed << " call " << i << ": the goal tree's turn";
        if (turns[i].goalTreeGrew) ++goalGrew;
      }
    }
    EXPECT_GE(mainFree, 2u) << "seed " << seed;  // the checks above are not vacuous
    EXPECT_GE(goalGrew, 2u) << "seed " << seed;
  }
}

TEST(ConnectGrowth, SameSeedGivesTheSameGraph) { expectSameSeedGivesTheSameGraph<ConnectGrowth>(); }

TEST(ConnectGrowth, RejectsAnOutOfRangeOption) {
  ConnectOptions options;
  options.range = 0.0;
  EXPECT_THROW(ConnectGrowth{options}, Error);
  options = {};
  options.goalSamples = 0;
  EXPECT_THROW(ConnectGrowth{options}, Error);
  EXPECT_TRUE(builtinRegistries().growth.contains("connect"));
}

// ---- Lean connect: flat trees until the meet ----

TEST(LeanConnectGrowth, FindsANarrowPassageSolutionInFarFewerIterationsThanExtend) {
  const auto env = twoRooms();
  std::vector<double> extendIterations, leanIterations;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    auto extend = makePlanner(*env, std::make_unique<ExtendGrowth>(), "uniform", "none", seed);
    auto lean = makePlanner(*env, std::make_unique<LeanConnectGrowth>(), "uniform", "none", seed);
    extendIterations.push_back(static_cast<double>(iterateToFirstSolution(*extend, 20000)));
    leanIterations.push_back(static_cast<double>(iterateToFirstSolution(*lean, 20000)));
    EXPECT_TRUE(lean->view().hasSolution()) << "seed " << seed;
  }
  const double e = median(extendIterations), c = median(leanIterations);
  RecordProperty("lean_median_iterations", std::to_string(c));
  EXPECT_LT(4.0 * c, e) << "median iterations: lean-connect " << c << ", extend " << e;
}

// Until the trees meet nothing enters the planner's graph; at the meet the joined path does, as
// a chain whose every edge is collision-free (an exact segment test) and at most eta long; then
// RRT# improves the solution from the graph as Extend grows it.
TEST(LeanConnectGrowth, OnlyTheJoinedPathEntersTheGraphAndRrtSharpImprovesIt) {
  const auto env = goalInABox();
  for (std::uint64_t seed : {1, 2, 3}) {
    auto growth = std::make_unique<LeanConnectGrowth>();
    const LeanConnectGrowth& lean = *growth;
    auto planner = makePlanner(*env, std::move(growth), "informed", "rrt-sharp", seed);
    planner->iterate();
    ASSERT_FALSE(planner->view().hasSolution());
    EXPECT_TRUE(lean.bidirectional());
    EXPECT_GE(lean.startTreeSize() + lean.goalTreeSize(), 2u);
    while (!planner->view().hasSolution() && planner->stats().iterations < 20000) {
      EXPECT_EQ(planner->graph().numVertices(), 1u);
      planner->iterate();
    }
    ASSERT_TRUE(planner->view().hasSolution()) << "seed " << seed;
    EXPECT_FALSE(lean.bidirectional());
    EXPECT_EQ(lean.startTreeSize() + lean.goalTreeSize(), 0u);
    EXPECT_EQ(planner->graph().numVertices(), planner->solutionPath().size());
    EXPECT_EQ(planner->graph().numEdges() + 1, planner->graph().numVertices());
    EXPECT_EQ(planner->solutionPath().back(), state2(0.8, 0.5));
    expectValidConnectedGraph(*planner, *env);
    expectPathCostIsSumOfEdges(*planner);
    const double first = planner->stats().bestCost;
    Termination t;
    t.iterations = 3000;
    planner->run(t);
    EXPECT_LT(planner->stats().bestCost, first) << "seed " << seed;
    expectValidConnectedGraph(*planner, *env);
    expectPathCostIsSumOfEdges(*planner);
    testing::expectAcyclic(planner->graph(), planner->startVertex());
  }
}

// A free straight start-goal segment is taken at the first call, in pieces of at most eta.
TEST(LeanConnectGrowth, TakesAFreeStraightSegmentAtOnce) {
  auto env = pointWorld({box2(0.3, 0.0, 0.4, 0.3)},
                        std::make_unique<GoalState>(state2(0.9, 0.5), 0.0), 0.05);
  auto planner = makePlanner(*env, std::make_unique<LeanConnectGrowth>(), "uniform", "none", 1);
  planner->iterate();
  ASSERT_TRUE(planner->view().hasSolution());
  EXPECT_NEAR(planner->stats().bestCost, 0.8, 1e-12);
  EXPECT_GE(planner->solutionPath().size(), 17u);  // pieces of at most 0.05
  expectValidConnectedGraph(*planner, *env);
}

TEST(LeanConnectGrowth, EachOfSeveralGoalStatesAndAGoalRegionCanBeReached) {
  expectEachOfSeveralGoalStatesCanBeReached<LeanConnectGrowth>();
  auto env = pointWorld({box2(0.45, 0.0, 0.55, 0.7), box2(0.45, 0.75, 0.55, 1.0)},
                        std::make_unique<GoalBox>(state2(0.8, 0.4), state2(0.9, 0.6)), 0.05);
  LeanConnectOptions options;
  options.goalSamples = 5;
  auto growth = std::make_unique<LeanConnectGrowth>(options);
  const LeanConnectGrowth& lean = *growth;
  auto planner = makePlanner(*env, std::move(growth), "uniform", "rrt-sharp", 3);
  planner->iterate();
  ASSERT_FALSE(planner->view().hasSolution());
  EXPECT_GE(lean.goalTreeSize(), 5u);
  iterateToFirstSolution(*planner, 20000);
  ASSERT_TRUE(planner->view().hasSolution());
  EXPECT_TRUE(env->problem.goal->isSatisfied(planner->solutionPath().back()));
  expectValidConnectedGraph(*planner, *env);
}

/// The start (0.1, 0.5) shut in a closed box [0.04, 0.16] x [0.44, 0.56] (no solution), the goal
/// (0.9, 0.5) in the open; eta 0.05. The start's tree can grow only inside the box and most of its
/// steps are blocked; the goal's grows nearly every time.
std::unique_ptr<Environment> startInAClosedBox() {
  std::vector<AxisBox> boxes;
  addBoxWithOpening(boxes, 0.04, 0.44, 0.16, 0.56, 0.0);
  return pointWorld(std::move(boxes), std::make_unique<GoalState>(state2(0.9, 0.5), 0.0), 0.05);
}

/// The sizes of the start and goal trees after `iterations` with the options.
std::pair<std::size_t, std::size_t> leanTreeSizes(const Environment& env,
                                                  LeanConnectOptions options, std::uint64_t seed,
                                                  std::uint64_t iterations) {
  auto growth = std::make_unique<LeanConnectGrowth>(options);
  const LeanConnectGrowth& lean = *growth;
  auto planner = makePlanner(env, std::move(growth), "uniform", "none", seed);
  for (std::uint64_t i = 0; i < iterations; ++i) planner->iterate();
  EXPECT_TRUE(lean.bidirectional());
  return {lean.startTreeSize(), lean.goalTreeSize()};
}

// Balanced trees (VAMP's RRTC `balance`, `tree_ratio`): the smaller tree keeps extending while
// the other is more than tree_ratio larger, so a tree that rarely grows holds the other back; the
// goal tree's CONNECT steps towards the start tree's new vertices are the only slack. Without
// balance the trees alternate and the free tree outgrows the boxed one many times over.
TEST(LeanConnectGrowth, BalanceKeepsTheFreeTreeWithinTheRatioOfTheBlockedOne) {
  const auto env = startInAClosedBox();
  for (std::uint64_t seed : {1, 2, 3}) {
    LeanConnectOptions options;
    const auto [start, goal] = leanTreeSizes(*env, options, seed, 600);
    options.balance = false;
    const auto [startAlone, goalAlone] = leanTreeSizes(*env, options, seed, 600);
    RecordProperty("balanced_" + std::to_string(seed),
                   std::to_string(start) + "/" + std::to_string(goal));
    RecordProperty("alternating_" + std::to_string(seed),
                   std::to_string(startAlone) + "/" + std::to_string(goalAlone));
    EXPECT_LE(goal, 3 * start) << "seed " << seed;
    EXPECT_GT(goalAlone, 5 * startAlone) << "seed " << seed;
  }
}

TEST(LeanConnectGrowth, SameSeedGivesTheSameGraph) {
  expectSameSeedGivesTheSameGraph<LeanConnectGrowth>();
}

TEST(LeanConnectGrowth, RejectsAnOutOfRangeOption) {
  LeanConnectOptions options;
  options.radius = 0.0;
  EXPECT_THROW(LeanConnectGrowth{options}, Error);
  options = {};
  options.alpha = 1.0;
  EXPECT_THROW(LeanConnectGrowth{options}, Error);
  options = {};
  options.goalSamples = 0;
  EXPECT_THROW(LeanConnectGrowth{options}, Error);
  EXPECT_TRUE(builtinRegistries().growth.contains("lean-connect"));
}

/// A growth call on a one-vertex graph in the obstacle-free unit square, eta 0.2.
struct OneCall {
  std::size_t added = 0;
  State last;
};
OneCall extendOnce(ExtendOptions options, const State& sample) {
  const Problem problem = testing::unitSquareProblem(2);
  ConnectivityGraph graph(2);
  BruteForceNearestNeighbors nearest(graph);
  NoCollisionChecker collision;
  nearest.add(graph.addVertex(problem.start));
  const std::vector<VertexId> goals;
  const PlannerView view{
      problem.space, *problem.objective, *problem.goal, graph, problem.start, VertexId(0),
      goals,         kNoVertex,          kInfinity,     0.2};
  GraphContext context{graph, nearest, collision, view};
  options.goalConnection = false;
  ExtendGrowth growth(options);
  Rng rng(1);
  const auto added = growth.extend(sample, context, rng);
  OneCall out;
  out.added = added.size();
  for (std::size_t i = 0; i < added.size(); ++i) {
    EXPECT_EQ(added[i].id, VertexId(static_cast<std::uint32_t>(i + 1)));
    EXPECT_EQ(added[i].from, VertexId(static_cast<std::uint32_t>(i)));
  }
  out.last = graph.state(VertexId(static_cast<std::uint32_t>(graph.numVertices() - 1)));
  return out;
}

TEST(ExtendGrowth, ConnectStepsByEtaUntilItReachesTheSample) {
  const State sample = state2(0.8, 0.1);  // 0.7 from the start (0.1, 0.1): four steps
  const OneCall one = extendOnce({}, sample);
  EXPECT_EQ(one.added, 1u);
  EXPECT_NEAR(one.last[0], 0.3, 1e-12);
  ExtendOptions connect;
  connect.connect = true;
  const OneCall many = extendOnce(connect, sample);
  EXPECT_EQ(many.added, 4u);
  EXPECT_EQ(many.last, sample);
}

TEST(ExtendGrowth, ConnectStopsWhereTheMotionIsBlocked) {
  const auto env = goalInABox();
  ExtendOptions options;
  options.connect = true;
  auto planner =
      makePlanner(*env, std::make_unique<ExtendGrowth>(options), "uniform", "rrt-sharp", 5);
  Termination t;
  t.iterations = 2000;
  planner->run(t);
  expectValidConnectedGraph(*planner, *env);
}

}  // namespace
}  // namespace lesplan
