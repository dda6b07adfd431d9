#pragma once
/// @file ompl_runner.h
/// One OMPL 1.5 planner trial on a lesplan environment: what `lesplan bench` calls for
/// the pipelines named `ompl:RRTsharp`, `ompl:RRTXstatic`, ... This header includes no OMPL
/// header: the bench runner only needs lesplan types and to link lesplan::ompl.
///
/// Seeding caveat. OMPL draws every generator's seed from one process-wide seed generator, and
/// ompl::RNG::setSeed only makes runs reproducible when it is called before the first OMPL RNG of
/// the process exists. runOmplPlanner calls setSeed(seed) before it creates anything random
/// (silencing OMPL's "Random number generation already started" error for later calls); in OMPL
/// 1.5.2 a later setSeed still re-seeds that generator, so RNGs created afterwards follow the new
/// seed, but (1) this is not an OMPL guarantee, (2) RNGs created concurrently by another thread
/// draw from the same stream, so trials running in parallel threads are NOT reproducible, and
/// (3) time-budgeted runs are not reproducible anyway (the iteration count depends on the load).
/// For reproducible OMPL trials run them one at a time (jobs 1 for OMPL pipelines) or one trial
/// per process. OMPL's seed is 32-bit and non-zero: omplSeed(seed) folds the 64-bit seed.

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "lesplan/core/collision_checker.h"
#include "lesplan/core/params.h"
#include "lesplan/core/pipeline_builder.h"
#include "lesplan/core/problem.h"
#include "lesplan/core/registry.h"

