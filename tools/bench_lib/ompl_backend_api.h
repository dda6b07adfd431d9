#pragma once
/// @file ompl_backend_api.h
/// The boundary between `lesplan bench` and the OMPL comparison backend library
/// (liblesplan_bench_ompl.so, tools/ompl/src/ompl_bench_backend.cpp): the only code that links
/// OMPL. The bench tools load it on first use (bench_lib/tool_module.h), or use the copy a
/// program links in (provideOmplBackend), so that commands without OMPL pipelines never map
/// OMPL. Both sides are built from the same headers in one build; kOmplBackendAbi rejects a
/// library file left from another build.

#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "bench_lib/experiment_config.h"
#include "bench_lib/trial_runner.h"

namespace lesplan::bench {

/// The backend's entry points (contracts: ompl_trial.h's omplPipelineSettings and runOmplTrial).
struct OmplBackendApi {
  std::size_t abi;  ///< kOmplBackendAbi of the library's build
  std::vector<std::pair<std::string, std::string>> (*pipelineSettings)(
      const Registries& registries, const Environment& environment, const PipelineConfig& pipeline,
      double eta);
  TrialResult (*runTrial)(const Registries& registries, const Environment& environment,
                          const PipelineConfig& pipeline, std::uint64_t seed, double eta,
                          double seconds, double period);
};

/// A fingerprint of the types that cross the boundary (a changed layout changes it).
inline constexpr std::size_t kOmplBackendAbi =
    1 + 8 * (sizeof(OmplBackendApi) + 31 * (sizeof(PipelineConfig) + 31 * sizeof(TrialResult)));

/// The library's file and its entry function: extern "C" const OmplBackendApi* NAME().
inline constexpr const char* kOmplBackendFile = "liblesplan_bench_ompl.so";
inline constexpr const char* kOmplBackendEntry = "lesplan_bench_ompl_backend";
using OmplBackendEntry = const OmplBackendApi* (*)();

/// For programs that link the backend library (the Python module, tests): makes the bench tools
/// use `api` instead of loading the library file. Call before the first OMPL pipeline.
void provideOmplBackend(const OmplBackendApi* api);

}  // namespace lesplan::bench

extern "C" const lesplan::bench::OmplBackendApi* lesplan_bench_ompl_backend();
