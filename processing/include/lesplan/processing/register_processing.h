#pragma once
#include "lesplan/core/registry.h"
namespace lesplan {
/// Registers the graph-processing modules: none, rrt-star, rrt-sharp.
void registerProcessing(Registries& registries);
}  // namespace lesplan
