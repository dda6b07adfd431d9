#include "lesplan/samplers/relevant_region_sampler.h"

#include <algorithm>
#include <cmath>

namespace lesplan {

void RelevantRegionOptions::validate() const {
  if (!(probability >= 0.0 && probability <= 1.0)) {
    throw Error("sampler 'relevant-region': p_rel must be in [0, 1], got " +
                std::to_string(probability));
  }
  if (!(epsilonFactor > 0.0) || !std::isfinite(epsilonFactor)) {
    throw Error("sampler 'relevant-region': epsilon_factor must be positive and finite, got " +
                std::to_string(epsilonFactor));
  }
  if (heapSlots < 1) throw Error("sampler 'relevant-region': heap_slots must be >= 1");
}

RelevantRegionSampler::RelevantRegionSampler(RelevantRegionOptions options)
    : options_(options),
      set_(RelevantVertexSetOptions{options.heapSlots, false, options.stepForm}) {
  options_.validate();
}

void RelevantRegionSampler::doSetup(const PlannerView& view) {
  informed_.setup(view);
  set_.setup(view);
  direction_.resize(view.space.dimension());
}

void RelevantRegionSampler::doUpdate(const PlannerView& view, const ChangeLog& changes) {
  set_.update(view, changes);
}

bool RelevantRegionSampler::sampleRelevantRegion(const PlannerView& view, Rng& rng, StateRef out) {
  const VertexId v = set_.chooseVertex(view, rng);
  if (!v.valid()) return false;
  rng.unitDirection(direction_);
  const double epsilon = options_.epsilonFactor * view.eta;
  const double gamma = std::min(set_.maxStep(view, v, direction_).gamma, epsilon);
  const double d = static_cast<double>(view.space.dimension());
  const double step = std::pow(rng.uniform01(), 1.0 / d) * gamma;
  out = view.graph.state(v) + step * direction_;
  view.space.clamp(out);
  return out.allFinite();
}

void RelevantRegionSampler::doSample(const PlannerView& view, Rng& rng, StateRef out) {
  // No draw before the first solution: all samplers are uniform then, and with paired seeds they
  // grow the same tree up to the same first solution (a paired comparison starts there).
  const bool useRelevant = view.hasSolution() && rng.uniform01() < options_.probability;
  if (useRelevant) {
    if (sampleRelevantRegion(view, rng, out)) {
      ++relevantSamples_;
      return;
    }
    ++noVertex_;
  }
  ++informedSamples_;
  informed_.sampleInformed(view, view.bestCost, rng, out);
}

void RelevantRegionSampler::doCounters(CounterList& out) const {
  out.emplace_back("rr_samples", relevantSamples_);
  out.emplace_back("rr_informed_samples", informedSamples_);
  out.emplace_back("rr_no_vertex", noVertex_);
  set_.counters("rr_", out);
  informed_.counters(out);
}

}  // namespace lesplan
