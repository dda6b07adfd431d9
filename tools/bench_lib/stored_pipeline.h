#pragma once
/// @file stored_pipeline.h
/// `lesplan plan` arguments that re-run a trial stored in a benchmark database (`plot`'s
/// representative trials, the views of `bench -o`).
///
/// A database may come from anyone, so what it says is checked before it becomes an argument:
/// only the keys pipelineSettings() writes are accepted (sampler, growth, processing, collision,
/// refinement: registered module names; goal_bias, range, refine_share: numbers; MODULE.PARAM: a
/// parameter the module declares, its value checked by the module's ParamSpec), the environment
/// must be a registered one with parameters it declares, and free-text string parameters
/// (which may name files) are refused. Nothing taken from a database loads a plugin, names a file
/// to read or write, or becomes an option of its own: `plugin`, `env-file`, `out` and every other
/// key are refused with an Error naming the key.

#include <string>
#include <vector>

#include "bench_lib/benchmark_database.h"
#include "bench_lib/experiment_config.h"
#include "lesplan/lesplan.h"

namespace lesplan::bench {

/// Whether `planner` is an OMPL pipeline (`ompl:*`), which `lesplan plan` does not run.
[[nodiscard]] bool isOmplPlanner(const PlannerRecord& planner);

/// `lesplan plan` arguments reproducing the pipeline from its stored settings, each checked
/// against `registries` (see the file comment). Throws Error "pipeline 'NAME': setting 'KEY'
/// ..." for the first key or value that is refused.
[[nodiscard]] std::vector<std::string> planArguments(const PlannerRecord& planner,
                                                     const Registries& registries);

/// `lesplan plan` arguments selecting the experiment's environment (--env NAME, --env-param
/// KEY=VALUE ...), checked against `registries`: the environment is registered, and every
/// parameter is one it declares, with a valid value, and not free text. Throws Error naming the
/// experiment and what is refused.
[[nodiscard]] std::vector<std::string> environmentArguments(const ExperimentRecord& experiment,
                                                            const Registries& registries);

/// `lesplan plan` arguments creating environment `env` of an experiment file the way the trial
/// runner creates it: --env MODULE (EnvironmentConfig::registryName(): `moveit-problem` for a
/// problem of a problem set) and --env-param KEY=VALUE for each of its parameters. For the
/// experiment file this process runs, whose parameters may name files (the problem's scene and
/// request), unlike environmentArguments() of a database's row.
[[nodiscard]] std::vector<std::string> configEnvironmentArguments(const EnvironmentConfig& env);

/// The experiment's base seed (column `seed`); throws Error unless it is a decimal number.
[[nodiscard]] std::string baseSeed(const ExperimentRecord& experiment);

}  // namespace lesplan::bench
