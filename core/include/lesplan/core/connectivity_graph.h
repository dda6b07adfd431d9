#pragma once
/// @file connectivity_graph.h
/// The planner's connectivity graph G = (V, E) (an RRG) with its embedded spanning tree.
///
/// The graph is a boost::adjacency_list; this header is the only public header of the project that
/// names a BGL type. Modules use the small API below (strong vertex ids, per-vertex arrays). Tests
/// and tools that want a BGL algorithm (Dijkstra as an oracle) call bgl() and edgeCost().

#include <boost/graph/adjacency_list.hpp>
#include <cstdint>
#include <optional>
#include <vector>

#include "lesplan/core/pool_allocator.h"
#include "lesplan/core/types.h"

namespace boost {
/// Out-edge lists of the connectivity graph: vectors whose blocks come from the BlockPool.
template <class ValueType>
struct container_gen<lesplan::detail::PooledVecS, ValueType> {
  using type = std::vector<ValueType, lesplan::detail::PoolAllocator<ValueType>>;
};
template <>
struct parallel_edge_traits<lesplan::detail::PooledVecS> {
  using type = allow_parallel_edge_tag;
};
}  // namespace boost

namespace lesplan {

/// A change of tree parent, recorded for the samplers' bookkeeping.
struct ParentChange {
  VertexId vertex;
  VertexId oldParent;  ///< kNoVertex when the vertex had no parent
  VertexId newParent;  ///< kNoVertex when the vertex was detached
};

/// What changed in the graph since the last clear(): delivered to samplers once per iteration as
/// one batch (no per-element virtual call). Buffers keep their capacity across iterations.
struct ChangeLog {
  std::vector<VertexId> added;
  std::vector<ParentChange> reparented;
  /// Vertices whose g changed (a vertex may appear more than once).
  std::vector<VertexId> costChanged;
  bool bestCostImproved = false;
  double bestCost = kInfinity;

  void clear() {
    added.clear();
    reparented.clear();
    costChanged.clear();
    bestCostImproved = false;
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
  /// Undirected adjacency with the edge list in one vector (EdgeListS = vecS): adding an edge
  /// allocates nothing beyond amortised vector growth (a directedS adjacency_list would heap-allocate
  /// every edge's property). The edge weight is the cached edge cost; the graph also keeps the
  /// costs in per-vertex arrays aligned with the out-edge order, so that neighbour iteration on
  /// the hot path reads them contiguously.
  /// Out-edge lists draw from a pool (detail::BlockPool), so a new vertex's adjacency costs no
  /// system allocation in steady state.
  using Bgl = boost::adjacency_list<detail::PooledVecS, boost::vecS, boost::undirectedS,
                                    boost::no_property,
                                    boost::property<boost::edge_weight_t, double>,
                                    boost::no_property, boost::vecS>;

  explicit ConnectivityGraph(int dimension);

  void reserve(std::size_t vertices);
  [[nodiscard]] int dimension() const { return dimension_; }
  [[nodiscard]] std::size_t numVertices() const { return g_.size(); }
  /// Number of undirected edges.
  [[nodiscard]] std::size_t numEdges() const { return boost::num_edges(bgl_); }

  /// Adds a vertex with g = lmc = infinity and no parent. Precondition: x has size dimension().
  VertexId addVertex(ConstStateRef x);
  /// Adds the undirected edge {a, b} with its cost. Preconditions: a != b, both exist, the edge is
  /// not already present (not checked in release builds), cost >= 0.
  void addEdge(VertexId a, VertexId b, double cost);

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

  [[nodiscard]] std::size_t degree(VertexId v) const { return costs_[index(v)].size(); }
  /// Calls f(neighbour, edgeCost) for every graph neighbour of v, in insertion order.
  template <class F>
  void forEachNeighbor(VertexId v, F&& f) const {
    const CostList& costs = costs_[index(v)];
    auto [it, end] = boost::adjacent_vertices(index(v), bgl_);
    for (std::size_t i = 0; it != end; ++it, ++i) {
      f(VertexId(static_cast<std::uint32_t>(*it)), costs[i]);
    }
  }
  /// Cost of edge {a, b}, or nullopt when there is none (linear in degree(a); for tests and tools).
  [[nodiscard]] std::optional<double> edgeCost(VertexId a, VertexId b) const;

  /// Parent changes of vertices that already had a parent, since construction.
  [[nodiscard]] std::uint64_t rewirings() const { return rewirings_; }

  /// The batch of changes since the planner last cleared it.
  [[nodiscard]] ChangeLog& changes() { return log_; }
  [[nodiscard]] const ChangeLog& changes() const { return log_; }

  /// The underlying BGL graph (vertex descriptor = VertexId::value()).
  [[nodiscard]] const Bgl& bgl() const { return bgl_; }

 private:
  [[nodiscard]] static std::size_t index(VertexId v) { return v.value(); }
  void unlinkChild(VertexId v);

  int dimension_;
  Bgl bgl_;
  std::vector<double> states_;
  std::vector<double> g_, lmc_, parentCost_;
  std::vector<VertexId> parent_, firstChild_, nextSibling_, prevSibling_;
  std::vector<std::uint32_t> numChildren_;
  using CostList = std::vector<double, detail::PoolAllocator<double>>;
  std::vector<CostList> costs_;
  std::uint64_t rewirings_ = 0;
  ChangeLog log_;
};

}  // namespace lesplan
