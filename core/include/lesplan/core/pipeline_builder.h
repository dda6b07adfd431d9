#pragma once
/// @file pipeline_builder.h
/// Composing a planner from registered module names and parameters.

#include <memory>
#include <string>

#include "lesplan/core/pipeline_options.h"
#include "lesplan/core/planner.h"
#include "lesplan/core/refinement.h"
#include "lesplan/core/registry.h"

namespace lesplan {

/// A module chosen by name, with the user's parameters.
struct ModuleSpec {
  std::string name;
  Params params;
};

/// A whole pipeline by name: what `lesplan plan` and experiment files describe. Its settings
/// (goal bias, eta, refine share, seed, ...) are those of PipelineOptions.
struct PipelineSpec : PipelineOptions {
  ModuleSpec sampler{"informed", {}};
  ModuleSpec growth{"extend", {}};
  ModuleSpec processing{"rrt-sharp", {}};
  /// Empty name: the environment's default collision backend.
  ModuleSpec collision{"", {}};
  /// Path refinement on each new best solution (makeRefinement(): a registered name or stages
  /// joined by '+'); "none" without parameters runs nothing and leaves the planner exactly as
  /// without refinement.
  ModuleSpec refinement{"none", {}};
};

/// Builds the modules through the registries and the planner for the environment's problem.
/// The environment must outlive the planner. Throws Error for unknown names, bad parameters or
/// settings (PipelineOptions::paramSet()), a start or goal in collision, ...
[[nodiscard]] std::unique_ptr<Planner> buildPlanner(const Registries& registries,
                                                    const Environment& environment,
                                                    const PipelineSpec& spec);
/// Same, with modules built already (a sampler written in Python, ...): each module `given` holds
/// is used instead of the one `spec` names, whose name and parameters are then not read; a given
/// sampler is wrapped in the goal bias too.
[[nodiscard]] std::unique_ptr<Planner> buildPlanner(const Registries& registries,
                                                    const Environment& environment,
                                                    const PipelineSpec& spec, PlannerModules given);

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
