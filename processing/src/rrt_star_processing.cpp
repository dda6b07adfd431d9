#include "lesplan/processing/rrt_star_processing.h"

namespace lesplan {

void RrtStarProcessing::chooseParent(const NewVertex& nv, ConnectivityGraph& graph) {
  const BestParent best = bestParent(nv, graph);
  if (best.edge == nullptr) return;
  graph.setParent(nv.id, best.edge->vertex, best.edge->cost);
  graph.setG(nv.id, best.cost);
  graph.setLmc(nv.id, best.cost);
}

void RrtStarProcessing::rewireNeighbours(const NewVertex& nv, ConnectivityGraph& graph) {
  const double gv = graph.g(nv.id);
  if (gv == kInfinity) return;
  for (const NearEdge& e : nv.near) {
    if (e.vertex == graph.parent(nv.id)) continue;
    const double candidate = gv + e.cost;
    if (candidate < graph.g(e.vertex)) {
      graph.setParent(e.vertex, nv.id, e.cost);
      propagateCost(e.vertex, candidate, graph);
    }
  }
}

void RrtStarProcessing::propagateCost(VertexId root, double g, ConnectivityGraph& graph) {
  graph.setG(root, g);
  graph.setLmc(root, g);
  stack_.clear();
  stack_.push_back(root);
  while (!stack_.empty()) {
    const VertexId u = stack_.back();
    stack_.pop_back();
    const double gu = graph.g(u);
    graph.forEachChild(u, [&](VertexId c) {
      const double gc = gu + graph.parentEdgeCost(c);
      graph.setG(c, gc);
      graph.setLmc(c, gc);
      ++propagated_;
      stack_.push_back(c);
    });
  }
}

void RrtStarProcessing::doProcess(std::span<const NewVertex> added, GraphContext& context) {
  for (const NewVertex& nv : added) {
    chooseParent(nv, context.graph);
    rewireNeighbours(nv, context.graph);
  }
}

void RrtStarProcessing::doCounters(CounterList& out) const {
  out.emplace_back("rrt_star_propagated_vertices", propagated_);
}

}  // namespace lesplan
