// Oracles for the graph-processing modules: tree invariants after thousands of random iterations,
// RRT# g-values against Dijkstra after every Replan, convergence on the unit-cost square.
#include <gtest/gtest.h>

#include <cmath>

#include "lesplan/processing/rrt_processing.h"
#include "lesplan/processing/rrt_sharp_processing.h"
#include "lesplan/processing/rrt_star_processing.h"
#include "lesplan/samplers/informed_sampler.h"
#include "lesplan/samplers/uniform_sampler.h"
#include "test_problems.h"
#include "tree_checks.h"

namespace lesplan {
namespace {

std::unique_ptr<Processing> makeProcessing(const std::string& name) {
  if (name == "none") return std::make_unique<RrtProcessing>();
  if (name == "rrt-star") return std::make_unique<RrtStarProcessing>();
  return std::make_unique<RrtSharpProcessing>();
}

class EveryProcessingModule : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryProcessingModule, TreeInvariantsHoldAfterThousandsOfIterations) {
  for (int d : {2, 4}) {
    const Problem problem = testing::unitSquareProblem(d);
    PlannerOptions options;
    options.eta = 0.2;
    options.seed = 11;
    Planner planner(problem, testing::modules(std::make_unique<UniformSampler>(), makeProcessing(GetParam())),
                    options);
    for (int block = 0; block < 6; ++block) {
      Termination t;
      t.iterations = 500;
      planner.run(t);
      const ConnectivityGraph& g = planner.graph();
      testing::expectChildrenConsistent(g);
      testing::expectAcyclic(g, planner.startVertex());
      testing::expectCostsConsistent(g, GetParam() != "rrt-sharp");
      if (::testing::Test::HasFailure()) return;
    }
    EXPECT_GT(planner.graph().numVertices(), 1000u);
  }
}

INSTANTIATE_TEST_SUITE_P(Modules, EveryProcessingModule,
                         ::testing::Values("none", "rrt-star", "rrt-sharp"));

TEST(RrtSharp, PromisingVerticesHaveDijkstraDistancesAfterEveryReplan) {
  const Problem problem = testing::unitSquareProblem(2);
  PlannerOptions options;
  options.eta = 0.15;
  options.seed = 3;
  Planner planner(problem,
                  testing::modules(std::make_unique<UniformSampler>(), std::make_unique<RrtSharpProcessing>()),
                  options);
  int checked = 0;
  for (int i = 0; i < 1500; ++i) {
    planner.iterate();
    if (i % 50 != 49) continue;
    const ConnectivityGraph& g = planner.graph();
    const std::vector<double> dist = testing::dijkstra(g, planner.startVertex());
    const double best = planner.stats().bestCost;
    if (std::isfinite(best)) {
      // c_best itself is the graph's shortest distance to the goal vertex.
      EXPECT_NEAR(best, dist[planner.bestGoalVertex().value()], 1e-9);
    }
    for (std::uint32_t v = 0; v < g.numVertices(); ++v) {
      const double h = (g.state(VertexId(v)) - problem.goal->representative()).norm();
      if (dist[v] + h < best - 1e-9) {
        ASSERT_NEAR(g.g(VertexId(v)), dist[v], 1e-9) << "promising vertex " << v;
        ASSERT_NEAR(g.lmc(VertexId(v)), dist[v], 1e-9) << "promising vertex " << v;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

class Convergence : public ::testing::TestWithParam<std::string> {};

TEST_P(Convergence, ReachesWithinOnePercentOfTheStraightLine) {
  const Problem problem = testing::unitSquareProblem(2);
  const double optimum = std::sqrt(2.0) * 0.8;
  PlannerOptions options;
  options.eta = 0.1;
  options.seed = 5;
  Planner planner(problem, testing::modules(std::make_unique<InformedSampler>(), makeProcessing(GetParam())),
                  options);
  Termination t;
  t.iterations = 20000;
  t.targetCost = optimum * 1.01;
  planner.run(t);
  EXPECT_LE(planner.stats().bestCost, optimum * 1.01) << "after " << planner.stats().iterations;
  EXPECT_NEAR(planner.solutionPathCost(), planner.stats().bestCost, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Optimal, Convergence, ::testing::Values("rrt-star", "rrt-sharp"));

}  // namespace
}  // namespace lesplan
