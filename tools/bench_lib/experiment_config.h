#pragma once
/// @file experiment_config.h
/// Experiment files (`lesplan bench EXPERIMENT.yaml`): parsing, sweep expansion, validation.
///
/// ```yaml
/// name: quick                  # required: identifies the experiment in the database
/// time: 10.0                   # required: seconds per trial (environments may override)
/// iterations: 5000             # optional iteration budget per trial (environments may
///                              # override); a trial stops at whichever budget comes first
/// trials: 100                  # default 100 (at most kMaxTrials); seed of trial i = seed + i
/// seed: 1                      # base seed (default 1)
/// goal_bias: 0.1               # default: the pipeline setting's (pipelines may override)
/// eta: 1.5                     # optional range override (environments, pipelines may override)
/// period: 0.05                 # progress period in seconds of planning time (default 0.05;
///                              # time / period <= kMaxProgressSamples)
/// strict: false                # true: a problem whose start state gives values of joints the
///                              # URDF declares fixed is an error (default: they are ignored)
/// environments:
///   - potential-6d             # a registered name, or:
///   - {name: potential-2d, params: {width: 1.0}, time: 5, eta: 0.4, iterations: 2000}
///   - {name: box, problem_set: box_panda, moveit: panda.yaml, max_problems: 20, time: 10}
///                              # every sceneNNNN.yaml/requestNNNN.yaml pair of the directory
///                              # (MotionBenchMaker's layout) with the robot of a `type: moveit`
///                              # environment file; environments box/0001, box/0002, ...
/// pipelines:
///   - name: les                # display name (default: the sampler's name)
///     sampler: {name: les, params: {p_les: 0.5}}   # or just `sampler: les`
///     growth: extend           # default extend
///     processing: rrt-sharp    # default rrt-sharp
///     collision: none          # default: the environment's backend
///     refinement: shortcut+relax   # default none; {name: relax, params: {sweeps: 20}}
///     refine_share: 0.1        # share of the motion checks refinement may use, (0, 1]
///     goal_bias: 0.1           # goal_bias, eta, refine_share, nearest_index: every pipeline
///     eta: 2.0                 # setting of `lesplan list` but seed (PipelineOptions)
///     sweep: {sampler.p_les: [0.25, 0.5, 0.75], sampler.depth: [1, 2, 3, exact]}
///   - name: ompl:RRTsharp      # "ompl:" runs OMPL's planner of that name (LESPLAN_WITH_OMPL)
///   - name: ompl:RRTsharp-informed
///     planner: RRTsharp        # the OMPL planner when the name is a variant
///     params: {informed_sampling: true}   # OMPL ParamSet values
///     sweep: {params.range: [1.0, 2.0]}   # OMPL pipelines sweep their `params`
/// ```

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lesplan/lesplan.h"

