#pragma once
/// @file refinement_conformance.h
/// The refinement conformance suite: the Refinement contract (lesplan/core/refinement.h) checked
/// on paths of three scenarios (refinement_case.h), as a value-parameterised GoogleTest.
///
/// Use, in exactly one .cpp file of a test executable linking lesplan::testing (and
/// GTest::gtest_main), at global namespace scope:
/// ```
/// #include "lesplan/testing/refinement_conformance.h"
///
/// const lesplan::Registries& myRegistries();  // registerBuiltins() + my module
///
/// LESPLAN_REFINEMENT_CONFORMANCE(Mine, myRegistries,
///                                lesplan::testing::RefinementCase{"my-refinement", {}});
/// ```
/// Checked: the output starts and ends at the input's states, every state is inside the bounds,
/// every edge is free by an independent oracle and by a fresh collision checker, the reported
/// costs are the objective's, the cost never goes up; the same seed gives the same path; a zero
/// or short deadline is respected (and the contract still holds); bad inputs are refused.

#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "lesplan/testing/refinement_case.h"

namespace lesplan::testing {

TEST_P(RefinementConformance, KeepsEndpointsValidEdgesAndNeverRaisesTheCost) {
  for (const RefinementScenario& s : scenarios()) {
    expectContract(s, refineIn(s, 7, Deadline::never()));
  }
}

TEST_P(RefinementConformance, SameSeedGivesTheSamePath) {
  for (const RefinementScenario& s : scenarios()) {
    const RefinedPath a = refineIn(s, 11, Deadline::never());
    const RefinedPath b = refineIn(s, 11, Deadline::never());
    ASSERT_EQ(a.states.size(), b.states.size()) << s.name;
    for (std::size_t i = 0; i < a.states.size(); ++i) {
      EXPECT_TRUE(a.states[i] == b.states[i]) << s.name << ": state " << i;
    }
    EXPECT_FALSE(a.deadlineReached) << s.name;
  }
}

TEST_P(RefinementConformance, RespectsAZeroOrShortDeadline) {
  using Clock = std::chrono::steady_clock;
  for (const RefinementScenario& s : scenarios()) {
    for (double budget : {0.0, 0.002}) {
      const auto t0 = Clock::now();
      const RefinedPath out = refineIn(s, 5, Deadline::after(budget));
      const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
      // The refinement itself must stop at the deadline; the slack covers the one candidate
      // change it may finish and the setup of this test (module and checker creation).
      EXPECT_LT(seconds, budget + 0.05) << s.name << ", budget " << budget;
      expectContract(s, out);
    }
  }
}

TEST_P(RefinementConformance, RefusesBadPaths) {
  const RefinementScenario& s = scenarios().front();
  const std::unique_ptr<Refinement> module = makeModule();
  const std::unique_ptr<CollisionChecker> checker = s.collision();
  const Problem& p = s.environment->problem;
  const RefinementContext context{p.space, *p.objective, *checker};
  Rng rng(1);
  const std::vector<State> one{s.path.front()};
  EXPECT_THROW((void)module->refine(one, context, rng, Deadline::never()), Error);
  std::vector<State> wrong = s.path;
  wrong[1] = State::Zero(3);
  EXPECT_THROW((void)module->refine(wrong, context, rng, Deadline::never()), Error);
  std::vector<State> outside = s.path;
  outside[1] = State::Constant(2, 2.0);
  EXPECT_THROW((void)module->refine(outside, context, rng, Deadline::never()), Error);
}

}  // namespace lesplan::testing

/// Instantiates the refinement conformance suite under `Prefix` for the given RefinementCase
/// values, created through the registries `registriesProvider()` returns (a RegistriesProvider).
/// Use at global namespace scope, in one source file (the expansion opens namespace
/// lesplan::testing).
#define LESPLAN_REFINEMENT_CONFORMANCE(Prefix, registriesProvider, ...)                        \
  namespace lesplan::testing {                                                                 \
  INSTANTIATE_TEST_SUITE_P(                                                                    \
      Prefix, RefinementConformance,                                                           \
      ::testing::ValuesIn(bindRegistries(registriesProvider,                                   \
                                         std::vector<RefinementCase>{__VA_ARGS__})),           \
      [](const ::testing::TestParamInfo<RefinementCase>& info) { return info.param.name(); }); \
  }
