#pragma once
/// @file tree_checks.h
/// Oracles over a ConnectivityGraph: Dijkstra (BGL) and the tree invariants of the processing
/// contract. The expect...() functions report through GoogleTest (EXPECT/ASSERT in the calling
/// test).

#include <vector>

#include "lesplan/core/connectivity_graph.h"

namespace lesplan::testing {

/// Shortest-path distances from `source` over every edge of the graph (BGL's Dijkstra).
[[nodiscard]] std::vector<double> dijkstra(const ConnectivityGraph& g, VertexId source);

/// Children lists are exactly the inverse of the parent map.
void expectChildrenConsistent(const ConnectivityGraph& g);

/// No cycles: every parent chain reaches `root` within numVertices() steps.
void expectAcyclic(const ConnectivityGraph& g, VertexId root);

/// lmc(v) = g(parent(v)) + c(parent(v), v) with c the graph's cached edge cost (the tree edge is
/// a graph edge and parentEdgeCost(v) caches it), and (when `gEqualsLmc`) g = lmc, for every
/// vertex with a parent.
void expectCostsConsistent(const ConnectivityGraph& g, bool gEqualsLmc);

/// Both graphs hold the same vertices (states, g, lmc, parents) and the same edges with the same
/// costs, bit for bit.
void expectSameGraph(const ConnectivityGraph& a, const ConnectivityGraph& b);

}  // namespace lesplan::testing
