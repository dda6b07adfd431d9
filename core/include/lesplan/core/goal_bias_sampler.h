#pragma once
/// @file goal_bias_sampler.h
/// Goal bias as a wrapper around any sampler.

#include <memory>

#include "lesplan/core/sampler.h"

namespace lesplan {

/// With probability `probability` returns a state of the goal set, otherwise the wrapped
/// sampler's sample. Setup, updates and counters are forwarded to the wrapped sampler, so that the
/// bookkeeping of samplers such as LES stays in step. OMPL's default goal bias is the pipelines'
/// default (PipelineOptions::goalBias).
class GoalBiasSampler final : public Sampler {
 public:
  /// Throws Error unless inner is non-null and probability is in [0, 1].
  GoalBiasSampler(std::unique_ptr<Sampler> inner, double probability);

 protected:
  void doSetup(const PlannerView& view) override { inner_->setup(view); }
  void doSample(const PlannerView& view, Rng& rng, StateRef out) override;
  void doUpdate(const PlannerView& view, const ChangeLog& changes) override {
    inner_->update(view, changes);
  }
  void doCounters(CounterList& out) const override;

 private:
  std::unique_ptr<Sampler> inner_;
  double probability_;
  std::int64_t goalSamples_ = 0;
};

}  // namespace lesplan
