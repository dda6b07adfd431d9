#pragma once
/// @file lesplan.h
/// The whole framework in one include, and the registration of every built-in module.

#include "lesplan/core/connect_growth.h"
#include "lesplan/core/extend_growth.h"
#include "lesplan/core/goal_bias_sampler.h"
#include "lesplan/core/lean_connect_growth.h"
#include "lesplan/core/pipeline_builder.h"
#include "lesplan/core/planner.h"
#include "lesplan/core/registry.h"

namespace lesplan {

/// Registers every built-in sampler, growth and processing module, collision backend and
/// environment (an ordinary function: nothing registers itself statically).
void registerBuiltins(Registries& registries);

/// A process-wide set of registries holding the built-in modules (created on first use,
/// thread-safe). Programs that load plugins keep their own Registries instead.
[[nodiscard]] const Registries& builtinRegistries();

}  // namespace lesplan
