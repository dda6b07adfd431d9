#pragma once
/// @file connectivity_graph.h
/// The planner's connectivity graph G = (V, E) (an RRG) with its embedded spanning tree.
///
/// Modules use the small API below (strong vertex ids, per-vertex arrays) and never name a BGL
/// type. The graph is a Boost Graph Library graph all the same: connectivity_graph_bgl.h makes it
/// model BGL's VertexListGraph, IncidenceGraph, AdjacencyGraph and EdgeListGraph concepts with
/// vertex_index and edge_weight property maps, so that tests and tools run BGL algorithms
/// (Dijkstra as an oracle) on it directly, one include away.

#include <cstdint>
#include <optional>
#include <vector>

#include "lesplan/core/pool_allocator.h"
#include "lesplan/core/types.h"

namespace lesplan {

/// A change of tree parent, recorded for the samplers' bookkeeping.
struct ParentChange {
  VertexId vertex;
  VertexId oldParent;  ///< kNoVertex when the vertex had no parent
  VertexId newParent;  ///< kNoVertex when the vertex was detached
};

/// What changed in the graph since the last clear(): delivered to samplers once per iteration as
/// one batch (no per-element virtual call). Buffers keep their capacity across iterations. (The
/// best cost is the planner's: PlannerView::bestCost.)
struct ChangeLog {
  std::vector<VertexId> added;
  std::vector<ParentChange> reparented;
  /// Vertices whose g changed (a vertex may appear more than once).
  std::vector<VertexId> costChanged;

  void clear() {
    added.clear();
    reparented.clear();
    costChanged.clear();
  }
};

/// The connectivity graph. Every vertex holds its state (contiguous storage, d doubles per vertex),
/// its cost-to-come g, its one-step look-ahead lmc (RRT#; equal to g for other processing
/// modules), its tree parent with the cached parent-edge cost, and an intrusive list of tree
/// children (insertion and removal in O(1), no allocation). Edges are undirected (stored in both
/// directions) and cache their cost. Invariant kept by setParent: the children lists are the
/// inverse of the parent map; every parent change of a vertex that already had a parent counts as
/// one rewiring (the LES paper's "number of tree rewirings").
class ConnectivityGraph final {
 public:
  /// One entry of a vertex's adjacency: the neighbour and the cached cost of the edge. An
  /// undirected edge {a, b} is an entry in a's list and one in b's, so that neighbour iteration
  /// on the hot path (RRT# expansion, rewiring) reads one contiguous array per vertex.
  struct Neighbor {
    VertexId vertex;
    double cost;
  };
  /// A vertex's adjacency, in insertion order. Its blocks come from a thread-local pool
  /// (detail::BlockPool), so a vertex's list grows without a system allocation in steady state.
  using NeighborList = std::vector<Neighbor, detail::PoolAllocator<Neighbor>>;

  explicit ConnectivityGraph(int dimension);

  void reserve(std::size_t vertices);
  [[nodiscard]] int dimension() const { return dimension_; }
  [[nodiscard]] std::size_t numVertices() const { return g_.size(); }
  /// Number of undirected edges.
  [[nodiscard]] std::size_t numEdges() const { return numEdges_; }

  /// Adds a vertex with g = lmc = infinity and no parent. Precondition: x has size dimension().
  VertexId addVertex(ConstStateRef x);
  /// Makes room for `edges` edges at v without regrowing its adjacency (a growth module that knows
  /// the near set of a new vertex calls this before adding the edges).
  void reserveDegree(VertexId v, std::size_t edges) { adjacency_[index(v)].reserve(edges); }
  /// Adds the undirected edge {a, b} with its cost. Preconditions: a != b, both exist, the edge is
  /// not already present (not checked in release builds), cost >= 0.
  void addEdge(VertexId a, VertexId b, double cost);

