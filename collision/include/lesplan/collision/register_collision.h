#pragma once
#include "lesplan/core/registry.h"
namespace lesplan {
/// Registers the collision backends: none (and bullet, cgal).
void registerCollisionBackends(Registries& registries);
}  // namespace lesplan
