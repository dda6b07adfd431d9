#pragma once
/// @file relevant_region_sampler.h
/// Relevant Region sampling mixed with Informed sampling.

#include <cstdint>

#include "lesplan/core/sampler.h"
#include "lesplan/samplers/informed_sampler.h"
#include "lesplan/samplers/relevant_vertex_set.h"

namespace lesplan {

struct RelevantRegionOptions {
  /// p_rel: probability of a relevant-region sample once a solution exists (in [0, 1]).
  double probability = 0.5;
  /// epsilon = epsilonFactor * eta: the radius of the balls B^eps(v) (> 0).
  double epsilonFactor = 1.5;
  /// chooseVertex picks among the first min(heapSlots, |heap|) heap slots (>= 1).
  std::size_t heapSlots = 10;
  RelevantStepForm stepForm = RelevantStepForm::kPublished;

  /// Throws Error (one line, naming the parameter) on a bad value.
  void validate() const;
};

/// Relevant Region sampling. With probability p_rel, once c_best is finite and V_rel is not
/// empty: v <- chooseVertex(V_rel); a random unit direction e; gamma = min(gamma_rel(v, e),
/// epsilon); x = v + u^(1/d) gamma e, u ~ U(0, 1), clamped to the bounds. Otherwise an Informed
/// sample (uniform before the first solution). Bookkeeping: RelevantVertexSet (incremental,
/// through the ChangeLog). Allocation-free per sample.
/// Reference: Joshi & Tsiotras, "Relevant Region Exploration", IROS 2020 (arXiv 1910.05361).
class RelevantRegionSampler final : public Sampler {
 public:
  explicit RelevantRegionSampler(RelevantRegionOptions options = {});
  [[nodiscard]] const RelevantVertexSet& relevantVertices() const { return set_; }
  [[nodiscard]] const RelevantRegionOptions& options() const { return options_; }

 protected:
  void doSetup(const PlannerView& view) override;
  void doSample(const PlannerView& view, Rng& rng, StateRef out) override;
  void doUpdate(const PlannerView& view, const ChangeLog& changes) override;
  void doCounters(CounterList& out) const override;

 private:
  /// One relevant-region sample around a chosen vertex; false when V_rel is empty.
  bool sampleRelevantRegion(const PlannerView& view, Rng& rng, StateRef out);

  RelevantRegionOptions options_;
  RelevantVertexSet set_;
  InformedSampler informed_;
  State direction_;
  std::int64_t relevantSamples_ = 0;
  std::int64_t informedSamples_ = 0;
  std::int64_t noVertex_ = 0;
};

}  // namespace lesplan
