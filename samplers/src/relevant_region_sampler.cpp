#include "lesplan/samplers/relevant_region_sampler.h"

namespace lesplan {

const ParamSet<RelevantRegionOptions>& RelevantRegionOptions::paramSet() {
  static const ParamSet<RelevantRegionOptions> set =
      ParamSet<RelevantRegionOptions>("sampler 'relevant-region'")
          .add("p_rel", &RelevantRegionOptions::probability, ParamRange::closed(0.0, 1.0),
               "probability of a relevant-region sample once a solution exists")
          .include(&RelevantRegionOptions::local, LocalSamplingOptions::paramSet());
  return set;
}

RelevantRegionSampler::RelevantRegionSampler(RelevantRegionOptions options)
    : options_(RelevantRegionOptions::paramSet().validated(options)),
      local_(options.local, /*skipStartGoalLeaves=*/false, "rr_") {}

void RelevantRegionSampler::doSample(const PlannerView& view, Rng& rng, StateRef out) {
  local_.sample(view, rng, out, options_.probability, [&](StateRef x) {
    const VertexId v = local_.chooseVertex(view, rng);
    if (!v.valid()) return false;
    (void)local_.sampleRelevantBall(view, v, rng, x);
    return x.allFinite();
  });
}

}  // namespace lesplan
