#pragma once
/// @file graph_context.h
/// What graph-growth and graph-processing modules work on.

#include <algorithm>
#include <span>
#include <vector>

#include "lesplan/core/collision_checker.h"
#include "lesplan/core/connectivity_graph.h"
#include "lesplan/core/goal.h"
#include "lesplan/core/nearest_neighbors.h"
#include "lesplan/core/objective.h"
#include "lesplan/core/state_space.h"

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

/// The planner's mutable state as modules see it. The planner owns everything referenced here.
struct GraphContext {
  ConnectivityGraph& graph;
  NearestNeighbors& nearest;
  CollisionChecker& collision;
  const RealVectorSpace& space;
  const Objective& objective;
  const Goal& goal;
  /// Vertices that satisfy the goal, in the order they were added.
  const std::vector<VertexId>& goalVertices;
  VertexId start;
  double eta;

  /// Admissible cost-to-go of a vertex.
  [[nodiscard]] double heuristic(VertexId v) const {
    return objective.minStateCost() * goal.distance(graph.state(v));
  }
  /// min lmc over the goal vertices (the best solution cost); infinity without one.
  [[nodiscard]] double bestGoalLmc() const {
    double best = kInfinity;
    for (VertexId g : goalVertices) best = std::min(best, graph.lmc(g));
    return best;
  }
};

}  // namespace lesplan
