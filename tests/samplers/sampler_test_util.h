#pragma once
// Hand-made planner states for the sampler tests: a graph you build vertex by vertex, viewed
// through a PlannerView exactly as a planner would show it.
#include <memory>
#include <vector>

#include "lesplan/core/connectivity_graph.h"
#include "lesplan/core/goal.h"
#include "lesplan/core/objective.h"
#include "lesplan/core/planner_view.h"
#include "lesplan/core/state_space.h"

namespace lesplan::testing {

/// A tree on a box with a point goal. add(x, parent) adds a vertex with the edge to its parent
/// (cost from the objective) and g = g(parent) + c.
struct HandMadeTree {
  HandMadeTree(RealVectorSpace s, std::unique_ptr<Objective> obj, State start, State goal)
      : space(std::move(s)),
        objective(std::move(obj)),
        goalSet(std::move(goal), 0.0),
        graph(space.dimension()),
        startState(std::move(start)) {
    graph.addVertex(startState);
    graph.setG(VertexId(0), 0.0);
    graph.setLmc(VertexId(0), 0.0);
  }
  VertexId add(const State& x, VertexId parent) {
    const VertexId v = graph.addVertex(x);
    const double c = objective->edgeCost(graph.state(parent), x);
    graph.addEdge(parent, v, c);
    graph.setParent(v, parent, c);
    graph.setG(v, graph.g(parent) + c);
    graph.setLmc(v, graph.g(v));
    return v;
  }
  [[nodiscard]] PlannerView view() const {
    return PlannerView{space,       *objective, goalSet,  graph, startState,
                       VertexId(0), goals,      bestGoal, best,  eta};
  }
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

inline State state2(double x, double y) {
  State s(2);
  s << x, y;
  return s;
}

}  // namespace lesplan::testing
