#include "lesplan/core/processing.h"

namespace lesplan {

void Processing::doSetup(GraphContext& context) {
  context.graph.setG(context.view.start, 0.0);
  context.graph.setLmc(context.view.start, 0.0);
}

void Processing::doCheckInvariants(const PlannerView& view, std::vector<std::string>& out) const {
  const ConnectivityGraph& graph = view.graph;
  for (std::uint32_t i = 0; i < graph.numVertices(); ++i) {
    const VertexId v(i);
    if (graph.g(v) != graph.lmc(v)) {
      out.push_back("vertex " + std::to_string(i) + ": g " + std::to_string(graph.g(v)) +
                    " != lmc " + std::to_string(graph.lmc(v)));
    }
  }
}

}  // namespace lesplan
