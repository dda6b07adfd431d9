#pragma once
/// @file connect_growth.h
/// Connect: bidirectional graph growth (RRT-Connect) until a first solution, then Extend.

#include <cstdint>
#include <memory>
#include <vector>

#include "lesplan/core/extend_growth.h"

namespace lesplan {

/// The parameters of ConnectGrowth; names, ranges and docs in paramSet() (`lesplan list`).
struct ConnectOptions {
  /// The Extend steps of the start-side graph and, once the trees meet, Extend itself: near,
  /// rewire_factor, goal_connection and connect (goal_connection and connect apply to the Extend
  /// phase only).
  ExtendOptions extend;
  double range = kInfinity;       ///< range
  std::int64_t goalSamples = 10;  ///< goal_samples

  [[nodiscard]] static const ParamSet<ConnectOptions>& paramSet();
};

/// Connect (Reference: Kuffner & LaValle 2000, RRT-Connect, with RRG near sets): until the first
/// solution, a second tree grows from the goal, with its own nearest-neighbour structure of the
/// planner's kind (NearestNeighbors::makeEmpty) and outside the main graph. Calls alternate:
///  - even calls: the main (start-rooted) graph takes one Extend step towards the sample
///    (ExtendGrowth::step: eta, near set, every near edge collision-checked), then the goal tree
///    greedily CONNECTs towards the new vertex (eta steps until blocked, reached or `range`);
///  - odd calls: the goal tree takes one eta step towards the sample, then the main graph
///    greedily CONNECTs towards the new goal-tree vertex with Extend steps (each with its near
///    set).
/// When a CONNECT reaches the other tree, the goal-tree path from the meeting point to its root
/// enters the main graph vertex after vertex, each with its near set (addVertexWithNearSet), so
/// the returned span holds every vertex the call added and the planner registers the goal root
/// as a goal vertex. From then on (and as soon as the planner has a goal vertex by other means)
/// the goal tree is dropped and every call is exactly ExtendGrowth::extend with `extend`'s options.
/// Goal-tree roots: the goal's explicit states (Goal::states(); several states give several
/// roots), or, for a region without explicit states, up to `goal_samples` valid states drawn with
/// Goal::sample and the planner's Rng (at most 100 draws per root). Roots outside the bounds or
/// in collision are skipped; without any root the module is Extend from the first call.
/// Every goal-tree edge is collision-checked before it is added to the tree and is at most eta
/// long; the main graph's vertices and edges follow the Growth contract. No allocation per call
/// in steady state (member buffers; the goal tree grows like the graph).
class ConnectGrowth final : public Growth {
 public:
  using Options = ConnectOptions;
  /// Throws Error when an option is out of its declared range.
  explicit ConnectGrowth(ConnectOptions options = {});
  ~ConnectGrowth() override;

  /// True while the goal tree exists (before the trees meet).
  [[nodiscard]] bool bidirectional() const { return phase_ == Phase::kBidirectional; }
  /// Vertices of the goal tree (0 once it is dropped).
  [[nodiscard]] std::size_t goalTreeSize() const;

 protected:
  std::span<const NewVertex> doExtend(ConstStateRef sample, GraphContext& context,
                                      Rng& rng) override;

 private:
  enum class Phase { kUnset, kBidirectional, kExtend };

  void setupGoalTree(GraphContext& context, Rng& rng);
  bool addRoot(ConstStateRef x, GraphContext& context);
  VertexId addGoalVertex(ConstStateRef x, VertexId parent);
  void extendMainThenConnectGoal(ConstStateRef sample, GraphContext& context);
  void extendGoalThenConnectMain(ConstStateRef sample, GraphContext& context);
  void join(VertexId mainVertex, VertexId goalVertex, bool twin, GraphContext& context);
  void dropGoalTree();

  ConnectOptions options_;
  ExtendGrowth extend_;
  Phase phase_ = Phase::kUnset;
  bool mainExtendsNext_ = true;
  std::unique_ptr<ConnectivityGraph> goalGraph_;  ///< goal-tree states (no edges)
  std::unique_ptr<NearestNeighbors> goalNearest_;
  std::vector<VertexId> goalParent_;  ///< towards the root; kNoVertex at roots
  NewVertexBatch batch_;
  State steered_;
  State target_;
};

}  // namespace lesplan
