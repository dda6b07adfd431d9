#pragma once
/// @file lean_connect_growth.h
/// Lean connect: a bidirectional RRT-Connect in flat trees outside the graph until the trees
/// meet, then the joined path enters the graph and the module is Extend.

#include <cstdint>
#include <memory>
#include <vector>

#include "lesplan/core/extend_growth.h"

namespace lesplan {

/// The parameters of LeanConnectGrowth; names, ranges and docs in paramSet() (`lesplan list`).
/// The bidirectional defaults are VAMP's RRTCSettings (Thomason, Kingston & Kavraki, ICRA 2024).
struct LeanConnectOptions {
  /// The Extend phase once the trees have met (near, rewire_factor, goal_connection, connect).
  ExtendOptions extend;
  bool balance = true;            ///< balance
  double treeRatio = 1.0;         ///< tree_ratio
  bool dynamicDomain = true;      ///< dynamic_domain
  double radius = 4.0;            ///< dd_radius
  double alpha = 1e-4;            ///< dd_alpha
  double minRadius = 1.0;         ///< dd_min_radius
  std::int64_t goalSamples = 10;  ///< goal_samples

  [[nodiscard]] static const ParamSet<LeanConnectOptions>& paramSet();
};

/// Lean connect (Reference: Kuffner & LaValle 2000, RRT-Connect; balanced trees and dynamic
/// domain as in VAMP's RRTC, Thomason, Kingston & Kavraki, ICRA 2024; dynamic domain: Yershova,
/// Jaillet, Simeon & LaValle, ICRA 2005). Until a first solution, the module keeps two trees of
/// its own, a start tree rooted at the start and a goal tree rooted at the goal's states: each a
/// flat array of states (ConnectivityGraph storage, no edges, no costs) with a parent index, a
/// dynamic-domain radius per vertex and a nearest-neighbour structure of the planner's kind. The
/// planner's graph is not touched, no near set is computed, and nothing reaches the processing
/// module or the sampler's bookkeeping until the trees meet.
///
/// First call: the straight motion from the start to each goal root is checked; a free one
/// enters the graph at once (cut into pieces of at most eta). Then, one call per sample:
///  - tree A is the start tree or the goal tree: the two swap every call, except that with
///    `balance` a tree that is smaller than the other by more than `tree_ratio` of its size keeps
///    extending (VAMP's rule);
///  - A's nearest vertex to the sample; with `dynamic_domain`, a sample farther from it than its
///    radius is rejected; the step towards the sample is at most eta; a valid motion adds the
///    vertex to A (and grows a finite radius by 1 + alpha), an invalid one sets the radius to
///    `dd_radius` (first failure) or shrinks it by 1 - alpha, to no less than `dd_min_radius`;
///  - from the new vertex, A steps towards B's nearest vertex in ceil(distance / eta) equal
///    steps, each motion checked and each intermediate state added to A; when the last step
///    reaches B's vertex the trees meet.
/// At the meet, the path start root -> ... -> goal root enters the planner's graph as a chain of
/// vertices, each with the one edge of the path (already checked: no further collision check),
/// returned as the call's new vertices, so that the planner registers the goal vertex and the
/// processing module gives the chain its costs; the trees are dropped and every later call is
/// ExtendGrowth::extend with `extend`'s options. Goal roots: Goal::states(), or up to
/// `goal_samples` valid states drawn with Goal::sample and the planner's Rng (at most 100 draws
/// per root); roots outside the bounds or in collision are skipped; without any root, or with a
/// goal vertex in the graph at the first call, the module is Extend from the start.
/// Every edge that enters the graph was validated with isValidMotion and is at most eta long;
/// the Growth contract holds. Deterministic: the only random draws are the goal samples, from
/// the planner's Rng. No allocation per call in steady state (the trees' arrays grow
/// geometrically; member buffers).
class LeanConnectGrowth final : public Growth {
 public:
  using Options = LeanConnectOptions;
  /// Throws Error when an option is out of its declared range.
  explicit LeanConnectGrowth(LeanConnectOptions options = {});
  ~LeanConnectGrowth() override;

  /// True until the trees have met (or the module fell back to Extend).
  [[nodiscard]] bool bidirectional() const { return phase_ == Phase::kBidirectional; }
  /// Vertices in the start tree and in the goal tree (0 once they are dropped).
  [[nodiscard]] std::size_t startTreeSize() const;
  [[nodiscard]] std::size_t goalTreeSize() const;

 protected:
  std::span<const NewVertex> doExtend(ConstStateRef sample, GraphContext& context,
                                      Rng& rng) override;

 private:
  enum class Phase { kUnset, kBidirectional, kExtend };

  /// One tree: states in a graph without edges, parent indices (a root is its own parent) and
  /// dynamic-domain radii (infinity until an extension from the vertex fails).
  struct Tree {
    static constexpr std::uint32_t kNoParent = 0xffffffffU;
    std::unique_ptr<ConnectivityGraph> states;
    std::unique_ptr<NearestNeighbors> nearest;
    std::vector<std::uint32_t> parent;
    std::vector<double> radius;
    [[nodiscard]] std::size_t size() const { return parent.size(); }
    std::uint32_t add(ConstStateRef x, std::uint32_t parentIndex);
  };

  void setup(GraphContext& context, Rng& rng);
  [[nodiscard]] Tree makeTree(const GraphContext& context) const;
  bool joinStraight(GraphContext& context);
  void step(ConstStateRef sample, GraphContext& context);
  bool connect(std::uint32_t from, GraphContext& context);
  void failedExtension(std::uint32_t vertex);
  void join(std::uint32_t aVertex, std::uint32_t bVertex, GraphContext& context);
  void insertPath(GraphContext& context);
  void dropTrees();

  LeanConnectOptions options_;
  ExtendGrowth extend_;
  Phase phase_ = Phase::kUnset;
  Tree start_;
  Tree goal_;
  Tree* a_ = &goal_;  ///< the tree that extends next (swapped before each step)
  Tree* b_ = &start_;
  NewVertexBatch batch_;
  std::vector<State> path_;  ///< the joined path, start to goal
  State steered_;
  State prior_;
  State next_;
};

}  // namespace lesplan
