#pragma once
/// @file hand_made_tree.h
/// Hand-made planner states for sampler tests: a graph you build vertex by vertex, viewed through
/// a PlannerView exactly as a planner would show it.

#include <memory>
#include <vector>

#include "lesplan/core/connectivity_graph.h"
#include "lesplan/core/goal.h"
#include "lesplan/core/objective.h"
#include "lesplan/core/sampler.h"
#include "lesplan/core/state_space.h"

namespace lesplan::testing {

/// A tree on a box with a point goal. add(x, parent) adds a vertex with the edge to its parent
/// (cost from the objective) and g = lmc = g(parent) + c. The start is vertex 0 with g = lmc = 0.
/// Set goals, bestGoal and best by hand to show a solution.
struct HandMadeTree {
  HandMadeTree(RealVectorSpace s, std::unique_ptr<Objective> obj, State start, State goal);
  VertexId add(const State& x, VertexId parent);
  [[nodiscard]] PlannerView view() const;

  RealVectorSpace space;
  std::unique_ptr<Objective> objective;
  GoalState goalSet;
  ConnectivityGraph graph;
  State startState;
  std::vector<VertexId> goals;
  VertexId bestGoal;
  double best = kInfinity;
  double eta = 0.2;
};

}  // namespace lesplan::testing
