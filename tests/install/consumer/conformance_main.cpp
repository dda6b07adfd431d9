// The consumer's sampler passes lesplan's sampler conformance suite (lesplan::testing).
#include "consumer_sampler.h"
#include "lesplan/lesplan.h"
#include "lesplan/testing/sampler_conformance.h"

namespace {

const lesplan::Registries& consumerRegistries() {
  static const lesplan::Registries registries = [] {
    lesplan::Registries r;
    lesplan::registerBuiltins(r);
    consumer::registerConsumerSampler(r);
    return r;
  }();
  return registries;
}

}  // namespace

LESPLAN_SAMPLER_CONFORMANCE(Consumer, consumerRegistries,
                            lesplan::testing::SamplerCase{"consumer-corridor"},
                            lesplan::testing::SamplerCase{"consumer-corridor",
                                                          {{"probability", 0.5}}});
