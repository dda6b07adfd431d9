#pragma once
/// @file relevant_region_sampler.h
/// Relevant Region sampling mixed with Informed sampling.

#include "lesplan/core/params.h"
#include "lesplan/core/sampler.h"
#include "lesplan/samplers/local_sampling.h"

namespace lesplan {

/// The parameters of RelevantRegionSampler; names, ranges and docs in paramSet() (`lesplan list`).
struct RelevantRegionOptions {
  double probability = 0.5;    ///< p_rel
  LocalSamplingOptions local;  ///< epsilon_factor, heap_slots, gamma_rel_form

  [[nodiscard]] static const ParamSet<RelevantRegionOptions>& paramSet();
};

/// Relevant Region sampling. With probability p_rel, once c_best is finite and V_rel is not
/// empty: v <- chooseVertex(V_rel); a random unit direction e; gamma = min(gamma_rel(v, e),
/// epsilon); x = v + u^(1/d) gamma e, u ~ U(0, 1), clamped to the bounds. Otherwise an Informed
/// sample (uniform before the first solution). The mixture, V_rel and the step are LocalSampling's.
/// Allocation-free per sample.
/// Reference: Joshi & Tsiotras, "Relevant Region Exploration", IROS 2020 (arXiv 1910.05361).
class RelevantRegionSampler final : public Sampler {
 public:
  using Options = RelevantRegionOptions;
  /// Throws Error when an option is out of its declared range.
  explicit RelevantRegionSampler(RelevantRegionOptions options = {});
  [[nodiscard]] const RelevantVertexSet& relevantVertices() const { return local_.vertices(); }
  [[nodiscard]] const RelevantRegionOptions& options() const { return options_; }

 protected:
  void doSetup(const PlannerView& view) override { local_.setup(view); }
  void doSample(const PlannerView& view, Rng& rng, StateRef out) override;
  void doUpdate(const PlannerView& view, const ChangeLog& changes) override {
    local_.update(view, changes);
  }
  void doCounters(CounterList& out) const override { local_.counters(out); }

 private:
  RelevantRegionOptions options_;
  LocalSampling local_;
};

}  // namespace lesplan
