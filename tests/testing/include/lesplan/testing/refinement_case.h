#pragma once
/// @file refinement_case.h
/// The case, scenarios and fixture of the refinement conformance suite (the tests:
/// refinement_conformance.h).

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "lesplan/core/refinement.h"
#include "lesplan/lesplan.h"
#include "lesplan/testing/conformance_case.h"

namespace lesplan::testing {

/// A refinement under test: a name makeRefinement() accepts (a registered name or stages joined
/// by '+') and its parameters.
struct RefinementCase {
  std::string refinement;
  Params params = {};
  /// The test-name suffix; empty: caseName(refinement, params).
  std::string label = {};
  /// Set by LESPLAN_REFINEMENT_CONFORMANCE.
  RegistriesProvider registries = nullptr;

  [[nodiscard]] std::string name() const {
    return label.empty() ? caseName(refinement, params) : label;
  }
};
inline void PrintTo(const RefinementCase& c, std::ostream* os) {
  printCase(c.refinement, c.params, *os);
}

/// A path to refine in an environment, with an independent oracle of edge validity.
struct RefinementScenario {
  std::string name;
  std::unique_ptr<Environment> environment;
  /// Creates a fresh collision checker for the environment (through the registries).
  std::function<std::unique_ptr<CollisionChecker>()> collision;
  /// True when the segment is collision-free (exact where the scene allows it).
  std::function<bool(ConstStateRef, ConstStateRef)> edgeIsFree;
  std::vector<State> path;
};

/// The scenarios: "zigzag" (a 9-waypoint zig-zag in the obstacle-free unit square, path length),
/// "boxes" (a planner's path on boxWorld(2) with collision "cgal", exact box oracle) and
/// "potential" (a planner's path on potential-2d, whose cost-map has a closed-form gradient).
/// Built once per process from `registries`.
[[nodiscard]] const std::vector<RefinementScenario>& refinementScenarios(
    const Registries& registries);

/// The fixture of the suite (instantiate it with LESPLAN_REFINEMENT_CONFORMANCE).
class RefinementConformance : public ::testing::TestWithParam<RefinementCase> {
 protected:
  /// A new module of the case, created through makeRefinement().
  [[nodiscard]] std::unique_ptr<Refinement> makeModule() const;
  [[nodiscard]] const std::vector<RefinementScenario>& scenarios() const;
  /// Refines the scenario's path with a new module and a fresh checker; rng seeded by `seed`.
  [[nodiscard]] RefinedPath refineIn(const RefinementScenario& s, std::uint64_t seed,
                                     const Deadline& deadline) const;
  /// Checks the output contract against the scenario's path and oracle (GoogleTest failures).
  void expectContract(const RefinementScenario& s, const RefinedPath& out) const;
};

}  // namespace lesplan::testing
