// The pipeline: determinism, budgets, progress, and clear errors for bad input.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "lesplan/lesplan.h"
#include "lesplan/processing/rrt_sharp_processing.h"
#include "lesplan/samplers/informed_sampler.h"
#include "lesplan/samplers/uniform_sampler.h"
#include "lesplan/testing/test_problems.h"
#include "test_util.h"

namespace lesplan {
namespace {

using lesplan::testing::errorOf;

const Registries& builtins() { return builtinRegistries(); }

std::vector<double> runFingerprint(const std::string& env, const std::string& sampler,
                                   const std::string& processing, std::uint64_t seed,
                                   int iterations) {
  auto environment = builtins().environments.create(env, {});
  PipelineSpec spec;
  spec.sampler = {sampler, {}};
  spec.processing = {processing, {}};
  spec.seed = seed;
  auto planner = buildPlanner(builtins(), *environment, spec);
  Termination t;
  t.iterations = static_cast<std::uint64_t>(iterations);
  planner->run(t);
  std::vector<double> f;
  const ConnectivityGraph& g = planner->graph();
  for (std::uint32_t v = 0; v < g.numVertices(); ++v) {
    f.push_back(g.state(VertexId(v))[0]);
    f.push_back(g.lmc(VertexId(v)));
    f.push_back(static_cast<double>(g.parent(VertexId(v)).value()));
  }
  f.push_back(planner->stats().bestCost);
  f.push_back(static_cast<double>(planner->stats().rewirings));
  return f;
}

TEST(Planner, SameSeedSameResultBitForBit) {
  for (const char* processing : {"rrt-star", "rrt-sharp"}) {
    const auto a = runFingerprint("potential-2d", "informed", processing, 7, 3000);
    const auto b = runFingerprint("potential-2d", "informed", processing, 7, 3000);
    const auto c = runFingerprint("potential-2d", "informed", processing, 8, 3000);
    ASSERT_EQ(a.size(), b.size());
    EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double))) << processing;
    EXPECT_NE(a, c) << processing;
  }
}

TEST(Planner, BudgetsTraceAndProgress) {
  // potential-2d: the optimum lies well above the heuristic lower bound, so only the budgets stop.
  auto environment = builtins().environments.create("potential-2d", {});
  const Problem& problem = environment->problem;
  PipelineSpec spec;
  auto owned = buildPlanner(builtins(), *environment, spec);
  Planner& planner = *owned;
  int calls = 0;
  Termination t;
  t.seconds = 0.3;
  planner.run(
      t, [&](const PlannerStats&) { ++calls; }, 0.05);
  const PlannerStats& s = planner.stats();
  EXPECT_GE(s.planningTime, 0.3);
  EXPECT_LT(s.planningTime, 0.6);
  EXPECT_GE(calls, 5);
  ASSERT_FALSE(s.trace.empty());
  EXPECT_EQ(s.trace.front().cost, s.firstSolutionCost);
  EXPECT_EQ(s.trace.back().cost, s.bestCost);
  for (std::size_t i = 1; i < s.trace.size(); ++i) {
    EXPECT_LT(s.trace[i].cost, s.trace[i - 1].cost);
    EXPECT_GE(s.trace[i].time, s.trace[i - 1].time);
  }
  const auto path = planner.solutionPath();
  ASSERT_GE(path.size(), 2u);
  EXPECT_EQ(path.front(), problem.start);
  EXPECT_EQ(path.back(), problem.goal->representative());
  Termination iters;
  iters.iterations = 100;
  const std::uint64_t before = s.iterations;
  planner.run(iters);
  EXPECT_EQ(planner.stats().iterations, before + 100);
}

TEST(Planner, StopsAtAProvablyOptimalSolution) {
  // On the obstacle-free unit-cost square the straight line reaches the heuristic lower bound:
  // run() ends there, long before its time budget.
  const Problem problem = testing::unitSquareProblem(2);
  PlannerOptions options;
  options.eta = 0.2;
  Planner planner(
      problem,
      testing::modules(std::make_unique<InformedSampler>(), std::make_unique<RrtSharpProcessing>()),
      options);
  Termination t;
  t.seconds = 30.0;
  planner.run(t);
  const double lowerBound = (problem.goal->representative() - problem.start).norm();
  EXPECT_LE(planner.stats().bestCost, lowerBound * (1.0 + 1e-12));
  EXPECT_LT(planner.stats().planningTime, 30.0);
}

/// Uniform samples; throws at sample() call `throwAt`, before drawing (as a Python sampler
/// interrupted by Ctrl-C does), once.
class ThrowingSampler final : public Sampler {
 public:
  explicit ThrowingSampler(int throwAt) : throwAt_(throwAt) {}

