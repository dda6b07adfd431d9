#pragma once
/// @file informed_sampler.h
/// Direct informed sampling of the prolate hyperspheroid.

#include <cstdint>
#include <memory>
#include <vector>

#include "lesplan/core/params.h"
#include "lesplan/core/sampler.h"
#include "lesplan/samplers/halton_sequence.h"

namespace lesplan {

/// The samples before the first solution (and whenever the cost bound is infinite).
enum class UninformedSequence {
  kUniform,  ///< uniform random samples of the bounds
  kHalton,   ///< the shifted Halton sequence (HaltonSequence), as VAMP's planners sample
};

/// What the informed set of a goal region (not a point) is built on.
enum class RegionFocus {
  /// The goal vertices when the goal's distance is only a bound (Goal::distanceIsExact() false,
  /// e.g. pose goals), else the distance.
  kAuto,
  /// {x : ||x - x_s|| + distance(x, X_goal) < c}, by box rejection: admissible.
  kDistance,
  /// The union of the prolate hyperspheroids with foci x_s and each goal vertex g,
  /// {x : ||x - x_s|| + ||x - g|| < c}, sampled directly: a subset of the admissible set, with
  /// no rejection of most of the box.
  kGoalVertices,
};

/// The parameters of InformedSampler; names, ranges and docs in paramSet() (`lesplan list`).
struct InformedOptions {
  int maxAttempts = 10000;                                       ///< max_attempts
  UninformedSequence uninformed = UninformedSequence::kUniform;  ///< uninformed
  RegionFocus regionFocus = RegionFocus::kAuto;                  ///< region_focus

  [[nodiscard]] static const ParamSet<InformedOptions>& paramSet();
};

/// Informed sampling. Before the first solution: uniform in the bounds (`uninformed: uniform`),
/// or the points of a shifted Halton sequence (`uninformed: halton`). After: uniform in the
/// informed set X_f = {x : ||x - x_s|| + ||x - x_g|| < c_best / C_min} intersected with the bounds,
/// by the direct method (unit-ball sample, scaled by the hyperspheroid's radii, rotated into the
/// world frame and translated to the centre of the foci) with rejection at the bounds. When the
/// hyperspheroid is larger than the bounding box, it samples the box and rejects outside X_f
/// instead (same distribution, fewer rejections). For a goal region (not a point), X_f uses the
/// distance to the region and box rejection (region_focus `distance`), or, where the goal's
/// distance is a loose bound (region_focus `auto`) or when asked (`goal-vertices`), the union of
/// the hyperspheroids of the start and each goal vertex the planner holds, sampled uniformly:
/// one hyperspheroid drawn by its volume, a direct sample of it, kept with probability 1/k where
/// k hyperspheroids contain it (as OMPL's PathLengthDirectInfSampler samples the union for goal
/// states). Allocation-free per sample (the goal vertices' foci are cached as they are added).
/// Reference: Gammell, Barfoot & Srinivasa, "Informed sampling for asymptotically optimal path
/// planning", IEEE T-RO 2018.
class InformedSampler final : public Sampler {
 public:
  using Options = InformedOptions;
  /// Throws Error when an option is out of its declared range.
  explicit InformedSampler(InformedOptions options = {});

  /// A sample of the informed set for cost bound `cost` (used by samplers that mix informed
  /// sampling with their own, such as Relevant Region and LES). Precondition: setup() was called.
  void sampleInformed(const PlannerView& view, double cost, Rng& rng, StateRef out);
  /// True when x lies in the informed set for `cost`.
  [[nodiscard]] bool inInformedSet(const PlannerView& view, ConstStateRef x, double cost) const;

 protected:
  void doSetup(const PlannerView& view) override;
  void doSample(const PlannerView& view, Rng& rng, StateRef out) override;
  void doCounters(CounterList& out) const override;

 private:
  bool sampleHyperspheroid(const PlannerView& view, double transverse, Rng& rng, StateRef out);
  bool sampleBoxRejection(const PlannerView& view, double cost, Rng& rng, StateRef out);
  bool sampleGoalVertexUnion(const PlannerView& view, double transverse, Rng& rng, StateRef out);
  void updateGoalFoci(const PlannerView& view);
  [[nodiscard]] bool focusOnGoalVertices(const PlannerView& view) const;

  InformedOptions options_;
  std::unique_ptr<HaltonSequence> halton_;
  State focusStart_, focusGoal_, centre_, radii_, ball_;
  Eigen::MatrixXd rotation_;
  double minTransverse_ = 0.0;  ///< c_min = ||x_g - x_s||
  double unitBallVolume_ = 0.0;
  bool pointGoal_ = true;
  /// Per goal vertex seen (in view.goalVertices' order): its state, its distance to the start
  /// and the Householder vector mapping e1 to the direction start -> goal vertex.
  std::vector<State> goalFoci_, householder_;
  std::vector<double> focusDistance_, weight_;
  /// The transverse diameter weight_ was computed for (-1: none) and the weights' sum.
  double weightTransverse_ = -1.0;
  double weightTotal_ = 0.0;
  std::int64_t fallbacks_ = 0;
  std::int64_t rejections_ = 0;
};

}  // namespace lesplan
