#pragma once
// The consumer project's own sampler: uniform in the bounds, except that with probability 0.1 it
// samples uniformly in the box spanned by the start and the goal's representative.
#include "lesplan/core/registry.h"

namespace consumer {

/// Registers "consumer-corridor" (parameter "probability", default 0.1) into `registries`.
void registerConsumerSampler(lesplan::Registries& registries);

}  // namespace consumer
