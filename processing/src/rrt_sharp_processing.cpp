#include "lesplan/processing/rrt_sharp_processing.h"

#include <string>

namespace lesplan {

void RrtSharpProcessing::doSetup(GraphContext& context) {
  Processing::doSetup(context);
  h_.assign(context.graph.numVertices(), 0.0);
  for (std::size_t i = 0; i < h_.size(); ++i) {
    h_[i] = context.view.heuristic(VertexId(static_cast<std::uint32_t>(i)));
  }
}

void RrtSharpProcessing::updateLmcFromNearSet(const NewVertex& nv, ConnectivityGraph& graph) {
  const BestParent best = bestParent(nv, graph);
  if (best.edge == nullptr) return;
  graph.setParent(nv.id, best.edge->vertex, best.edge->cost);
  graph.setLmc(nv.id, best.cost);
}

void RrtSharpProcessing::updateQueue(VertexId v, double bestCost, const ConnectivityGraph& graph) {
  const double lmc = graph.lmc(v);
  const double f = lmc + h_[v.value()];
  if (graph.g(v) != lmc && f < bestCost) {
    queue_.insertOrUpdate(v, Key{f, lmc});
  } else {
    queue_.remove(v);
  }
}

void RrtSharpProcessing::replan(GraphContext& context) {
  ConnectivityGraph& graph = context.graph;
  while (!queue_.empty()) {
    const double bestCost = context.view.currentBestGoal().cost;
    if (!(queue_.topKey() < Key{bestCost, bestCost})) break;
    const VertexId v = queue_.pop();
    ++expansions_;
    const double gv = graph.lmc(v);
    graph.setG(v, gv);
    graph.forEachNeighbor(v, [&](VertexId s, double cost) {
      const double candidate = gv + cost;
      if (candidate < graph.lmc(s)) {
        graph.setLmc(s, candidate);
        graph.setParent(s, v, cost);
        updateQueue(s, bestCost, graph);
      }
    });
  }
}

void RrtSharpProcessing::doProcess(std::span<const NewVertex> added, GraphContext& context) {
  ConnectivityGraph& graph = context.graph;
  for (const NewVertex& nv : added) {
    if (h_.size() <= nv.id.value()) h_.resize(nv.id.value() + 1, 0.0);
    h_[nv.id.value()] = context.view.heuristic(nv.id);
    updateLmcFromNearSet(nv, graph);
  }
  const double bestCost = context.view.currentBestGoal().cost;
  for (const NewVertex& nv : added) updateQueue(nv.id, bestCost, graph);
  replan(context);
}

void RrtSharpProcessing::doCounters(CounterList& out) const {
  out.emplace_back("rrt_sharp_expansions", expansions_);
  out.emplace_back("rrt_sharp_queue_size", static_cast<std::int64_t>(queue_.size()));
}

void RrtSharpProcessing::checkInvariants(const PlannerView& view,
                                         std::vector<std::string>& out) const {
  const ConnectivityGraph& graph = view.graph;
  const double bestCost = view.currentBestGoal().cost;
  const auto fail = [&](std::uint32_t i, const std::string& what) {
    out.push_back("rrt-sharp: vertex " + std::to_string(i) + ": " + what);
  };
  for (std::uint32_t i = 0; i < graph.numVertices(); ++i) {
    const VertexId v(i);
    const double lmc = graph.lmc(v);
    const double f = lmc + (i < h_.size() ? h_[i] : 0.0);
    if (queue_.contains(v)) {
      if (graph.g(v) == lmc) fail(i, "queued but consistent");
      const Key key = queue_.key(v);
      if (key.f != f || key.lmc != lmc) fail(i, "queue key differs from (lmc + h, lmc)");
    } else if (graph.g(v) != lmc && f < bestCost) {
      fail(i, "inconsistent and promising but not queued (g " + std::to_string(graph.g(v)) +
                  ", lmc " + std::to_string(lmc) + ", c_best " + std::to_string(bestCost) + ")");
    }
    if (v == view.start) continue;
    graph.forEachNeighbor(v, [&](VertexId u, double cost) {
      if (graph.g(u) + cost < lmc) {
        fail(i, "lmc " + std::to_string(lmc) + " above g + c through neighbour " +
                    std::to_string(u.value()));
      }
    });
  }
  if (!queue_.empty() && queue_.topKey() < Key{bestCost, bestCost}) {
    out.push_back("rrt-sharp: replan stopped with a queue key below (c_best, c_best)");
  }
}

}  // namespace lesplan
