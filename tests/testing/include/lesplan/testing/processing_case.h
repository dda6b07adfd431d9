#pragma once
/// @file processing_case.h
/// The case and fixture of the processing conformance suite (the tests: processing_conformance.h).

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <ostream>
#include <string>

#include "lesplan/core/planner.h"
#include "lesplan/lesplan.h"
#include "lesplan/testing/conformance_case.h"

namespace lesplan::testing {

/// What a processing module claims beyond the Processing contract; the suite checks each claim.
struct ProcessingClaims {
  /// g(v) = lmc(v) for every vertex with a parent (the contract for every module but RRT#).
  bool gEqualsLmc = true;
  /// After every iteration, every promising vertex v (Dijkstra distance d(v) over the graph's
  /// edges with d(v) + h(v) < c_best) has g(v) = lmc(v) = d(v), and c_best is the Dijkstra
  /// distance of the best goal vertex (RRT#).
  bool promisingVerticesHaveDijkstraCosts = false;
  /// With Informed sampling on the unit square, the best cost comes within 1% of the optimum in
  /// 20000 iterations (asymptotically optimal modules: RRT*, RRT#).
  bool convergesToTheOptimum = false;
};

/// A processing module under test: a registered name, its parameters and its claims.
struct ProcessingCase {
  /// The registered name (registries.processing).
  std::string processing;
  /// The parameters given to registries.processing.create().
  Params params = {};
  ProcessingClaims claims = {};
  /// The test-name suffix; empty: caseName(processing, params).
  std::string label = {};
  /// Set by LESPLAN_PROCESSING_CONFORMANCE.
  RegistriesProvider registries = nullptr;

  [[nodiscard]] std::string name() const {
    return label.empty() ? caseName(processing, params) : label;
  }
};
inline void PrintTo(const ProcessingCase& c, std::ostream* os) {
  printCase(c.processing, c.params, *os);
}

/// The fixture of the suite (instantiate it with LESPLAN_PROCESSING_CONFORMANCE).
class ProcessingConformance : public ::testing::TestWithParam<ProcessingCase> {
 protected:
  /// A planner on unitSquareEnvironment(d) with the case's processing module, the registered
  /// sampler `sampler`, "extend" growth and "none" collision, all from the case's registries.
  struct Run {
    std::unique_ptr<Environment> environment;
    std::unique_ptr<Planner> planner;
  };
  Run makeRun(int d, const std::string& sampler, std::uint64_t seed, double eta);
};

}  // namespace lesplan::testing