 protected:
  void doSample(const PlannerView& view, Rng& rng, StateRef out) override {
    if (++calls_ == throwAt_) throw std::runtime_error("interrupted");
    inner_.sample(view, rng, out);
  }

 private:
  UniformSampler inner_;
  int throwAt_;
  int calls_ = 0;
};

TEST(Planner, AnExceptionStopsTheRunAndTheNextRunGoesOnAsIfUninterrupted) {
  // potential-2d: the optimum lies well above the heuristic lower bound, so only budgets stop.
  auto environment = builtins().environments.create("potential-2d", {});
  const Problem& problem = environment->problem;
  PlannerOptions options;
  options.eta = environment->defaultEta;
  auto make = [&](int throwAt) {
    return std::make_unique<Planner>(problem,
                                     testing::modules(std::make_unique<ThrowingSampler>(throwAt),
                                                      std::make_unique<RrtSharpProcessing>()),
                                     options);
  };
  auto interrupted = make(300);
  Termination t;
  t.iterations = 1000;
  EXPECT_THROW(interrupted->run(t), std::runtime_error);
  EXPECT_EQ(interrupted->stats().iterations, 299u);
  // The clock stopped with the run: two reads give the same planning time.
  const double stopped = interrupted->stats().planningTime;
  EXPECT_EQ(interrupted->stats().planningTime, stopped);
  t.iterations = 701;
  interrupted->run(t);
  auto whole = make(0);
  t.iterations = 1000;
  whole->run(t);
  const ConnectivityGraph& a = interrupted->graph();
  const ConnectivityGraph& b = whole->graph();
  ASSERT_EQ(a.numVertices(), b.numVertices());
  for (std::uint32_t v = 0; v < a.numVertices(); ++v) {
    ASSERT_TRUE(a.state(VertexId(v)) == b.state(VertexId(v))) << v;
    ASSERT_TRUE(a.parent(VertexId(v)) == b.parent(VertexId(v))) << v;
    ASSERT_EQ(a.lmc(VertexId(v)), b.lmc(VertexId(v))) << v;
  }
  EXPECT_EQ(interrupted->stats().bestCost, whole->stats().bestCost);
}

TEST(Planner, BadInputGivesClearErrors) {
  auto make = [](Problem& p, double eta, std::unique_ptr<CollisionChecker> cc = nullptr) {
    PlannerModules m = testing::modules(std::make_unique<InformedSampler>(),
                                        std::make_unique<RrtSharpProcessing>());
    if (cc) m.collision = std::move(cc);
    PlannerOptions o;
    o.eta = eta;
    Planner planner(p, std::move(m), o);
  };
  {
    Problem p = testing::unitSquareProblem(2);
    p.start = State::Constant(3, 0.1);
    EXPECT_NE(errorOf([&] { make(p, 0.1); }).find("start state has dimension 3, expected 2"),
              std::string::npos);
  }
  {
    Problem p = testing::unitSquareProblem(2);
    p.start[0] = 2.0;
    EXPECT_NE(errorOf([&] { make(p, 0.1); }).find("start state is out of bounds"),
              std::string::npos);
  }
  {
    Problem p = testing::unitSquareProblem(2);
    p.goal = std::make_unique<GoalState>(State::Constant(2, 1.5), 0.0);
    EXPECT_NE(errorOf([&] { make(p, 0.1); }).find("goal state is out of bounds"),
              std::string::npos);
  }
  {
    Problem p = testing::unitSquareProblem(2);
    p.start[1] = std::nan("");
    EXPECT_NE(errorOf([&] { make(p, 0.1); }).find("non-finite"), std::string::npos);
  }
  {
    Problem p = testing::unitSquareProblem(2);
    EXPECT_NE(errorOf([&] { make(p, 0.0); }).find("eta"), std::string::npos);
    EXPECT_NE(errorOf([&] { make(p, -1.0); }).find("eta"), std::string::npos);
    EXPECT_NE(errorOf([&] { make(p, std::nan("")); }).find("eta"), std::string::npos);
  }
  {
    struct Blocked final : CollisionChecker {
      Blocked() : CollisionChecker(0.01) {}
      bool doIsValid(ConstStateRef x) override { return x[0] > 0.5; }
    };
    Problem p = testing::unitSquareProblem(2);
    EXPECT_EQ(errorOf([&] { make(p, 0.1, std::make_unique<Blocked>()); }),
              "start state is in collision");
  }
  {
    Problem p = testing::unitSquareProblem(2);
    p.objective = std::make_unique<PathLengthObjective>(3);
    EXPECT_NE(errorOf([&] { make(p, 0.1); }).find("objective has dimension 3"), std::string::npos);
  }
  EXPECT_THROW(RealVectorSpace(State::Zero(2), State::Zero(2)), Error);
  EXPECT_THROW(GoalState(State::Zero(2), -1.0), Error);
}

