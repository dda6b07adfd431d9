#pragma once
/// @file connectivity_graph_bgl.h
/// The Boost Graph Library view of a ConnectivityGraph: graph_traits and free functions that make
/// it model VertexListGraph, IncidenceGraph, AdjacencyGraph and EdgeListGraph (undirected, no
/// parallel edges), with read-only vertex_index and edge_weight property maps. BGL algorithms run
/// on the graph itself, without a copy:
///
///   #include <boost/graph/dijkstra_shortest_paths.hpp>
///   #include "lesplan/core/connectivity_graph_bgl.h"
///   boost::dijkstra_shortest_paths(graph, start.value(),
///       boost::weight_map(boost::get(boost::edge_weight, graph)).distance_map(...));
///
/// Vertex descriptors are VertexId::value(). An edge descriptor names a source vertex and a slot of
/// its adjacency; for an undirected graph the edge {a, b} seen from b compares equal to the one
/// seen from a. Only tests and tools include this header: modules use ConnectivityGraph's own API.

#include <boost/graph/graph_traits.hpp>
#include <boost/graph/properties.hpp>
#include <boost/iterator/counting_iterator.hpp>
#include <boost/iterator/iterator_facade.hpp>
#include <boost/property_map/property_map.hpp>
#include <cstdint>
#include <utility>

#include "lesplan/core/connectivity_graph.h"

namespace lesplan::bgl {

using Vertex = std::uint32_t;

/// An edge as BGL sees it: the source, the target and the slot of the target in the source's
/// adjacency (which locates the cost in O(1)).
struct Edge {
  Vertex source = 0;
  Vertex target = 0;
  std::uint32_t slot = 0;
  /// Undirected: {a, b} and {b, a} are the same edge.
  friend bool operator==(const Edge& x, const Edge& y) {
    return (x.source == y.source && x.target == y.target) ||
           (x.source == y.target && x.target == y.source);
  }
  friend bool operator!=(const Edge& x, const Edge& y) { return !(x == y); }
};

/// Iterates the out-edges of one vertex.
class OutEdgeIterator final
    : public boost::iterator_facade<OutEdgeIterator, Edge, std::random_access_iterator_tag, Edge> {
 public:
  OutEdgeIterator() = default;
  OutEdgeIterator(const ConnectivityGraph* g, Vertex v, std::uint32_t slot)
      : g_(g), v_(v), slot_(slot) {}

 private:
  friend class boost::iterator_core_access;
  [[nodiscard]] Edge dereference() const {
    return Edge{v_, g_->neighbors(VertexId(v_))[slot_].vertex.value(), slot_};
  }
  [[nodiscard]] bool equal(const OutEdgeIterator& o) const {
    return slot_ == o.slot_ && v_ == o.v_;
  }
  void increment() { ++slot_; }
  void decrement() { --slot_; }
  void advance(std::ptrdiff_t n) { slot_ = static_cast<std::uint32_t>(slot_ + n); }
  [[nodiscard]] std::ptrdiff_t distance_to(const OutEdgeIterator& o) const {
    return static_cast<std::ptrdiff_t>(o.slot_) - static_cast<std::ptrdiff_t>(slot_);
  }
  const ConnectivityGraph* g_ = nullptr;
  Vertex v_ = 0;
  std::uint32_t slot_ = 0;
};

/// Iterates the neighbours of one vertex.
class AdjacencyIterator final
    : public boost::iterator_facade<AdjacencyIterator, Vertex, std::random_access_iterator_tag,
                                    Vertex> {
 public:
  AdjacencyIterator() = default;
  explicit AdjacencyIterator(const ConnectivityGraph::Neighbor* p) : p_(p) {}

 private:
  friend class boost::iterator_core_access;
  [[nodiscard]] Vertex dereference() const { return p_->vertex.value(); }
  [[nodiscard]] bool equal(const AdjacencyIterator& o) const { return p_ == o.p_; }
  void increment() { ++p_; }
  void decrement() { --p_; }
  void advance(std::ptrdiff_t n) { p_ += n; }
  [[nodiscard]] std::ptrdiff_t distance_to(const AdjacencyIterator& o) const { return o.p_ - p_; }
  const ConnectivityGraph::Neighbor* p_ = nullptr;
};

/// Iterates every undirected edge once (from its lower-numbered end).
class EdgeIterator final
    : public boost::iterator_facade<EdgeIterator, Edge, std::forward_iterator_tag, Edge> {
 public:
  EdgeIterator() = default;
  EdgeIterator(const ConnectivityGraph* g, Vertex v) : g_(g), v_(v) { settle(); }

 private:
  friend class boost::iterator_core_access;
  [[nodiscard]] Edge dereference() const {
    return Edge{v_, g_->neighbors(VertexId(v_))[slot_].vertex.value(), slot_};
  }
  [[nodiscard]] bool equal(const EdgeIterator& o) const { return v_ == o.v_ && slot_ == o.slot_; }
  void increment() {
    ++slot_;
    settle();
  }
  /// Moves to the next slot whose neighbour is above v_ (each edge is listed at both ends).
  void settle() {
    const auto n = static_cast<Vertex>(g_->numVertices());
    while (v_ < n) {
      const auto& list = g_->neighbors(VertexId(v_));
      while (slot_ < list.size() && list[slot_].vertex.value() < v_) ++slot_;
      if (slot_ < list.size()) return;
      ++v_;
      slot_ = 0;
    }
  }
  const ConnectivityGraph* g_ = nullptr;
  Vertex v_ = 0;
  std::uint32_t slot_ = 0;
};

/// Readable property map: the cached cost of an edge (get(map, e) and map[e]).
struct EdgeWeightMap : boost::put_get_helper<double, EdgeWeightMap> {
  using key_type = Edge;
  using value_type = double;
  using reference = double;
  using category = boost::readable_property_map_tag;
  explicit EdgeWeightMap(const ConnectivityGraph* g = nullptr) : graph(g) {}
  double operator[](const Edge& e) const {
    return graph->neighbors(VertexId(e.source))[e.slot].cost;
  }
  const ConnectivityGraph* graph;
};

struct TraversalCategory : boost::incidence_graph_tag,
                           boost::adjacency_graph_tag,
                           boost::vertex_list_graph_tag,
                           boost::edge_list_graph_tag {};

}  // namespace lesplan::bgl

