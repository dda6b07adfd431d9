#include <gtest/gtest.h>

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <set>

#include "lesplan/core/connectivity_graph.h"
#include "lesplan/core/rng.h"
#include "tree_checks.h"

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

TEST(ConnectivityGraph, DijkstraThroughBgl) {
  ConnectivityGraph g(1);
  for (int i = 0; i < 4; ++i) g.addVertex(State::Constant(1, i));
  g.addEdge(VertexId(0), VertexId(1), 1.0);
  g.addEdge(VertexId(1), VertexId(2), 1.0);
  g.addEdge(VertexId(0), VertexId(2), 3.0);
  g.addEdge(VertexId(2), VertexId(3), 0.5);
  const auto dist = testing::dijkstra(g, VertexId(0));
  EXPECT_DOUBLE_EQ(dist[2], 2.0);
  EXPECT_DOUBLE_EQ(dist[3], 2.5);
}

}  // namespace
}  // namespace lesplan