TEST(Planner, BuildPlannerReportsUnknownNamesAndKeys) {
  auto env = builtins().environments.create("potential-2d", {});
  PipelineSpec spec;
  spec.sampler = {"nope", {}};
  EXPECT_NE(
      errorOf([&] { (void)buildPlanner(builtins(), *env, spec); }).find("unknown sampler 'nope'"),
      std::string::npos);
  spec.sampler = {"informed", {{"bogus", 1.0}}};
  EXPECT_NE(errorOf([&] {
              (void)buildPlanner(builtins(), *env, spec);
            }).find("unknown parameter 'bogus'"),
            std::string::npos);
  spec.sampler = {"informed", {}};
  spec.growth = {"extend", {{"near", std::string("kk")}}};
  EXPECT_NE(errorOf([&] {
              (void)buildPlanner(builtins(), *env, spec);
            }).find("parameter 'near' must be one of radius, k, complete; got 'kk'"),
            std::string::npos);
  spec.growth = {"extend", {}};
  spec.eta = -1.0;
  EXPECT_NE(errorOf([&] { (void)buildPlanner(builtins(), *env, spec); }).find("eta"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              (void)builtins().environments.create("potential-3d", {});
            }).find("potential-6d"),
            std::string::npos);
}

TEST(Planner, KNearestRuleAndBruteForceNeighboursGiveTheSameTree) {
  const Problem problem = testing::unitSquareProblem(3);
  auto run = [&](bool brute) {
    PlannerOptions o;
    o.eta = 0.3;
    o.nearestIndex = brute ? NearestIndex::kBruteForce : NearestIndex::kBucketKdTree;
    ExtendOptions e;
    e.rule = NearRule::kKNearest;
    Planner planner(problem,
                    testing::modules(std::make_unique<InformedSampler>(),
                                     std::make_unique<RrtSharpProcessing>(), e),
                    o);
    Termination t;
    t.iterations = 800;
    planner.run(t);
    return std::make_pair(planner.graph().numEdges(), planner.stats().bestCost);
  };
  EXPECT_EQ(run(false), run(true));
}

// RRT*'s choose-parent and rewire steps (Karaman & Frazzoli 2011, Algorithm 6), checked on the
// newest vertex v after every iteration on the potential-2d cost-map: v's parent is its cheapest
// neighbour (g(v) <= g(u) + c(u, v) for every graph neighbour u), and every neighbour that is
// cheaper through v has been rewired to it (g(u) <= g(v) + c(v, u)).
TEST(Planner, RrtStarChoosesTheBestParentAndRewiresEveryCheaperNeighbour) {
  auto environment = builtins().environments.create("potential-2d", {});
  PipelineSpec spec;
  spec.sampler = {"uniform", {}};
  spec.processing = {"rrt-star", {}};
  spec.seed = 4;
  auto planner = buildPlanner(builtins(), *environment, spec);
  const ConnectivityGraph& g = planner->graph();
  int checked = 0, rewiredNeighbours = 0;
  for (int i = 0; i < 1500; ++i) {
    const std::size_t before = g.numVertices();
    planner->run(Termination{kInfinity, 1, -kInfinity});
    if (g.numVertices() == before) continue;
    const VertexId v(static_cast<std::uint32_t>(g.numVertices() - 1));
    g.forEachNeighbor(v, [&](VertexId u, double c) {
      EXPECT_LE(g.g(v), g.g(u) + c) << "vertex " << v.value() << ", neighbour " << u.value();
      EXPECT_LE(g.g(u), g.g(v) + c) << "vertex " << v.value() << ", neighbour " << u.value();
      rewiredNeighbours += g.parent(u) == v ? 1 : 0;
    });
    ++checked;
  }
  EXPECT_GT(checked, 1000);
  EXPECT_GT(rewiredNeighbours, 100);  // the rewire step is exercised
}

/// Valid everywhere, at a cost of a busy loop per state (about 1 us): a motion of
/// kMaxStatesPerMotion states takes about a second.
class SlowFreeChecker final : public CollisionChecker {
 public:
  explicit SlowFreeChecker(double resolution) : CollisionChecker(resolution) {}

 protected:
  bool doIsValid(ConstStateRef x) override {
    volatile double sum = 0.0;
    for (int i = 0; i < 2000; ++i) sum = sum + x[0] * i;
    return true;
  }
};