  /// Asks the memory system for v's state and its adjacency's bookkeeping ahead of use (a hint:
  /// no effect on the graph). A growth module that checks a near set's edges one by one calls it
  /// for the next vertex while it checks the current one.
  void prefetchVertex(VertexId v) const {
    const double* x = states_.data() + index(v) * dimension_;
    __builtin_prefetch(x);
    __builtin_prefetch(x + dimension_ - 1);
    __builtin_prefetch(&adjacency_[index(v)]);
  }
  /// Asks for the slot v's next edge will be written to (after prefetchVertex(v)).
  void prefetchNextEdge(VertexId v) const {
    const NeighborList& list = adjacency_[index(v)];
    __builtin_prefetch(list.data() + list.size(), 1);
  }

  [[nodiscard]] Eigen::Map<const Eigen::VectorXd> state(VertexId v) const {
    return Eigen::Map<const Eigen::VectorXd>(states_.data() + index(v) * dimension_, dimension_);
  }
  /// All states, vertex after vertex (for nearest-neighbour structures).
  [[nodiscard]] const double* stateData() const { return states_.data(); }

  [[nodiscard]] double g(VertexId v) const { return g_[index(v)]; }
  void setG(VertexId v, double value) {
    double& slot = g_[index(v)];
    if (slot != value) {
      slot = value;
      log_.costChanged.push_back(v);
    }
  }
  [[nodiscard]] double lmc(VertexId v) const { return lmc_[index(v)]; }
  void setLmc(VertexId v, double value) { lmc_[index(v)] = value; }
  /// Every vertex's g and lmc, in vertex order (numVertices() each; for read-only views, which
  /// adding a vertex invalidates).
  [[nodiscard]] const double* gData() const { return g_.data(); }
  [[nodiscard]] const double* lmcData() const { return lmc_.data(); }

  [[nodiscard]] VertexId parent(VertexId v) const { return parent_[index(v)]; }
  /// Cost of the edge (parent(v), v); infinity without a parent.
  [[nodiscard]] double parentEdgeCost(VertexId v) const { return parentCost_[index(v)]; }
  /// Makes p the tree parent of v (p = kNoVertex detaches v) with the cost of edge (p, v).
  /// Maintains children lists, logs the change and counts a rewiring when v had another parent.
  void setParent(VertexId v, VertexId p, double edgeCost);

  [[nodiscard]] std::uint32_t numChildren(VertexId v) const { return numChildren_[index(v)]; }
  [[nodiscard]] VertexId firstChild(VertexId v) const { return firstChild_[index(v)]; }
  [[nodiscard]] VertexId nextSibling(VertexId v) const { return nextSibling_[index(v)]; }
  template <class F>
  void forEachChild(VertexId v, F&& f) const {
    for (VertexId c = firstChild(v); c.valid(); c = nextSibling(c)) f(c);
  }

  [[nodiscard]] std::size_t degree(VertexId v) const { return adjacency_[index(v)].size(); }
  /// Calls f(neighbour, edgeCost) for every graph neighbour of v, in insertion order.
  template <class F>
  void forEachNeighbor(VertexId v, F&& f) const {
    for (const Neighbor& n : adjacency_[index(v)]) f(n.vertex, n.cost);
  }
  /// v's adjacency, in insertion order (what forEachNeighbor visits).
  [[nodiscard]] const NeighborList& neighbors(VertexId v) const { return adjacency_[index(v)]; }
  /// Cost of edge {a, b}, or nullopt when there is none (linear in degree(a); for tests and tools).
  [[nodiscard]] std::optional<double> edgeCost(VertexId a, VertexId b) const;

  /// Parent changes of vertices that already had a parent, since construction.
  [[nodiscard]] std::uint64_t rewirings() const { return rewirings_; }

  /// The batch of changes since the planner last cleared it.
  [[nodiscard]] ChangeLog& changes() { return log_; }
  [[nodiscard]] const ChangeLog& changes() const { return log_; }

 private:
  [[nodiscard]] static std::size_t index(VertexId v) { return v.value(); }
  void unlinkChild(VertexId v);

  int dimension_;
  std::vector<double> states_;
  std::vector<double> g_, lmc_, parentCost_;
  std::vector<VertexId> parent_, firstChild_, nextSibling_, prevSibling_;
  std::vector<std::uint32_t> numChildren_;
  std::vector<NeighborList> adjacency_;
  std::size_t numEdges_ = 0;
  std::uint64_t rewirings_ = 0;
  ChangeLog log_;
};

}  // namespace lesplan
