#pragma once
#include "lesplan/core/registry.h"
namespace lesplan {
/// Registers the built-in environments: potential-2d, potential-4d, potential-6d (and the robot
/// scenes).
void registerEnvironments(Registries& registries);
}  // namespace lesplan
