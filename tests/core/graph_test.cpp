#include <gtest/gtest.h>

#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/connected_components.hpp>
#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/graph/graph_concepts.hpp>
#include <set>

#include "lesplan/core/connectivity_graph.h"
#include "lesplan/core/connectivity_graph_bgl.h"
#include "lesplan/core/rng.h"
#include "lesplan/testing/tree_checks.h"

namespace lesplan {
namespace {

TEST(ConnectivityGraph, VerticesEdgesAndStates) {
  ConnectivityGraph g(3);
  const VertexId a = g.addVertex(State::Constant(3, 1.0));
  const VertexId b = g.addVertex(State::Constant(3, 2.0));
  EXPECT_EQ(g.numVertices(), 2u);
  EXPECT_EQ(g.state(b)[2], 2.0);
  g.addEdge(a, b, 0.5);
  EXPECT_EQ(g.numEdges(), 1u);
  EXPECT_EQ(g.edgeCost(a, b), 0.5);
  EXPECT_EQ(g.edgeCost(b, a), 0.5);
  EXPECT_EQ(g.degree(a), 1u);
  EXPECT_TRUE(std::isinf(g.g(a)));
  EXPECT_FALSE(g.parent(a).valid());
}

TEST(ConnectivityGraph, ChildrenListsFollowParentsAndRewiringsAreCounted) {
  ConnectivityGraph g(1);
  std::vector<VertexId> v;
  for (int i = 0; i < 6; ++i) v.push_back(g.addVertex(State::Constant(1, i)));
  g.setParent(v[1], v[0], 1.0);
  g.setParent(v[2], v[0], 1.0);
  g.setParent(v[3], v[1], 1.0);
  EXPECT_EQ(g.rewirings(), 0u);  // first parents are not rewirings
  EXPECT_EQ(g.numChildren(v[0]), 2u);
  g.setParent(v[3], v[2], 1.0);
  EXPECT_EQ(g.rewirings(), 1u);
  EXPECT_EQ(g.numChildren(v[1]), 0u);
  EXPECT_EQ(g.numChildren(v[2]), 1u);
  g.setParent(v[3], v[2], 0.5);  // same parent, new cost: not a rewiring
  EXPECT_EQ(g.rewirings(), 1u);
  EXPECT_EQ(g.parentEdgeCost(v[3]), 0.5);
  g.setParent(v[2], kNoVertex, 0.0);
  EXPECT_EQ(g.numChildren(v[0]), 1u);
  EXPECT_EQ(g.changes().reparented.size(), 5u);  // the same-parent call logs nothing
}

TEST(ConnectivityGraph, RandomReparentingKeepsChildrenConsistent) {
  ConnectivityGraph g(1);
  Rng rng(9);
  const int n = 300;
  for (int i = 0; i < n; ++i) g.addVertex(State::Constant(1, i));
  // Random forest where parent id < child id (no cycles), rewired many times.
  for (int round = 0; round < 5000; ++round) {
    const auto c = static_cast<std::uint32_t>(1 + rng.uniformIndex(n - 1));
    const auto p = static_cast<std::uint32_t>(rng.uniformIndex(c));
    g.setParent(VertexId(c), VertexId(p), 1.0);
  }
  testing::expectChildrenConsistent(g);
}

struct TestEdge {
  std::uint32_t a, b;
  double cost;
};

/// A 1-D graph of n vertices (vertex i at x = i) with the given edges.
ConnectivityGraph smallGraph(int n, std::initializer_list<TestEdge> edges) {
  ConnectivityGraph g(1);
  for (int i = 0; i < n; ++i) g.addVertex(State::Constant(1, i));
  for (const TestEdge& e : edges) g.addEdge(VertexId(e.a), VertexId(e.b), e.cost);
  return g;
}

TEST(ConnectivityGraph, DijkstraThroughBgl) {
  const ConnectivityGraph g = smallGraph(4, {{0, 1, 1.0}, {1, 2, 1.0}, {0, 2, 3.0}, {2, 3, 0.5}});
  const auto dist = testing::dijkstra(g, VertexId(0));
  EXPECT_DOUBLE_EQ(dist[2], 2.0);
  EXPECT_DOUBLE_EQ(dist[3], 2.5);
}

// The graph models BGL's concepts itself (no copy into an adjacency_list).
BOOST_CONCEPT_ASSERT((boost::VertexListGraphConcept<ConnectivityGraph>));
BOOST_CONCEPT_ASSERT((boost::IncidenceGraphConcept<ConnectivityGraph>));
BOOST_CONCEPT_ASSERT((boost::AdjacencyGraphConcept<ConnectivityGraph>));
BOOST_CONCEPT_ASSERT((boost::EdgeListGraphConcept<ConnectivityGraph>));
BOOST_CONCEPT_ASSERT((boost::ReadablePropertyMapConcept<
                      boost::property_map<ConnectivityGraph, boost::edge_weight_t>::const_type,
                      boost::graph_traits<ConnectivityGraph>::edge_descriptor>));

TEST(ConnectivityGraph, BglViewMatchesTheGraphsOwnApi) {
  ConnectivityGraph g(1);
  Rng rng(3);
  const int n = 60;
  for (int i = 0; i < n; ++i) g.addVertex(State::Constant(1, i));
  std::set<std::pair<std::uint32_t, std::uint32_t>> added;
  for (int k = 0; k < 150; ++k) {
    auto a = static_cast<std::uint32_t>(rng.uniformIndex(n));
    auto b = static_cast<std::uint32_t>(rng.uniformIndex(n));
    if (a == b) continue;
    if (a > b) std::swap(a, b);
    if (!added.insert({a, b}).second) continue;
    g.addEdge(VertexId(a), VertexId(b), 0.5 + 0.01 * k);
  }
  EXPECT_EQ(boost::num_edges(g), added.size());
  EXPECT_EQ(boost::num_vertices(g), static_cast<std::size_t>(n));
  // Every out-edge is a graph edge with the cached cost, seen from its source.
  const auto weight = boost::get(boost::edge_weight, g);
  std::size_t outEdges = 0;
  for (auto [v, vEnd] = boost::vertices(g); v != vEnd; ++v) {
    EXPECT_EQ(boost::out_degree(*v, g), g.degree(VertexId(*v)));
    for (auto [e, eEnd] = boost::out_edges(*v, g); e != eEnd; ++e, ++outEdges) {
      EXPECT_EQ(boost::source(*e, g), *v);
      EXPECT_EQ(boost::get(weight, *e), g.edgeCost(VertexId(*v), VertexId(boost::target(*e, g))));
    }
    std::size_t adjacent = 0;
    for (auto [u, uEnd] = boost::adjacent_vertices(*v, g); u != uEnd; ++u, ++adjacent) {
      EXPECT_TRUE(g.edgeCost(VertexId(*v), VertexId(*u)).has_value());
    }
    EXPECT_EQ(adjacent, g.degree(VertexId(*v)));
  }
  EXPECT_EQ(outEdges, 2 * added.size());
  // The edge list names each undirected edge once, from its lower end.
  std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
  for (auto [e, eEnd] = boost::edges(g); e != eEnd; ++e) {
    EXPECT_LT(boost::source(*e, g), boost::target(*e, g));
    EXPECT_TRUE(listed.insert({boost::source(*e, g), boost::target(*e, g)}).second);
  }
  EXPECT_EQ(listed, added);
}

TEST(ConnectivityGraph, BglAlgorithmsRunOnTheGraph) {
  // Two components: a path 0-1-2 and an edge 3-4; vertex 5 isolated.
  const ConnectivityGraph g = smallGraph(6, {{0, 1, 1.0}, {1, 2, 1.0}, {3, 4, 1.0}});
  std::vector<int> component(g.numVertices());
  const int count = boost::connected_components(
      g, boost::make_iterator_property_map(component.begin(), boost::get(boost::vertex_index, g)));
  EXPECT_EQ(count, 3);
  EXPECT_EQ(component[0], component[2]);
  EXPECT_NE(component[0], component[3]);
  std::vector<std::uint32_t> order;
  struct Recorder : boost::default_bfs_visitor {
    std::vector<std::uint32_t>* order;
    void discover_vertex(std::uint32_t v, const ConnectivityGraph&) const { order->push_back(v); }
  } recorder;
  recorder.order = &order;
  boost::breadth_first_search(g, 2u, boost::visitor(recorder));
  EXPECT_EQ(order, (std::vector<std::uint32_t>{2, 1, 0}));
}

}  // namespace
}  // namespace lesplan
