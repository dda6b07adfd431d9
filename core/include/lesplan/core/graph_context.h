#pragma once
/// @file graph_context.h
/// What graph-growth and graph-processing modules work on.

#include <span>

#include "lesplan/core/collision_checker.h"
#include "lesplan/core/connectivity_graph.h"
#include "lesplan/core/nearest_neighbors.h"
#include "lesplan/core/planner_view.h"

namespace lesplan {

/// An edge from a new vertex to a vertex of its near set, with its cost.
struct NearEdge {
  VertexId vertex;
  double cost;
};

/// A vertex added by graph growth: its id, the vertex it was steered from, and the edges that were
/// added to it (valid near-set edges, `from` included). The span stays valid until the next
/// extend().
struct NewVertex {
  VertexId id;
  VertexId from;
  std::span<const NearEdge> near;
};

/// The near-set edge of a new vertex through which it is reached most cheaply, and that
/// cost-to-come g(u) + c(u, v): the first of equal ones; {nullptr, infinity} when no near vertex
/// has a finite g. (RRT*'s choose-parent and RRT#'s lmc update.)
struct BestParent {
  const NearEdge* edge = nullptr;
  double cost = kInfinity;
};
[[nodiscard]] inline BestParent bestParent(const NewVertex& nv, const ConnectivityGraph& graph) {
  BestParent best;
  for (const NearEdge& e : nv.near) {
    const double c = graph.g(e.vertex) + e.cost;
    if (c < best.cost) best = {&e, c};
  }
  return best;
}

/// The planner's state as growth and processing modules see it: the graph, the nearest-neighbour
/// structure and the collision checker to change, and the same read-only view the sampler gets
/// (space, objective, goal, start, goal vertices, c_best, eta, the heuristic). The planner owns
/// everything referenced here.
struct GraphContext {
  ConnectivityGraph& graph;
  NearestNeighbors& nearest;
  CollisionChecker& collision;
  PlannerView view;
};

}  // namespace lesplan
