#pragma once
/// @file planner_view.h
/// The read-only view of the planner's state that samplers receive.

#include <vector>

#include "lesplan/core/connectivity_graph.h"
#include "lesplan/core/goal.h"
#include "lesplan/core/objective.h"
#include "lesplan/core/state_space.h"

namespace lesplan {

/// A goal vertex and its lmc: the best solution as the graph stands.
struct BestGoal {
  VertexId vertex;
  double cost = kInfinity;
};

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
  /// The vertices that satisfy the goal, in the order they were added (live: growth and
  /// processing see the ones added in the current iteration).
  const std::vector<VertexId>& goalVertices;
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
  /// The goal vertex of least lmc as the graph stands now (processing modules read it while they
  /// change the graph; bestGoal and bestCost are the planner's, as of the last iteration). The
  /// first of equal ones; {kNoVertex, infinity} without a goal vertex.
  [[nodiscard]] BestGoal currentBestGoal() const {
    BestGoal best;
    for (VertexId g : goalVertices) {
      const double c = graph.lmc(g);
      if (c < best.cost) best = {g, c};
    }
    return best;
  }
};

}  // namespace lesplan