namespace lesplan::ompl_backend {

/// The planners the backend runs, by OMPL's class name: RRTsharp, RRTXstatic, InformedRRTstar,
/// RRTstar, BITstar, ABITstar, AITstar.
[[nodiscard]] const std::vector<std::string>& omplPlannerNames();

/// The prefix of experiment pipeline names that select this backend ("ompl:").
inline constexpr std::string_view kPipelinePrefix = "ompl:";
/// True for "ompl:NAME" (any NAME; check it with validateOmplPlanner).
[[nodiscard]] bool isOmplPipelineName(std::string_view pipelineName);
/// "ompl:RRTsharp" -> "RRTsharp"; throws Error unless isOmplPipelineName.
[[nodiscard]] std::string omplPlannerFromPipelineName(std::string_view pipelineName);

/// OMPL's 32-bit non-zero seed for a lesplan seed: (low 32 bits XOR high 32 bits), 0 -> 1.
[[nodiscard]] std::uint32_t omplSeed(std::uint64_t seed);

/// OMPL's PlannerStatus::StatusType values (also the `status` enum of OMPL's logs and of
/// lesplan::bench::RunStatus, which has the same numbers).
enum class OmplStatus : std::int64_t {
  kUnknown = 0,
  kInvalidStart = 1,
  kInvalidGoal = 2,
  kUnrecognizedGoalType = 3,
  kTimeout = 4,
  kApproximateSolution = 5,
  kExactSolution = 6,
  kCrash = 7,
  kAbort = 8,
};

/// One sample of the progress grid.
struct OmplProgress {
  double time = 0.0;                        ///< planning time (s), excluding callback time
  double bestCost = kInfinity;              ///< OMPL's "best cost" property (inf without solution)
  std::optional<std::uint64_t> iterations;  ///< "iterations", when the planner reports it
  std::optional<std::uint64_t> vertices;    ///< "motions" / "vertices", when the planner reports it
  std::uint64_t stateChecks = 0;            ///< lesplan collision counters so far
  std::uint64_t motionChecks = 0;
};
using OmplProgressFn = std::function<void(const OmplProgress&)>;

/// What one trial measured.
struct OmplRunResult {
  std::string planner;  ///< OMPL's planner name ("RRTsharp")
  std::uint32_t omplSeed = 0;
  OmplStatus status = OmplStatus::kUnknown;
  double planningTime = 0.0;             ///< seconds inside solve(), excluding callbacks
  double firstSolutionTime = kInfinity;  ///< planning time of the first exact solution
  double firstSolutionCost = kInfinity;
  /// Cost of the final exact solution path, recomputed with lesplan's edgeCost (inf without one).
  double finalCost = kInfinity;
  std::optional<std::uint64_t> iterations;  ///< final "iterations" property, if reported
  std::uint64_t vertices = 0;               ///< vertices of the final PlannerData
  std::uint64_t edges = 0;                  ///< edges of the final PlannerData
  CollisionCounters collision;              ///< lesplan checker counters of the whole trial
  std::vector<State> solutionPath;          ///< exact solution states, start first (empty if none)
  double solutionLength = kInfinity;        ///< Euclidean length of solutionPath
  /// Every OMPL parameter of the configured planner, sorted, as (name, value): the planner's
  /// "common properties" of OMPL's benchmark logs.
  std::vector<std::pair<std::string, std::string>> settings;
  /// The progress grid (also passed to the callback as it is sampled).
  std::vector<OmplProgress> progress;
};

/// Everything that selects one OMPL trial.
struct OmplTrialSpec {
  std::string planner;  ///< one of omplPlannerNames()
  /// OMPL ParamSet values (range, goal_bias, rewire_factor, use_k_nearest, informed_sampling, ...)
  /// applied after the defaults below; unknown keys or rejected values throw Error.
  Params params;
  /// Collision backend by registry name; empty name = the environment's defaultCollision.
  ModuleSpec collision{"", {}};
  double seconds = 1.0;  ///< planning-time budget (> 0)
  std::uint64_t seed = 1;
  /// The range; <= 0 or unset means the environment's defaultEta.
  std::optional<double> eta;
  /// The experiment's goal bias: overrides the default where the planner has goal_bias
  /// (ignored by planners without it, e.g. BIT*); `params` can still override it.
  std::optional<double> goalBias;
  double period = 0.05;  ///< progress grid (s of planning time, > 0)
};

/// The defaults the runner applies before `params` (only where the planner has the parameter):
/// range = eta (the problem's step, as lesplan's planners use it) and goal_bias = PipelineOptions'
/// default (OMPL's own default is the same). Every other parameter keeps OMPL's default, the
/// near-set rule among them (OMPL 1.5.2: use_k_nearest = 1 and rewire_factor = 1.1 for RRT*, RRT#,
/// RRTXstatic and BIT*, rewire_factor = 1.0 for AIT*); an experiment that wants OMPL's radius rule
/// says so in the pipeline's `params`.
[[nodiscard]] Params defaultOmplParams(double eta);

/// Creates the planner on the environment and applies the defaults and `params` without planning:
/// the check an experiment loader runs before any trial. Returns the resulting settings (as
/// OmplRunResult::settings). Throws Error for an unknown planner (listing the known ones), an
/// unknown parameter (listing the planner's OMPL parameters) or a rejected value.
std::vector<std::pair<std::string, std::string>> validateOmplPlanner(const Registries& registries,
                                                                     const Environment& environment,
                                                                     const OmplTrialSpec& spec);

/// Runs one trial: builds an OmplAdapter (collision checker made through `registries`), seeds
/// OMPL (see the caveat above), creates and configures the planner, and calls solve() with a
/// termination condition that stops after spec.seconds of planning time and samples the progress
/// properties every spec.period of planning time (from the planner's own thread, through the
/// termination condition, so the properties are read between iterations; the callback's time is
/// excluded from the planning time). A final sample is taken when solve() returns. Throws Error
/// for bad names, parameters, budgets or environments; never calls `progress` after returning.
/// Thread safety: each call builds its own adapter; see the seeding caveat for parallel calls.
[[nodiscard]] OmplRunResult runOmplPlanner(const Registries& registries,
                                           const Environment& environment,
                                           const OmplTrialSpec& spec,
                                           const OmplProgressFn& progress = {});

/// The convenience form: the environment's default collision backend, created
/// through a process-wide Registries filled by registerBuiltins() (built once, thread-safe).
/// eta <= 0 means the environment's defaultEta.
[[nodiscard]] OmplRunResult runOmplPlanner(const Environment& environment,
                                           const std::string& plannerName,
                                           const Params& plannerParams, double seconds,
                                           std::uint64_t seed, double eta,
                                           const OmplProgressFn& progress = {});

}  // namespace lesplan::ompl_backend
