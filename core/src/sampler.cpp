#include "lesplan/core/sampler.h"

#include <cassert>

namespace lesplan {

void Sampler::sample(const PlannerView& view, Rng& rng, StateRef out) {
  assert(out.size() == view.space.dimension());
  doSample(view, rng, out);
  assert(view.space.contains(out) && "a sampler returned a state outside the bounds");
}

}  // namespace lesplan
