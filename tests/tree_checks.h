#pragma once
// Oracles over a ConnectivityGraph shared by the tests: Dijkstra (BGL), tree invariants.
#include <gtest/gtest.h>

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <vector>

#include "lesplan/core/connectivity_graph.h"
#include "lesplan/core/connectivity_graph_bgl.h"

namespace lesplan::testing {

/// Shortest-path distances from `source` over every edge of the graph (BGL's Dijkstra).
inline std::vector<double> dijkstra(const ConnectivityGraph& g, VertexId source) {
  std::vector<double> dist(g.numVertices(), kInfinity);
  boost::dijkstra_shortest_paths(
      g, source.value(),
      boost::weight_map(boost::get(boost::edge_weight, g))
          .distance_map(boost::make_iterator_property_map(dist.begin(),
                                                          boost::get(boost::vertex_index, g))));
  return dist;
}

/// Children lists are exactly the inverse of the parent map.
inline void expectChildrenConsistent(const ConnectivityGraph& g) {
  std::vector<std::uint32_t> counted(g.numVertices(), 0);
  for (std::uint32_t i = 0; i < g.numVertices(); ++i) {
    const VertexId v(i);
    std::uint32_t n = 0;
    g.forEachChild(v, [&](VertexId c) {
      EXPECT_EQ(g.parent(c), v) << "child " << c.value() << " of " << i;
      ++counted[c.value()];
      ++n;
    });
    EXPECT_EQ(n, g.numChildren(v));
  }
  for (std::uint32_t i = 0; i < g.numVertices(); ++i) {
    EXPECT_EQ(counted[i], g.parent(VertexId(i)).valid() ? 1u : 0u) << "vertex " << i;
  }
}

/// No cycles: every parent chain reaches a root within numVertices() steps.
inline void expectAcyclic(const ConnectivityGraph& g, VertexId root) {
  for (std::uint32_t i = 0; i < g.numVertices(); ++i) {
    VertexId v(i);
    std::size_t steps = 0;
    while (g.parent(v).valid() && steps <= g.numVertices()) {
      v = g.parent(v);
      ++steps;
    }
    ASSERT_LE(steps, g.numVertices()) << "cycle through vertex " << i;
    if (g.parent(VertexId(i)).valid()) {
      EXPECT_EQ(v, root);
    }
  }
}

/// lmc(v) = g(parent(v)) + c(parent(v), v) with c the graph's cached edge cost, and (when
/// `gEqualsLmc`) g = lmc, for every vertex with a parent.
inline void expectCostsConsistent(const ConnectivityGraph& g, bool gEqualsLmc) {
  for (std::uint32_t i = 0; i < g.numVertices(); ++i) {
    const VertexId v(i);
    const VertexId p = g.parent(v);
    if (!p.valid()) continue;
    const auto c = g.edgeCost(p, v);
    ASSERT_TRUE(c.has_value()) << "tree edge " << p.value() << "->" << i << " not in the graph";
    EXPECT_DOUBLE_EQ(g.parentEdgeCost(v), *c);
    EXPECT_NEAR(g.lmc(v), g.g(p) + *c, 1e-9 * (1.0 + g.lmc(v))) << "vertex " << i;
    if (gEqualsLmc) {
      EXPECT_DOUBLE_EQ(g.g(v), g.lmc(v)) << "vertex " << i;
    }
  }
}

}  // namespace lesplan::testing
