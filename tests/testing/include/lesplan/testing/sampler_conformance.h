#pragma once
/// @file sampler_conformance.h
/// The sampler conformance suite: properties every sampler must have, as a value-parameterised
/// GoogleTest over registered samplers.
///
/// Use, in exactly one .cpp file of a test executable linking lesplan::testing (and
/// GTest::gtest_main), at global namespace scope:
/// ```
/// #include "lesplan/testing/sampler_conformance.h"
///
/// const lesplan::Registries& myRegistries() {
///   static const lesplan::Registries r = [] {
///     lesplan::Registries x;
///     lesplan::registerBuiltins(x);
///     registerMySampler(x);  // or lesplan::loadPlugin("libmine.so", x)
///     return x;
///   }();
///   return r;
/// }
///
/// LESPLAN_SAMPLER_CONFORMANCE(Mine, myRegistries,
///                             lesplan::testing::SamplerCase{"my-sampler"},
///                             lesplan::testing::SamplerCase{"my-sampler", {{"k", 3.0}}});
/// ```
/// Each case names a registered sampler and its parameters. The suite drives a fresh sampler per
/// planner through real planners built from the same registries ("extend" growth, "rrt-star" or
/// "rrt-sharp" processing, "none" collision; the obstacle-free unit-cost box) and checks: samples
/// are finite and inside the bounds before and after the first solution, also when drawn directly
/// from the grown tree; the same seed gives the same sample sequence and another seed another;
/// thousands of iterations of update() with the planners' ChangeLogs keep it working (tree
/// invariants, the solution is a real path); counters() does not throw before setup, during and
/// after planning.

#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "lesplan/testing/sampler_case.h"
#include "lesplan/testing/tree_checks.h"

namespace lesplan::testing {

TEST_P(SamplerConformance, SamplesAreFiniteAndInBoundsBeforeAndAfterASolution) {
  for (int d : {2, 4}) {
    Run r = makeRun(d, "rrt-sharp", 3, d == 2 ? 0.05 : 0.2);
    Termination t;
    t.iterations = 3000;
    r.planner->run(t);
    ASSERT_TRUE(r.planner->stats().bestCost < kInfinity) << "d = " << d;
    EXPECT_GT(r.planner->stats().firstSolutionIteration, 0u);
    EXPECT_GT(r.recorder->samplesAfterSolution(), 500u);
    EXPECT_EQ(r.recorder->outOfBounds(), 0u) << "d = " << d;
    // Direct sampling from the grown tree, with another generator.
    const PlannerView view = r.planner->view();
    Rng rng(123);
    State x(d);
    for (int i = 0; i < 2000; ++i) {
      r.planner->sampler().sample(view, rng, x);
      ASSERT_TRUE(x.allFinite() && view.space.contains(x)) << x.transpose();
    }
  }
}

TEST_P(SamplerConformance, SameSeedGivesTheSameSampleSequence) {
  Run a = makeRun(3, "rrt-sharp", 7), b = makeRun(3, "rrt-sharp", 7),
      c = makeRun(3, "rrt-sharp", 8);
  Termination t;
  t.iterations = 2500;
  a.planner->run(t);
  b.planner->run(t);
  c.planner->run(t);
  const std::vector<double>& sa = a.recorder->samples();
  const std::vector<double>& sb = b.recorder->samples();
  ASSERT_EQ(sa.size(), sb.size());
  EXPECT_EQ(0, std::memcmp(sa.data(), sb.data(), sa.size() * sizeof(double)));
  EXPECT_NE(sa, c.recorder->samples());
}

TEST_P(SamplerConformance, StaysConsistentWithRealChangeLogsOverThousandsOfIterations) {
  for (const char* name : {"rrt-star", "rrt-sharp"}) {
    Run r = makeRun(2, name, 11, 0.05);
    for (int block = 0; block < 5; ++block) {
      Termination t;
      t.iterations = 1000;
      r.planner->run(t);
      const ConnectivityGraph& g = r.planner->graph();
      expectChildrenConsistent(g);
      expectAcyclic(g, r.planner->startVertex());
      CounterList counters;
      EXPECT_NO_THROW(r.planner->sampler().counters(counters));
    }
    EXPECT_EQ(r.recorder->updates(), 5000u) << name;
    EXPECT_EQ(r.recorder->outOfBounds(), 0u) << name;
    EXPECT_TRUE(r.planner->stats().bestCost < kInfinity) << name;
    // The solution is a real path of the tree.
    EXPECT_NEAR(r.planner->solutionPathCost(), r.planner->stats().bestCost,
                1e-9 * r.planner->stats().bestCost)
        << name;
  }
}

TEST_P(SamplerConformance, CountersDoNotThrow) {
  std::unique_ptr<Sampler> fresh = GetParam().make();
  CounterList out;
  EXPECT_NO_THROW(fresh->counters(out));
  Run r = makeRun(2, "rrt-sharp", 1);
  EXPECT_NO_THROW(r.planner->sampler().counters(out));
  Termination t;
  t.iterations = 500;
  r.planner->run(t);
  out.clear();
  EXPECT_NO_THROW(out = r.planner->moduleCounters());
  for (const auto& [name, value] : out) EXPECT_FALSE(name.empty());
}

}  // namespace lesplan::testing

/// Instantiates the sampler conformance suite under `Prefix` for the given SamplerCase values,
/// created through the registries `registriesProvider()` returns (a RegistriesProvider). Use at
/// global namespace scope, in one source file (the expansion opens namespace lesplan::testing).
#define LESPLAN_SAMPLER_CONFORMANCE(Prefix, registriesProvider, ...)                        \
  namespace lesplan::testing {                                                              \
  INSTANTIATE_TEST_SUITE_P(                                                                 \
      Prefix, SamplerConformance,                                                           \
      ::testing::ValuesIn(bindRegistries(registriesProvider,                                \
                                         std::vector<SamplerCase>{__VA_ARGS__})),           \
      [](const ::testing::TestParamInfo<SamplerCase>& info) { return info.param.name(); }); \
  }
