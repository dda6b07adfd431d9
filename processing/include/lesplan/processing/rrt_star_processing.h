#pragma once
/// @file rrt_star_processing.h
/// RRT* local rewiring.

#include <vector>

#include "lesplan/core/processing.h"

namespace lesplan {

/// RRT* local rewiring: choose the best parent of the new vertex among its near set, then make it
/// the parent of every near vertex whose cost-to-come it improves, propagating the change of g to
/// all descendants (so that g(v) = g(parent(v)) + c(parent(v), v) holds everywhere after each
/// iteration). lmc is kept equal to g.
/// Reference: Karaman & Frazzoli, "Sampling-based algorithms for optimal motion planning", 2011.
class RrtStarProcessing final : public Processing {
 protected:
  void doProcess(std::span<const NewVertex> added, GraphContext& context) override;
  void doCounters(CounterList& out) const override;

 private:
  void chooseParent(const NewVertex& nv, ConnectivityGraph& graph);
  void rewireNeighbours(const NewVertex& nv, ConnectivityGraph& graph);
  /// Sets g(root) = g and recomputes g over root's subtree (iterative, reusable stack).
  void propagateCost(VertexId root, double g, ConnectivityGraph& graph);

  std::vector<VertexId> stack_;
  std::int64_t propagated_ = 0;
};

}  // namespace lesplan
