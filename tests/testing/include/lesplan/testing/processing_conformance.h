#pragma once
/// @file processing_conformance.h
/// The processing conformance suite: properties every graph-processing module must have (the
/// contract in lesplan/core/processing.h), as a value-parameterised GoogleTest over registered
/// modules.
///
/// Use, in exactly one .cpp file of a test executable linking lesplan::testing (and
/// GTest::gtest_main), at global namespace scope:
/// ```
/// #include "lesplan/testing/processing_conformance.h"
///
/// const lesplan::Registries& myRegistries();  // registerBuiltins() + my module
///
/// LESPLAN_PROCESSING_CONFORMANCE(Mine, myRegistries,
///     lesplan::testing::ProcessingCase{"my-rewiring", {}, {.convergesToTheOptimum = true}});
/// ```
/// The suite plans on the obstacle-free unit-cost box with planners built from the registries
/// ("uniform" or "informed" sampler, "extend" growth, "none" collision) and checks, for every
/// module: the start has g = lmc = 0; after thousands of iterations (2-D and 4-D) children lists
/// are the inverse of the parent map, the tree is acyclic and rooted at the start, every tree edge
/// is a graph edge with its cached cost, lmc(v) = g(parent) + c(parent, v), and g = lmc unless the
/// case says otherwise; the best cost is min lmc over the goal vertices and equals the solution
/// path's recomputed cost; the same seed gives the same graph bit for bit. The claims of
/// ProcessingClaims are checked for the cases that make them (the other cases skip those tests).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "lesplan/testing/processing_case.h"
#include "lesplan/testing/tree_checks.h"

namespace lesplan::testing {

TEST_P(ProcessingConformance, TreeInvariantsHoldAfterThousandsOfIterations) {
  for (int d : {2, 4}) {
    Run r = makeRun(d, "uniform", 11, 0.2);
    const Planner& planner = *r.planner;
    EXPECT_EQ(planner.graph().g(planner.startVertex()), 0.0);
    EXPECT_EQ(planner.graph().lmc(planner.startVertex()), 0.0);
    for (int block = 0; block < 6; ++block) {
      Termination t;
      t.iterations = 500;
      r.planner->run(t);
      const ConnectivityGraph& g = planner.graph();
      expectChildrenConsistent(g);
      expectAcyclic(g, planner.startVertex());
      expectCostsConsistent(g, GetParam().claims.gEqualsLmc);
      EXPECT_EQ(g.g(planner.startVertex()), 0.0);
      EXPECT_FALSE(g.parent(planner.startVertex()).valid());
      if (::testing::Test::HasFailure()) return;
    }
    EXPECT_GT(planner.graph().numVertices(), 1000u);
  }
}

TEST_P(ProcessingConformance, BestCostIsTheSolutionPathCost) {
  for (int d : {2, 3}) {
    Run r = makeRun(d, "informed", 5, 0.1);
    for (int block = 0; block < 4; ++block) {
      Termination t;
      t.iterations = 1000;
      r.planner->run(t);
      const Planner& planner = *r.planner;
      const double best = planner.stats().bestCost;
      double minLmc = kInfinity;
      for (VertexId v : planner.goalVertices()) minLmc = std::min(minLmc, planner.graph().lmc(v));
      EXPECT_EQ(best, minLmc) << "d = " << d;
      if (!std::isfinite(best)) continue;
      EXPECT_EQ(planner.graph().lmc(planner.bestGoalVertex()), best);
      EXPECT_NEAR(planner.solutionPathCost(), best, 1e-9 * best) << "d = " << d;
    }
    EXPECT_TRUE(r.planner->stats().bestCost < kInfinity) << "d = " << d;
  }
}

TEST_P(ProcessingConformance, SameSeedGivesTheSameGraph) {
  Run a = makeRun(3, "uniform", 7, 0.2), b = makeRun(3, "uniform", 7, 0.2);
  Termination t;
  t.iterations = 2000;
  a.planner->run(t);
  b.planner->run(t);
  expectSameGraph(a.planner->graph(), b.planner->graph());
  EXPECT_EQ(a.planner->stats().bestCost, b.planner->stats().bestCost);
  EXPECT_EQ(a.planner->graph().rewirings(), b.planner->graph().rewirings());
}

TEST_P(ProcessingConformance, PromisingVerticesHaveDijkstraCostsAfterEveryIteration) {
  if (!GetParam().claims.promisingVerticesHaveDijkstraCosts) GTEST_SKIP() << "not claimed";
  Run r = makeRun(2, "uniform", 3, 0.15);
  Planner& planner = *r.planner;
  const Problem& problem = r.environment->problem;
  int checked = 0;
  for (int i = 0; i < 1500; ++i) {
    planner.iterate();
    if (i % 50 != 49) continue;
    const ConnectivityGraph& g = planner.graph();
    const std::vector<double> dist = dijkstra(g, planner.startVertex());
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

TEST_P(ProcessingConformance, ReachesWithinOnePercentOfTheStraightLine) {
  if (!GetParam().claims.convergesToTheOptimum) GTEST_SKIP() << "not claimed";
  Run r = makeRun(2, "informed", 5, 0.1);
  const double optimum = std::sqrt(2.0) * 0.8;
  Termination t;
  t.iterations = 20000;
  t.targetCost = optimum * 1.01;
  r.planner->run(t);
  EXPECT_LE(r.planner->stats().bestCost, optimum * 1.01)
      << "after " << r.planner->stats().iterations;
  EXPECT_NEAR(r.planner->solutionPathCost(), r.planner->stats().bestCost, 1e-9);
}

}  // namespace lesplan::testing

/// Instantiates the processing conformance suite under `Prefix` for the given ProcessingCase
/// values, created through the registries `registriesProvider()` returns (a RegistriesProvider).
/// Use at global namespace scope, in one source file (the expansion opens namespace
/// lesplan::testing).
#define LESPLAN_PROCESSING_CONFORMANCE(Prefix, registriesProvider, ...)                        \
  namespace lesplan::testing {                                                                 \
  INSTANTIATE_TEST_SUITE_P(                                                                    \
      Prefix, ProcessingConformance,                                                           \
      ::testing::ValuesIn(bindRegistries(registriesProvider,                                   \
                                         std::vector<ProcessingCase>{__VA_ARGS__})),           \
      [](const ::testing::TestParamInfo<ProcessingCase>& info) { return info.param.name(); }); \
  }
