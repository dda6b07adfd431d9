#include "lesplan/processing/rrt_processing.h"

namespace lesplan {

void RrtProcessing::doProcess(std::span<const NewVertex> added, GraphContext& context) {
  ConnectivityGraph& graph = context.graph;
  for (const NewVertex& nv : added) {
    // near[0] is always the edge to `from`.
    const double g = graph.g(nv.from) + nv.near.front().cost;
    graph.setParent(nv.id, nv.from, nv.near.front().cost);
    graph.setG(nv.id, g);
    graph.setLmc(nv.id, g);
  }
}

}  // namespace lesplan