namespace lesplan::bench {

/// One environment of an experiment. A problem set (`problem_set: DIR`) expands to one
/// environment per problem, named SET/NNNN, created by the `moveit-problem` environment.
struct EnvironmentConfig {
  std::string name;
  Params params;
  double seconds = 0.0;
  /// The iteration budget of each trial (0: none; the time budget alone stops it).
  std::uint64_t iterations = 0;
  std::optional<double> eta;
  int line = 0;
  /// The registered environment that creates it; empty: `name`.
  std::string module;
  /// The problem set it belongs to (empty for other environments) and its problem's number.
  std::string problemSet;
  std::string problemId;
  /// Set by checkExperiment() for a problem of a problem set: why it is invalid (it does not
  /// load, or its start or goal is in collision; no trial runs on it), empty when valid; and the
  /// URDF-fixed joints whose start-state values it ignored (Environment::ignoredJoints).
  std::string invalid;
  std::vector<std::string> ignoredJoints;
  /// Set by checkExperiment(): the environment's warnings (Environment::warnings).
  std::vector<std::string> warnings;
  [[nodiscard]] const std::string& registryName() const { return module.empty() ? name : module; }
};

/// One pipeline after sweep expansion: `spec` has everything but the seed.
struct PipelineConfig {
  std::string name;
  PipelineSpec spec;
  /// Lines of the sampler, growth, processing, collision and refinement entries (for error
  /// messages).
  int line = 0;
  int moduleLines[5] = {0, 0, 0, 0, 0};
  /// OMPL pipelines (name "ompl:..."): OMPL's planner class name and its ParamSet values; empty
  /// for lesplan pipelines. Only spec.collision, spec.goalBias and spec.eta apply to them.
  std::string omplPlanner;
  Params omplParams;
  [[nodiscard]] bool isOmpl() const { return !omplPlanner.empty(); }
};

struct ExperimentConfig {
  std::string file;
  std::string name;
  int trials = 100;
  std::uint64_t seed = 1;
  double seconds = 0.0;
  std::uint64_t iterations = 0;  ///< 0: no iteration budget
  double period = 0.05;
  /// Values of URDF-fixed joints in a problem's start state are an error (`strict`, --strict).
  bool strict = false;
  /// experimentFileHash() of the file's text: which file the experiment's runs came from.
  std::string fileHash;
  std::vector<EnvironmentConfig> environments;
  std::vector<PipelineConfig> pipelines;
};

/// Bounds of an experiment file's numeric keys (besides finiteness and sign): a trial records
/// one progress sample per `period` of planning time, so time / period is at most
/// kMaxProgressSamples for every environment's time budget (about 6 MB of samples per running
/// trial, and as many progress rows per trial in the database); `trials` is at most kMaxTrials.
constexpr double kMaxProgressSamples = 100000;
constexpr std::int64_t kMaxTrials = 1000000;
/// Caps of an experiment's size, far above a real study's (a few dozen pipelines, environments
/// or problems, a hundred trials), checked before anything is expanded or run: the pipelines
/// after sweep expansion (a sweep's size is the product of its value lists), and the trials
/// (environments x pipelines x trials).
constexpr std::uint64_t kMaxPipelines = 10000;
constexpr std::uint64_t kMaxTotalTrials = 10000000;

/// Reads and expands an experiment file; throws Error "FILE:LINE: key 'KEY': problem (valid
/// keys: ...)" for unknown keys and bad values.
[[nodiscard]] ExperimentConfig loadExperimentFile(const std::string& path);
/// Same, from YAML text (`file` names it in messages).
[[nodiscard]] ExperimentConfig parseExperiment(const std::string& yaml, const std::string& file);

/// Throws Error naming the file unless environments x pipelines x trials of `config` is at most
/// kMaxTotalTrials (parseExperiment() calls it; call it again after changing the trial count).
void checkTrialCount(const ExperimentConfig& config);

/// Checks every module name and parameter, and creates every environment once, through the
/// registries; throws Error naming the file and line. Call before running any trial.
/// A problem of a problem set that does not load, or whose start or goal a pipeline rejects (in
/// collision, ...), is not an error: it is marked EnvironmentConfig::invalid with the reason
/// (the first error), unless every problem of its set is invalid (an error naming the first,
/// since then the robot file or a pipeline is the likelier cause). The URDF-fixed joints a
/// problem ignored are recorded in EnvironmentConfig::ignoredJoints; with config.strict they
/// are an error.
void checkExperiment(ExperimentConfig& config, const Registries& registries);
/// checkExperiment() of a copy of `config`.
void validateExperiment(const ExperimentConfig& config, const Registries& registries);

/// The pipeline's parameters with defaults filled in, as "key = value" lines (the OMPL planner's
/// common properties), sorted by key.
[[nodiscard]] std::vector<std::pair<std::string, std::string>> pipelineSettings(
    const PipelineConfig& pipeline, const Registries& registries, double eta);

/// The range a pipeline uses on an environment (pipeline, environment, then the default).
[[nodiscard]] double resolvedEta(const PipelineConfig& pipeline, const EnvironmentConfig& env,
                                 double environmentDefault);

/// Canonical JSON text of what determines one environment's experiment (name, environment and its
/// resolved parameters, time budget, base seed, period; not the trial count nor the pipelines,
/// which are identified by their plannerConfigs row), and its 64-bit FNV-1a hash in hex: with the
/// name, the experiment's identity for resume. Adding trials or pipelines resumes the experiment.
[[nodiscard]] std::string resolvedConfigJson(const ExperimentConfig& config,
                                             const EnvironmentConfig& env,
                                             const Registries& registries);
[[nodiscard]] std::string configHash(const std::string& text);

/// The identity of an experiment file (its text `yaml`): stored with every experiments row it
/// creates, so that `lesplan merge` joins only databases of one experiment file. 64-bit FNV-1a of
/// the text, in hex.
[[nodiscard]] std::string experimentFileHash(const std::string& yaml);

/// The identity of one environment of an experiment, for resume and for comparing databases:
/// `config` is resolvedConfigJson() with, under "files" (when the environment reads any), the
/// fnv1aHex of the contents of every file creating the environment reads (environment, robot,
/// scene, URDF, SRDF, allowed-collision, point-cloud, mesh and problem files), keyed by their
/// path relative to the experiment file's folder; `hash` is its configHash. Two identities are
/// equal when the experiment's settings and every file's contents are. `environment` is the
/// environment, created once for it; null for an environment marked invalid that does not load
/// (the files it read before the error are in the identity).
struct ExperimentIdentity {
  std::string config;
  std::string hash;
  std::unique_ptr<Environment> environment;
};
[[nodiscard]] ExperimentIdentity experimentIdentity(const ExperimentConfig& config,
                                                    const EnvironmentConfig& env,
                                                    const Registries& registries);

/// How a stored identity's config text relates to a new one of the same name.
struct IdentityMatch {
  enum class Kind {
    kSame,          ///< equal
    kChangedFile,   ///< equal settings; the contents of `file` differ (or it is read by one only)
    kWithoutFiles,  ///< equal settings; stored before file contents were part of the identity
    kOther,         ///< other settings: another experiment of the same name
  };
  Kind kind = Kind::kOther;
  std::string file;
};
[[nodiscard]] IdentityMatch compareIdentities(const std::string& stored,
                                              const std::string& current);

}  // namespace lesplan::bench
