#pragma once
/// @file local_sampling.h
/// What the Relevant Region and LES samplers share: the mixture with Informed sampling, the
/// relevant vertex set, the relevant-ball step and their counters.

#include <cstdint>
#include <string>

#include "lesplan/core/sampler.h"
#include "lesplan/samplers/informed_sampler.h"
#include "lesplan/samplers/local_sampling_options.h"
#include "lesplan/samplers/relevant_vertex_set.h"

namespace lesplan {

/// A step of the relevant-ball sample: gammaRel = min(gamma_rel(v, e), epsilon), gamma the step.
struct RelevantBallStep {
  double gammaRel = 0.0;
  double gamma = 0.0;
};

/// The machinery of a sampler that samples locally around relevant vertices and otherwise
/// informed (Relevant Region and LES own one each and keep only their local step):
/// - sample(): once c_best is finite, with probability p a local sample (the caller's step);
///   otherwise, or when the local step found no vertex, an Informed sample. No random draw
///   before the first solution, so that paired seeds grow the same tree up to it;
/// - the relevant vertex set V_rel with chooseVertex (RelevantVertexSet, kept in step through the
///   ChangeLog);
/// - sampleRelevantBall(): x = v + u^(1/d) gamma e with a random unit direction e and
///   gamma = min(gamma_rel(v, e), epsilon), epsilon = epsilon_factor * eta;
/// - the counters PREFIX"samples", PREFIX"informed_samples", PREFIX"no_vertex", the set's and the
///   Informed sampler's.
/// Allocation-free per sample (member buffers).
/// Reference: Joshi & Tsiotras, "Relevant Region Exploration", IROS 2020 (arXiv 1910.05361);
/// Joshi, Hutchinson & Tsiotras, "LES: Locally Exploitative Sampling for Robot Path Planning".
class LocalSampling final {
 public:
  /// Throws Error when an option is out of its declared range. `skipStartGoalLeaves`: LES's rule
  /// that the start, goal vertices and leaves are not eligible. `counterPrefix`: "rr_", "les_".
  LocalSampling(const LocalSamplingOptions& options, bool skipStartGoalLeaves,
                std::string counterPrefix);

  void setup(const PlannerView& view);
  void update(const PlannerView& view, const ChangeLog& changes) { set_.update(view, changes); }

  /// The mixture: `local(out)` returns false when it wrote no sample (no eligible vertex, or a
  /// non-finite state); an Informed sample is written then.
  template <class LocalStep>
  void sample(const PlannerView& view, Rng& rng, StateRef out, double probability,
              LocalStep&& local) {
    if (view.hasSolution() && rng.uniform01() < probability) {
      if (local(out)) {
        ++localSamples_;
        return;
      }
      ++noVertex_;
    }
    ++informedSamples_;
    informed_.sampleInformed(view, view.bestCost, rng, out);
  }

  /// chooseVertex of the relevant vertex set (kNoVertex when none is eligible).
  [[nodiscard]] VertexId chooseVertex(const PlannerView& view, Rng& rng) {
    return set_.chooseVertex(view, rng);
  }
  /// Writes the relevant-ball sample around v into out, clamped to the bounds.
  RelevantBallStep sampleRelevantBall(const PlannerView& view, VertexId v, Rng& rng, StateRef out);
  /// epsilon = epsilon_factor * eta: the cap of every local step.
  [[nodiscard]] double epsilon(const PlannerView& view) const {
    return options_.epsilonFactor * view.eta;
  }

  [[nodiscard]] RelevantVertexSet& vertices() { return set_; }
  [[nodiscard]] const RelevantVertexSet& vertices() const { return set_; }
  void counters(CounterList& out) const;

 private:
  LocalSamplingOptions options_;
  std::string prefix_;
  RelevantVertexSet set_;
  InformedSampler informed_;
  State direction_;
  std::int64_t localSamples_ = 0;
  std::int64_t informedSamples_ = 0;
  std::int64_t noVertex_ = 0;
};

}  // namespace lesplan
