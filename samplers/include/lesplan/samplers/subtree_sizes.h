#pragma once
/// @file subtree_sizes.h
/// Subtree sizes of the planner's tree, kept up to date incrementally under rewiring.

#include <cstdint>
#include <vector>

#include "lesplan/core/connectivity_graph.h"

namespace lesplan {

/// size(v) = 1 + d_v, with d_v the number of descendants of v in the tree (LES paper, eq.
/// (descendants)). setup() counts once by an iterative depth-first pass; update() replays the
/// iteration's ChangeLog: added vertices get size 1, then every parent change (v, old, new) in
/// order moves size(v) off the ancestors of old and onto the ancestors of new, walking this
/// class's own copy of the parent array (so each event sees the tree as it was at that moment).
/// Cost per event: the depth of the two ancestor chains; no allocation in steady state. If an
/// ancestor walk runs longer than the number of vertices (a transient cycle in the replayed
/// events), the sizes are recounted from the graph at the end of the update (counted in
/// recounts()).
class SubtreeSizes final {
 public:
  /// Counts every subtree of `graph` from scratch.
  void setup(const ConnectivityGraph& graph);
  /// Applies one iteration's changes. Precondition: every earlier change was applied.
  void update(const ConnectivityGraph& graph, const ChangeLog& changes);
  /// 1 + number of descendants of v.
  [[nodiscard]] std::uint32_t size(VertexId v) const { return size_[v.value()]; }
  [[nodiscard]] std::uint32_t descendants(VertexId v) const { return size_[v.value()] - 1; }
  [[nodiscard]] std::size_t numVertices() const { return size_.size(); }
  /// Number of full recounts after setup (0 unless a cycle was replayed).
  [[nodiscard]] std::int64_t recounts() const { return recounts_; }

  /// Subtree sizes of `graph` by a depth-first pass (the oracle of the tests).
  [[nodiscard]] static std::vector<std::uint32_t> count(const ConnectivityGraph& graph);

 private:
  bool addAlongAncestors(VertexId from, std::int64_t amount);

  std::vector<VertexId> parent_;
  std::vector<std::uint32_t> size_;
  std::int64_t recounts_ = 0;
};

}  // namespace lesplan
