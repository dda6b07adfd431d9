#include "lesplan/testing/hand_made_tree.h"

namespace lesplan::testing {

HandMadeTree::HandMadeTree(RealVectorSpace s, std::unique_ptr<Objective> obj, State start,
                           State goal)
    : space(std::move(s)),
      objective(std::move(obj)),
      goalSet(std::move(goal), 0.0),
      graph(space.dimension()),
      startState(std::move(start)) {
  graph.addVertex(startState);
  graph.setG(VertexId(0), 0.0);
  graph.setLmc(VertexId(0), 0.0);
}

VertexId HandMadeTree::add(const State& x, VertexId parent) {
  const VertexId v = graph.addVertex(x);
  const double c = objective->edgeCost(graph.state(parent), x);
  graph.addEdge(parent, v, c);
  graph.setParent(v, parent, c);
  graph.setG(v, graph.g(parent) + c);
  graph.setLmc(v, graph.g(v));
  return v;
}

PlannerView HandMadeTree::view() const {
  return PlannerView{space,       *objective, goalSet,  graph, startState,
                     VertexId(0), goals,      bestGoal, best,  eta};
}

}  // namespace lesplan::testing
