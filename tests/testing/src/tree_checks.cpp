#include "lesplan/testing/tree_checks.h"

#include <gtest/gtest.h>

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <cstring>

#include "lesplan/core/connectivity_graph_bgl.h"

namespace lesplan::testing {

std::vector<double> dijkstra(const ConnectivityGraph& g, VertexId source) {
  std::vector<double> dist(g.numVertices(), kInfinity);
  boost::dijkstra_shortest_paths(g, source.value(),
                                 boost::weight_map(boost::get(boost::edge_weight, g))
                                     .distance_map(boost::make_iterator_property_map(
                                         dist.begin(), boost::get(boost::vertex_index, g))));
  return dist;
}

void expectChildrenConsistent(const ConnectivityGraph& g) {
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

void expectAcyclic(const ConnectivityGraph& g, VertexId root) {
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

void expectCostsConsistent(const ConnectivityGraph& g, bool gEqualsLmc) {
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

void expectSameGraph(const ConnectivityGraph& a, const ConnectivityGraph& b) {
  ASSERT_EQ(a.dimension(), b.dimension());
  ASSERT_EQ(a.numVertices(), b.numVertices());
  ASSERT_EQ(a.numEdges(), b.numEdges());
  EXPECT_EQ(
      0, std::memcmp(a.stateData(), b.stateData(),
                     a.numVertices() * static_cast<std::size_t>(a.dimension()) * sizeof(double)));
  for (std::uint32_t i = 0; i < a.numVertices(); ++i) {
    const VertexId v(i);
    ASSERT_EQ(a.parent(v), b.parent(v)) << "vertex " << i;
    // Compare bits: infinities compare equal, and so must everything else.
    const double ga = a.g(v), gb = b.g(v), la = a.lmc(v), lb = b.lmc(v);
    EXPECT_EQ(0, std::memcmp(&ga, &gb, sizeof(double))) << "g of vertex " << i;
    EXPECT_EQ(0, std::memcmp(&la, &lb, sizeof(double))) << "lmc of vertex " << i;
    const auto& na = a.neighbors(v);
    const auto& nb = b.neighbors(v);
    ASSERT_EQ(na.size(), nb.size()) << "degree of vertex " << i;
    for (std::size_t k = 0; k < na.size(); ++k) {
      EXPECT_EQ(na[k].vertex, nb[k].vertex) << "edge " << k << " of vertex " << i;
      EXPECT_EQ(na[k].cost, nb[k].cost) << "edge " << k << " of vertex " << i;
    }
  }
}

}  // namespace lesplan::testing
