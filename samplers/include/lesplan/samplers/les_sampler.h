#pragma once
/// @file les_sampler.h
/// Locally Exploitative Sampling (LES) mixed with Informed sampling.

#include <cstdint>
#include <optional>
#include <vector>

#include "lesplan/core/params.h"
#include "lesplan/core/sampler.h"
#include "lesplan/samplers/les_objective.h"
#include "lesplan/samplers/local_sampling.h"
#include "lesplan/samplers/subtree_sizes.h"

namespace lesplan {

/// Which random subset of the children of v enters J-hat.
enum class ChildrenSubset {
  /// The published code: a contiguous index range [b, e] of the children list,
  /// b ~ U{0..n-1}, e ~ U{b+1..n-1} (e = b when b = n - 1).
  kContiguous,
  kAll,        ///< every child (the deterministic J-hat of the paper's eq. (JTv_hat))
  kBernoulli,  ///< each child with probability 1/2, redrawn until non-empty
};

/// How the gradient is chosen: analytic where the objective has it (kAuto), or forced.
enum class GradientChoice { kAuto, kAnalytic, kNumeric };

/// The parameters of LesSampler; names, ranges and docs in paramSet() (`lesplan list`).
struct LesOptions {
  double probability = 0.5;                                     ///< p_les
  int depth = 2;                                                ///< depth (kExactDepth: exact)
  GradientChoice gradient = GradientChoice::kAuto;              ///< gradient
  double delta = 1e-4;                                          ///< delta
  ChildrenSubset childrenSubset = ChildrenSubset::kContiguous;  ///< children_subset
  LocalSamplingOptions local;  ///< epsilon_factor, heap_slots, gamma_rel_form

  [[nodiscard]] static const ParamSet<LesOptions>& paramSet();
};

/// How one LES step search ended.
enum class LesStepOutcome {
  kSuccess,   ///< a step with J-hat(x) < J-hat(v) was found
  kHitDelta,  ///< gamma_max reached delta: anti-clumping step u^(1/d) gamma_rel
  kFallback,  ///< zero or non-finite gradient: a random direction with a relevant-region step
};

/// What the last LES sample did (for tests and diagnostics).
struct LesSearchRecord {
  VertexId vertex;
  double jAtVertex = 0.0;  ///< J-hat(v) from the tree's edge costs
  double jAtSample = 0.0;  ///< J-hat(x) at the returned sample (kSuccess only)
  double gammaRel = 0.0;   ///< min(gamma_rel, epsilon)
  double gamma = 0.0;
  int trials = 0;  ///< J-hat evaluations of the search
  LesStepOutcome outcome = LesStepOutcome::kSuccess;
};

/// LES (Algorithms 1-3 of the paper). With probability p_LES once c_best is finite:
///   v <- chooseVertex(V_rel) (skipping start, goal and leaves);
///   S <- a random subset of the children of v (ChildrenSubset);
///   e <- grad J-hat(v) / ||grad J-hat(v)|| (gradientDirection; analytic or central differences);
///   gamma <- stepSize(v, e) (Algorithm 3: gamma_max = min(gamma_rel(v, -e), epsilon); draw
///     gamma = u^(1/d) gamma_max until J-hat(v - gamma e) < J-hat(v), shrinking gamma_max to each
///     failed gamma; when gamma_max <= delta return u^(1/d) gamma_max0 instead);
///   x = v - gamma e, clamped to the bounds (the candidates of the search are clamped before
///   J-hat is evaluated, so a successful sample improves J-hat as returned).
/// Otherwise (and when no vertex is eligible) an Informed sample; without a descent direction, a
/// relevant-ball sample around v. The mixture, V_rel and the relevant-ball step are
/// LocalSampling's. Bookkeeping through the ChangeLog only (RelevantVertexSet; SubtreeSizes for
/// depth exact). Allocation-free per sample in steady state (member buffers).
/// Reference: Joshi, Hutchinson & Tsiotras, "LES: Locally Exploitative Sampling for Robot Path
/// Planning", Algorithms 1-3.
class LesSampler final : public Sampler {
 public:
  using Options = LesOptions;
  /// Throws Error when an option is out of its declared range.
  explicit LesSampler(LesOptions options = {});
  [[nodiscard]] const LesOptions& options() const { return options_; }
  [[nodiscard]] const RelevantVertexSet& relevantVertices() const { return local_.vertices(); }
  /// The incremental subtree sizes (depth exact only; null otherwise).
  [[nodiscard]] const SubtreeSizes* subtreeSizes() const {
    return options_.depth == kExactDepth ? &sizes_ : nullptr;
  }
  /// The objective of the last LES sample.
  [[nodiscard]] const LesObjective& lastObjective() const { return objective_; }
  [[nodiscard]] const std::optional<LesSearchRecord>& lastSearch() const { return last_; }
  /// The gradient mode resolved at setup.
  [[nodiscard]] GradientMode gradientMode() const { return mode_; }

 protected:
  void doSetup(const PlannerView& view) override;
  void doSample(const PlannerView& view, Rng& rng, StateRef out) override;
  void doUpdate(const PlannerView& view, const ChangeLog& changes) override;
  void doCounters(CounterList& out) const override;

 private:
  bool sampleLes(const PlannerView& view, Rng& rng, StateRef out);
  void chooseChildren(const PlannerView& view, VertexId v, Rng& rng);
  bool gradientDirection(const PlannerView& view);
  void stepSize(const PlannerView& view, Rng& rng, LesSearchRecord& record);

  void record(const LesSearchRecord& record);

  LesOptions options_;
  LocalSampling local_;
  SubtreeSizes sizes_;
  LesObjective objective_;
  GradientMode mode_ = GradientMode::kAnalytic;
  std::vector<VertexId> children_, subset_;
  State direction_, candidate_, minusDirection_;
  std::optional<LesSearchRecord> last_;
  std::int64_t success_ = 0, hitDelta_ = 0, fallback_ = 0, evaluations_ = 0;
};

}  // namespace lesplan
