#pragma once
/// @file rrt_sharp_processing.h
/// RRT# global rewiring by value iteration.

#include <string>
#include <vector>

#include "lesplan/core/indexed_heap.h"
#include "lesplan/core/processing.h"

namespace lesplan {

/// RRT# (value iteration). Every vertex holds g and lmc = min over neighbours u of g(u) + c(u, v),
/// its argmin being the tree parent. Inconsistent (g != lmc) promising (lmc + h < c_best) vertices
/// wait in a true min-priority queue keyed (lmc + h, lmc), compared lexicographically. After each
/// Extend the new vertex's lmc is computed from its near set and it is queued; Replan then pops
/// while the minimum key is below the key (c_best, c_best) of the best goal vertex: g(v) <- lmc(v),
/// and every neighbour s with g(v) + c(v, s) < lmc(s) gets lmc(s), parent(s) = v and is re-keyed.
/// Postcondition of every process(): each promising vertex has g = lmc = its shortest-path
/// distance from the start in the graph (Dijkstra is the oracle in the tests).
/// Unlike OMPL-derived RRT# queues (ordered with !isCostBetterThan, a max-heap), this is a
/// min-heap. Reference: Arslan & Tsiotras, "Use of relaxation methods in sampling-based algorithms
/// for optimal motion planning", ICRA 2013.
class RrtSharpProcessing final : public Processing {
 public:
  /// The queue key (lmc + h, lmc).
  struct Key {
    double f;
    double lmc;
    bool operator<(const Key& o) const { return f < o.f || (f == o.f && lmc < o.lmc); }
  };

  /// Appends one line per violated invariant of the value iteration after a process() (for tests
  /// and debug runs, O(V + E); never called while planning): every vertex outside the queue is
  /// consistent (g = lmc) or not promising (lmc + h >= c_best); every queued one is inconsistent
  /// with the key (lmc + h, lmc); lmc(v) <= g(u) + c(u, v) for every edge (u, v), v not the start;
  /// the queue's minimum is not below (c_best, c_best).
  void checkInvariants(const PlannerView& view, std::vector<std::string>& out) const;

 protected:
  void doSetup(GraphContext& context) override;
  void doProcess(std::span<const NewVertex> added, GraphContext& context) override;
  void doCounters(CounterList& out) const override;

 private:
  void updateLmcFromNearSet(const NewVertex& nv, ConnectivityGraph& graph);
  void updateQueue(VertexId v, double bestCost, const ConnectivityGraph& graph);
  void replan(GraphContext& context);

  IndexedMinHeap<Key> queue_;
  std::vector<double> h_;  ///< cached heuristic per vertex
  std::int64_t expansions_ = 0;
};

}  // namespace lesplan
