#pragma once
/// @file partial_shortcut_refinement.h
/// Partial shortcutting of a path: shortcuts in a few coordinates between random points.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "lesplan/core/refinement.h"

namespace lesplan {

/// The parameters of PartialShortcutRefinement; names, ranges and docs in paramSet()
/// (`lesplan list`).
struct PartialShortcutOptions {
  std::int64_t attempts = 100;  ///< attempts
  std::int64_t joints = 1;      ///< joints
  double snap = 0.005;          ///< snap

  [[nodiscard]] static const ParamSet<PartialShortcutOptions>& paramSet();
};

/// Partial shortcutting (Geraerts & Overmars, "Creating high-quality paths for motion planning",
/// IJRR 26(8), 2007; OMPL's PathSimplifier::partialShortcutPath): `attempts` times,
/// draw two points a and b of the current path uniformly by arc length (anywhere on its edges,
/// not only at waypoints) and a random set of `joints` coordinates (without repetition; 0: a
/// number drawn uniformly from 1 to the dimension; more than the dimension: all of them). A point
/// within `snap` x the path's length of a waypoint is moved onto that waypoint. The
/// candidate replaces the path between a and b: a and b become waypoints, and each waypoint
/// strictly between them keeps its other coordinates while each chosen coordinate is
/// interpolated linearly between a's and b's by the waypoint's arc length,
///   q_k = a_k + (b_k - a_k) (s - s_a) / (s_b - s_a).
/// The candidate is accepted when it is cheaper than the part it replaces by more than the
/// refinement margin and isValidMotion accepts every one of its edges (those from the waypoint
/// before a and to the waypoint after b included). Two points on one edge change nothing and are
/// skipped. An attempt costs at most (waypoints between a and b) + 3 motion checks; an accepted
/// one adds up to two waypoints. Unlike waypoint
/// shortcuts, it straightens one joint's motion while the others keep the detour the obstacles
/// need, which is what an arm's path usually allows. Works with any objective. Attempts that are
/// not accepted allocate nothing (the path is held in buffers that grow geometrically).
class PartialShortcutRefinement final : public Refinement {
 public:
  using Options = PartialShortcutOptions;
  /// Throws Error when an option is out of its declared range.
  explicit PartialShortcutRefinement(PartialShortcutOptions options = {});

 protected:
  void doRefine(std::vector<State>& path, const RefinementContext& context, Rng& rng,
                const Deadline& deadline) override;

 private:
  /// The span of one attempt: the waypoints before and after it, and whether a and b are new
  /// waypoints (false: the point is that waypoint itself).
  struct Span {
    Eigen::Index before = 0;
    Eigen::Index after = 0;
    bool newA = false;
    bool newB = false;
  };
  void load(const std::vector<State>& path, const Objective& objective);
  void store(std::vector<State>& path) const;
  /// t, or the arc length of a waypoint within snap x the path's length of it.
  [[nodiscard]] double snapped(double t) const;
  /// Draws the two points; false when they leave no waypoint between them.
  bool drawSpan(Rng& rng, Span& span);
  void drawJoints(Rng& rng);
  /// Fills candidate_ (and its edge costs) for the span; returns its cost.
  double buildCandidate(const Span& span, const RefinementContext& context);
  [[nodiscard]] bool candidateIsValid(const Span& span, CollisionChecker& collision) const;
  void accept(const Span& span);
  void updateArcLengths(Eigen::Index from);

  PartialShortcutOptions options_;
  Eigen::MatrixXd points_;  ///< column i: waypoint i (the first n_ columns)
  Eigen::Index n_ = 0;
  std::vector<double> arc_;   ///< arc_[i]: the path's length up to waypoint i
  std::vector<double> cost_;  ///< cost_[i]: the edge cost from waypoint i to i + 1
  double t0_ = 0.0;           ///< arc length of a
  double t1_ = 0.0;           ///< arc length of b
  State a_;
  State b_;
  std::vector<Eigen::Index> joints_;  ///< a permutation; the first jointCount_ are interpolated
  Eigen::Index jointCount_ = 0;
  Eigen::MatrixXd candidate_;  ///< the new waypoints between `before` and `after`
  Eigen::Index candidateCount_ = 0;
  std::vector<double> candidateCost_;  ///< its edge costs, from `before` to `after`
};

}  // namespace lesplan
