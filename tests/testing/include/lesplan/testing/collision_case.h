#pragma once
/// @file collision_case.h
/// The case and fixture of the collision conformance suite (the tests: collision_conformance.h).

#include <gtest/gtest.h>

#include <memory>
#include <ostream>
#include <string>

#include "lesplan/core/collision_checker.h"
#include "lesplan/core/problem.h"
#include "lesplan/lesplan.h"
#include "lesplan/testing/conformance_case.h"

namespace lesplan::testing {

/// A collision backend under test: a registered name and its parameters.
struct CollisionCase {
  /// The registered name (registries.collision).
  std::string backend;
  /// The parameters given to registries.collision.create(); a "resolution" parameter, when the
  /// backend declares one and the case does not set it, is set to the suite's 0.01.
  Params params = {};
  /// The test-name suffix; empty: caseName(backend, params).
  std::string label = {};
  /// Set by LESPLAN_COLLISION_CONFORMANCE.
  RegistriesProvider registries = nullptr;
  /// Whether the backend handles robot worlds (lesplan::RobotWorld); the robot tests run only
  /// then. Set it with a designated initialiser: CollisionCase{.backend = "mine", .robotWorlds =
  /// false}.
  bool robotWorlds = true;
  /// Robot tests: the backend's stated tolerance (m); states whose exact clearance is within it
  /// of zero may go either way.
  double robotShell = 1e-5;

  [[nodiscard]] std::string name() const {
    return label.empty() ? caseName(backend, params) : label;
  }
  /// The backend for `environment` at motion-check resolution `resolution` (through its
  /// "resolution" parameter when it declares one; exact backends have none).
  [[nodiscard]] std::unique_ptr<CollisionChecker> make(const Environment& environment,
                                                       double resolution) const;
};
inline void PrintTo(const CollisionCase& c, std::ostream* os) {
  printCase(c.backend, c.params, *os);
}

/// The fixture of the suite (instantiate it with LESPLAN_COLLISION_CONFORMANCE).
class CollisionConformance : public ::testing::TestWithParam<CollisionCase> {};

}  // namespace lesplan::testing