namespace boost {

template <>
struct graph_traits<lesplan::ConnectivityGraph> {
  using vertex_descriptor = lesplan::bgl::Vertex;
  using edge_descriptor = lesplan::bgl::Edge;
  using directed_category = undirected_tag;
  using edge_parallel_category = disallow_parallel_edge_tag;
  using traversal_category = lesplan::bgl::TraversalCategory;
  using out_edge_iterator = lesplan::bgl::OutEdgeIterator;
  using adjacency_iterator = lesplan::bgl::AdjacencyIterator;
  using vertex_iterator = boost::counting_iterator<lesplan::bgl::Vertex>;
  using edge_iterator = lesplan::bgl::EdgeIterator;
  using vertices_size_type = std::size_t;
  using edges_size_type = std::size_t;
  using degree_size_type = std::size_t;
  static vertex_descriptor null_vertex() { return lesplan::kNoVertex.value(); }
};

template <>
struct property_map<lesplan::ConnectivityGraph, vertex_index_t> {
  using type = typed_identity_property_map<lesplan::bgl::Vertex>;
  using const_type = type;
};
template <>
struct property_map<lesplan::ConnectivityGraph, edge_weight_t> {
  using type = lesplan::bgl::EdgeWeightMap;
  using const_type = type;
};

}  // namespace boost

namespace lesplan {

// The BGL free functions: found by argument-dependent lookup from inside BGL's algorithms, and
// declared in namespace boost below for qualified calls (boost::num_vertices(g)).
// NOLINTBEGIN(readability-identifier-naming): BGL's names.

inline bgl::Vertex source(const bgl::Edge& e, const ConnectivityGraph&) { return e.source; }
inline bgl::Vertex target(const bgl::Edge& e, const ConnectivityGraph&) { return e.target; }

inline std::pair<bgl::OutEdgeIterator, bgl::OutEdgeIterator> out_edges(bgl::Vertex v,
                                                                       const ConnectivityGraph& g) {
  const auto n = static_cast<std::uint32_t>(g.degree(VertexId(v)));
  return {bgl::OutEdgeIterator(&g, v, 0), bgl::OutEdgeIterator(&g, v, n)};
}
inline std::size_t out_degree(bgl::Vertex v, const ConnectivityGraph& g) {
  return g.degree(VertexId(v));
}
inline std::pair<bgl::AdjacencyIterator, bgl::AdjacencyIterator> adjacent_vertices(
    bgl::Vertex v, const ConnectivityGraph& g) {
  const auto& list = g.neighbors(VertexId(v));
  return {bgl::AdjacencyIterator(list.data()), bgl::AdjacencyIterator(list.data() + list.size())};
}
inline std::pair<boost::counting_iterator<bgl::Vertex>, boost::counting_iterator<bgl::Vertex>>
vertices(const ConnectivityGraph& g) {
  return {boost::counting_iterator<bgl::Vertex>(0),
          boost::counting_iterator<bgl::Vertex>(static_cast<bgl::Vertex>(g.numVertices()))};
}
inline std::size_t num_vertices(const ConnectivityGraph& g) { return g.numVertices(); }
inline std::pair<bgl::EdgeIterator, bgl::EdgeIterator> edges(const ConnectivityGraph& g) {
  return {bgl::EdgeIterator(&g, 0),
          bgl::EdgeIterator(&g, static_cast<bgl::Vertex>(g.numVertices()))};
}
inline std::size_t num_edges(const ConnectivityGraph& g) { return g.numEdges(); }
// NOLINTEND(readability-identifier-naming)

}  // namespace lesplan

namespace boost {

using lesplan::adjacent_vertices;
using lesplan::edges;
using lesplan::num_edges;
using lesplan::num_vertices;
using lesplan::out_degree;
using lesplan::out_edges;
using lesplan::source;
using lesplan::target;
using lesplan::vertices;

// The property maps of the graph; the tag argument brings them into argument-dependent lookup.

inline typed_identity_property_map<lesplan::bgl::Vertex> get(vertex_index_t,
                                                             const lesplan::ConnectivityGraph&) {
  return {};
}
inline lesplan::bgl::EdgeWeightMap get(edge_weight_t, const lesplan::ConnectivityGraph& g) {
  return lesplan::bgl::EdgeWeightMap(&g);
}

}  // namespace boost
