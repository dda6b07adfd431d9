#pragma once
/// @file sampler_case.h
/// The case and fixture of the sampler conformance suite (the tests: sampler_conformance.h).

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <ostream>
#include <string>

#include "lesplan/core/planner.h"
#include "lesplan/lesplan.h"
#include "lesplan/testing/conformance_case.h"
#include "lesplan/testing/recording_sampler.h"

namespace lesplan::testing {

/// A sampler under test: a registered name and the parameters it is created with.
struct SamplerCase {
  /// The registered name (registries.samplers).
  std::string sampler;
  /// The parameters given to registries.samplers.create().
  Params params = {};
  /// The test-name suffix; empty: caseName(sampler, params).
  std::string label = {};
  /// Set by LESPLAN_SAMPLER_CONFORMANCE.
  RegistriesProvider registries = nullptr;

  [[nodiscard]] std::string name() const {
    return label.empty() ? caseName(sampler, params) : label;
  }
  /// A fresh sampler.
  [[nodiscard]] std::unique_ptr<Sampler> make() const {
    return registriesOf(registries).samplers.create(sampler, params);
  }
};
inline void PrintTo(const SamplerCase& c, std::ostream* os) { printCase(c.sampler, c.params, *os); }

/// The fixture of the suite (instantiate it with LESPLAN_SAMPLER_CONFORMANCE).
class SamplerConformance : public ::testing::TestWithParam<SamplerCase> {
 protected:
  /// A planner on unitSquareEnvironment(d) whose sampler is the case's, wrapped in a recorder.
  struct Run {
    std::unique_ptr<Environment> environment;
    std::unique_ptr<Planner> planner;
    RecordingSampler* recorder = nullptr;
  };
  Run makeRun(int d, const std::string& processing, std::uint64_t seed, double eta = 0.2);
};

}  // namespace lesplan::testing
