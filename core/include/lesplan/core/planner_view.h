#pragma once
/// @file planner_view.h
/// The read-only view of the planner's state that samplers receive.

#include <span>

#include "lesplan/core/connectivity_graph.h"
#include "lesplan/core/goal.h"
#include "lesplan/core/objective.h"
#include "lesplan/core/state_space.h"

namespace lesplan {

/// Everything a sampler may look at: the space, the objective, the goal, the graph (with g, lmc,
/// parents and children), the start vertex, the goal vertices, the best cost c_best and eta.
/// A sampler may read all of it and change none of it.
struct PlannerView {
  const RealVectorSpace& space;
  const Objective& objective;
  const Goal& goal;
  const ConnectivityGraph& graph;
  const State& startState;
  VertexId start;
  std::span<const VertexId> goalVertices;
  /// The best goal vertex (kNoVertex before the first solution).
  VertexId bestGoal;
  /// c_best: the cost of the best solution, infinity before the first.
  double bestCost;
  /// The range: maximum edge length.
  double eta;

  [[nodiscard]] bool hasSolution() const { return bestCost < kInfinity; }
  /// Admissible cost-to-go h(x) = C_min * distance(x, X_goal).
  [[nodiscard]] double heuristic(ConstStateRef x) const {
    return objective.minStateCost() * goal.distance(x);
  }
  /// h at a vertex.
  [[nodiscard]] double heuristic(VertexId v) const { return heuristic(graph.state(v)); }
  [[nodiscard]] bool isGoalVertex(VertexId v) const {
    for (VertexId g : goalVertices) {
      if (g == v) return true;
    }
    return false;
  }
};

}  // namespace lesplan
