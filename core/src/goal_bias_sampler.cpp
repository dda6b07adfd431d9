#include "lesplan/core/goal_bias_sampler.h"

namespace lesplan {

GoalBiasSampler::GoalBiasSampler(std::unique_ptr<Sampler> inner, double probability)
    : inner_(std::move(inner)), probability_(probability) {
  if (!inner_) throw Error("goal bias: no sampler to wrap");
  if (!(probability >= 0.0 && probability <= 1.0)) {
    throw Error("goal bias must be in [0, 1], got " + std::to_string(probability));
  }
}

void GoalBiasSampler::doSample(const PlannerView& view, Rng& rng, StateRef out) {
  if (probability_ > 0.0 && rng.uniform01() < probability_) {
    ++goalSamples_;
    view.goal.sample(rng, out);
    view.space.clamp(out);
    return;
  }
  inner_->sample(view, rng, out);
}

void GoalBiasSampler::doCounters(CounterList& out) const {
  out.emplace_back("goal_bias_samples", goalSamples_);
  inner_->counters(out);
}

}  // namespace lesplan
