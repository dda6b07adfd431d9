#pragma once
/// @file pipeline_builder.h
/// Composing a planner from registered module names and parameters.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "lesplan/core/planner.h"
#include "lesplan/core/refinement.h"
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
  /// Path refinement on each new best solution (makeRefinement(): a registered name or stages
  /// joined by '+'); "none" runs nothing and leaves the planner exactly as without refinement.
  ModuleSpec refinement{"none", {}};
  /// The share of the run's motion checks refinement may use (RefinementSchedule: refine_share).
  double refineShare = RefinementSchedule{}.share;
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

/// Registers the refinement modules of core: none, shortcut, partial-shortcut, reduce, relax.
void registerRefinement(Registries& registries);

/// The refinement a spec names. A registered name creates that module with spec.params. Names
/// joined by '+' ("shortcut+relax") create a ChainRefinement of those modules in that order; its
/// parameters are then given as STAGE.KEY (relax.sweeps=20), each applied to every stage named
/// STAGE. Throws Error for unknown names (listing the registered ones) and bad parameters.
[[nodiscard]] std::unique_ptr<Refinement> makeRefinement(const Registries& registries,
                                                         const ModuleSpec& spec);

/// The parameters of the refinement a spec names with defaults filled in (keys STAGE.KEY for a
/// chain), as makeRefinement() resolves them; throws like it.
[[nodiscard]] Params resolvedRefinementParams(const Registries& registries, const ModuleSpec& spec);

}  // namespace lesplan
