#pragma once
/// @file recording_sampler.h
/// A sampler wrapper that checks and records what the sampler it wraps does inside a planner.

#include <cstddef>
#include <memory>
#include <vector>

#include "lesplan/core/sampler.h"

namespace lesplan::testing {

/// Forwards everything to the wrapped sampler; records every sample (coordinates after
/// coordinates), counts samples that are not finite or outside the bounds, samples drawn after
/// the first solution, and update() calls.
class RecordingSampler final : public Sampler {
 public:
  explicit RecordingSampler(std::unique_ptr<Sampler> inner);

  [[nodiscard]] const std::vector<double>& samples() const { return samples_; }
  [[nodiscard]] std::size_t outOfBounds() const { return outOfBounds_; }
  [[nodiscard]] std::size_t samplesAfterSolution() const { return samplesAfterSolution_; }
  [[nodiscard]] std::size_t updates() const { return updates_; }
  [[nodiscard]] Sampler& inner() { return *inner_; }

 protected:
  void doSetup(const PlannerView& view) override;
  void doSample(const PlannerView& view, Rng& rng, StateRef out) override;
  void doUpdate(const PlannerView& view, const ChangeLog& changes) override;
  void doCounters(CounterList& out) const override;

 private:
  std::unique_ptr<Sampler> inner_;
  std::vector<double> samples_;
  std::size_t outOfBounds_ = 0;
  std::size_t samplesAfterSolution_ = 0;
  std::size_t updates_ = 0;
};

}  // namespace lesplan::testing
