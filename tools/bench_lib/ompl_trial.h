#pragma once
/// @file ompl_trial.h
/// OMPL pipelines of `lesplan bench`: an experiment pipeline whose name starts with
/// `ompl:` runs one of OMPL 1.5's planners through tools/ompl's adapter instead of a lesplan
/// pipeline, and its trials land in the same database, on the same progress grid.
///
/// The backend is optional (CMake option LESPLAN_WITH_OMPL). Without it, validation of an
/// experiment that names an OMPL pipeline fails with an error saying how to enable it. With it,
/// the backend is the library liblesplan_bench_ompl.so (ompl_backend_api.h), loaded by the first
/// call below (or linked into the program); a missing library file is the same error, naming the
/// paths looked at.
///
/// Seeding: OMPL seeds every generator from one process-wide generator, and some planners create
/// generators inside solve(). OMPL trials therefore run one at a time (a process-wide lock held
/// for the whole trial); lesplan trials still run beside them on the other workers.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "bench_lib/experiment_config.h"
#include "bench_lib/trial_runner.h"

namespace lesplan::bench {

/// True when this build has the OMPL comparison backend and its library loads (it is loaded
/// here on first use).
[[nodiscard]] bool omplBackendAvailable();

/// Creates and configures the pipeline's OMPL planner on `environment` without planning, and
/// returns its settings (OMPL's parameters plus collision and goal bias), sorted by name.
/// Throws Error for an unknown planner or parameter (listing the valid ones), a rejected value,
/// or a build without the backend.
[[nodiscard]] std::vector<std::pair<std::string, std::string>> omplPipelineSettings(
    const Registries& registries, const Environment& environment, const PipelineConfig& pipeline,
    double eta);

/// Runs one OMPL trial and maps what OMPL measured onto a TrialResult: OMPL's status, best and
/// first-solution cost and time, iterations where the planner reports them (otherwise
/// `iterationsKnown` is false and the database stores NULL), vertices and edges of the final
/// planner data, lesplan's collision counters, and the solution path's length and cost (cost
/// recomputed with lesplan's objective). Never throws for planner errors (they become kCrash).
[[nodiscard]] TrialResult runOmplTrial(const Registries& registries, const Environment& environment,
                                       const PipelineConfig& pipeline, std::uint64_t seed,
                                       double eta, double seconds, double period);

}  // namespace lesplan::bench
