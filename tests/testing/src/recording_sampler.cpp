#include "lesplan/testing/recording_sampler.h"

namespace lesplan::testing {

RecordingSampler::RecordingSampler(std::unique_ptr<Sampler> inner) : inner_(std::move(inner)) {}

void RecordingSampler::doSetup(const PlannerView& view) { inner_->setup(view); }

void RecordingSampler::doSample(const PlannerView& view, Rng& rng, StateRef out) {
  inner_->sample(view, rng, out);
  if (!out.allFinite() || !view.space.contains(out)) ++outOfBounds_;
  if (view.hasSolution()) ++samplesAfterSolution_;
  samples_.insert(samples_.end(), out.data(), out.data() + out.size());
}

void RecordingSampler::doUpdate(const PlannerView& view, const ChangeLog& changes) {
  ++updates_;
  inner_->update(view, changes);
}

void RecordingSampler::doCounters(CounterList& out) const { inner_->counters(out); }

}  // namespace lesplan::testing
