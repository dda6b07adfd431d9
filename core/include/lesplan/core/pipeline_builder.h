#pragma once
/// @file pipeline_builder.h
/// Composing a planner from registered module names and parameters.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "lesplan/core/planner.h"
#include "lesplan/core/registry.h"

namespace lesplan {

/// A module chosen by name, with the user's parameters.
struct ModuleSpec {
  std::string name;
  Params params;
};

/// A whole pipeline by name: what `lesplan plan` and experiment files describe.
struct PipelineSpec {
  ModuleSpec sampler{"informed", {}};
  ModuleSpec growth{"extend", {}};
  ModuleSpec processing{"rrt-sharp", {}};
  /// Empty name: the environment's default collision backend.
  ModuleSpec collision{"", {}};
  /// Probability of sampling the goal (wraps the sampler in GoalBiasSampler when > 0).
  double goalBias = 0.05;
  /// Range; the environment's default when unset.
  std::optional<double> eta;
  std::uint64_t seed = 1;
};

/// Builds the modules through the registries and the planner for the environment's problem.
/// The environment must outlive the planner. Throws Error for unknown names, bad parameters,
/// eta <= 0, a start or goal in collision, ...
[[nodiscard]] std::unique_ptr<Planner> buildPlanner(const Registries& registries,
                                                    const Environment& environment,
                                                    const PipelineSpec& spec);

/// Registers the growth modules of core ("extend").
void registerGrowth(Registries& registries);

}  // namespace lesplan
