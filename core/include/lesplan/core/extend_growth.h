#pragma once
/// @file extend_growth.h
/// Extend: the RRT/RRG graph-growth step.

#include <vector>

#include "lesplan/core/growth.h"
#include "lesplan/core/params.h"

namespace lesplan {

/// How the near set of a new vertex is chosen.
enum class NearRule { kRadius, kKNearest };

/// The parameters of ExtendGrowth; names, ranges and docs in paramSet() (`lesplan list`).
struct ExtendOptions {
  NearRule rule = NearRule::kRadius;  ///< near
  double rewireFactor = 1.1;          ///< rewire_factor
  bool goalConnection = true;         ///< goal_connection

  [[nodiscard]] static const ParamSet<ExtendOptions>& paramSet();
};

/// Extend (Karaman & Frazzoli 2011, RRG): nearest vertex -> steer towards the sample by at most eta
/// -> validate the motion -> near set, radius min(eta, r_rrt (log n / n)^(1/d)) or k-nearest
/// ceil(k_rrt log n), with r_rrt = rf (2 (1 + 1/d) mu(X) / zeta_d)^(1/d) and
/// k_rrt = rf 2^(d+1) e (1 + 1/d) (OMPL's constants) -> add the vertex with every collision-free
/// near edge. With goal connection, the goal state is added the first time a new vertex can reach
/// it. A sample closer than 1e-12 to its nearest vertex is rejected (no duplicate vertices).
/// No allocation in steady state: all buffers are members reused across calls.
class ExtendGrowth final : public Growth {
 public:
  using Options = ExtendOptions;
  /// Throws Error when an option is out of its declared range.
  explicit ExtendGrowth(ExtendOptions options = {});

  /// The near-set radius for n vertices in dimension d over a space of measure mu (before the
  /// min with eta).
  [[nodiscard]] double nearRadius(std::size_t n, int d, double mu) const;
  /// The near-set size for n vertices in dimension d.
  [[nodiscard]] std::size_t nearCount(std::size_t n, int d) const;

 protected:
  std::span<const NewVertex> doExtend(ConstStateRef sample, GraphContext& context,
                                      Rng& rng) override;

 private:
  void addVertexWithNearSet(ConstStateRef x, VertexId from, std::vector<NearEdge>& edges,
                            GraphContext& context);

  ExtendOptions options_;
  State steered_;
  std::vector<VertexId> nearIds_;
  std::vector<NearEdge> edges_[2];
  NewVertex added_[2];
};

}  // namespace lesplan