TEST(Planner, MotionChecksStopAtTheTimeBudget) {
  const auto env = builtins().environments.create("potential-2d", {});
  const double diagonal = (env->problem.space.upper() - env->problem.space.lower()).norm();
  PlannerModules m;
  m.sampler = builtins().samplers.create("informed", {});
  m.growth = builtins().growth.create("extend", {});
  m.processing = builtins().processing.create("rrt-sharp", {});
  // The longest edge needs exactly the maximum number of states.
  m.collision =
      std::make_unique<SlowFreeChecker>(diagonal / static_cast<double>(kMaxStatesPerMotion));
  PlannerOptions options;
  options.eta = diagonal;
  Planner planner(env->problem, std::move(m), options);
  Termination t;
  t.seconds = 0.05;
  const auto begin = std::chrono::steady_clock::now();
  planner.run(t);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  // Without the deadline in the motion checks, the first edge alone (~10^5 to 10^6 states) runs
  // for a large part of a second or more.
  EXPECT_LT(wall, 0.5);
  EXPECT_LT(planner.stats().stateChecks, 200000u);
  // A resolution one step finer is refused when the planner is built.
  PlannerModules finer;
  finer.sampler = builtins().samplers.create("informed", {});
  finer.growth = builtins().growth.create("extend", {});
  finer.processing = builtins().processing.create("rrt-sharp", {});
  finer.collision =
      std::make_unique<SlowFreeChecker>(diagonal / static_cast<double>(kMaxStatesPerMotion) / 2);
  EXPECT_NE(
      errorOf([&] { Planner(env->problem, std::move(finer), options); }).find("states per motion"),
      std::string::npos);
}

TEST(ExtendGrowth, KNearestConstantsAreTheClosedForms) {
  // k(n) = ceil(rf c e (1 + 1/d) log n): c = 2^(d+1) for RRG's constant (also OMPL 1.5.2's), 1
  // for the `ompl` constant (earlier OMPL releases' RRT*).
  ExtendOptions rrg, ompl;
  rrg.kConstant = KConstant::kRrg;
  ompl.kConstant = KConstant::kOmpl;
  // rf = 1.1, d = 4, n = 1000: 1.1 e 1.25 ln 1000 = 25.82 and 32 times that = 826.2.
  EXPECT_EQ(ExtendGrowth(rrg).nearCount(1000, 4), 827u);
  EXPECT_EQ(ExtendGrowth(ompl).nearCount(1000, 4), 26u);
}

TEST(Planner, CompleteRuleConnectsEveryPairInFreeSpace) {
  // Without obstacles every motion is valid, so the complete rule gives the complete graph:
  // n (n - 1) / 2 edges on n vertices.
  const Problem problem = testing::unitSquareProblem(2);
  PlannerOptions o;
  o.eta = 0.3;
  ExtendOptions e;
  e.rule = NearRule::kComplete;
  Planner planner(problem,
                  testing::modules(std::make_unique<UniformSampler>(),
                                   std::make_unique<RrtSharpProcessing>(), e),
                  o);
  Termination t;
  t.iterations = 200;
  planner.run(t);
  const std::size_t n = planner.graph().numVertices();
  ASSERT_GE(n, 5u);  // the complete graph holds the straight path: the planner stops there
  EXPECT_EQ(planner.graph().numEdges(), n * (n - 1) / 2);
}

TEST(Planner, FirstSolutionIterationCountsTheIterationsUpToIt) {
  // One iterate() at a time: the first solution's iteration is the number of iterations run when
  // the best cost first became finite, and the trace's first point is that iteration.
  const Problem problem = testing::unitSquareProblem(2);
  PlannerOptions o;
  o.eta = 0.05;
  o.seed = 11;
  Planner planner(
      problem,
      testing::modules(std::make_unique<UniformSampler>(), std::make_unique<RrtSharpProcessing>()),
      o);
  std::uint64_t calls = 0;
  while (!(planner.stats().bestCost < kInfinity) && calls < 100000) {
    planner.iterate();
    ++calls;
  }
  ASSERT_TRUE(planner.stats().bestCost < kInfinity);
  ASSERT_GT(calls, 10u);  // eta 0.05 on a diagonal of 1.13: many iterations first
  EXPECT_EQ(planner.stats().iterations, calls);
  EXPECT_EQ(planner.stats().firstSolutionIteration, calls);
  ASSERT_FALSE(planner.stats().trace.empty());
  EXPECT_EQ(planner.stats().trace.front().iteration, calls);
}

}  // namespace
}  // namespace lesplan
