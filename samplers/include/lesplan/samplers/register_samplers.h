#pragma once
#include "lesplan/core/registry.h"
namespace lesplan {
/// Registers the samplers of this folder: uniform, informed (and relevant-region, les).
void registerSamplers(Registries& registries);
}  // namespace lesplan
