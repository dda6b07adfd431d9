#include "lesplan/core/path_insertion.h"

#include <algorithm>
#include <cmath>

namespace lesplan {

void PathInsertion::appendPieces(const Node& from, const Node& to, const GraphContext& context) {
  const ConnectivityGraph& graph = context.graph;
  const bool reused = from.vertex.valid() && to.vertex.valid();
  if (reused && (graph.parent(to.vertex) == from.vertex || graph.parent(from.vertex) == to.vertex))
    return;  // a tree edge of the graph already
  const double length = (to.state - from.state).norm();
  const double byLength = std::ceil(length / context.view.eta * (1.0 - 1e-12));
  const int pieces = std::max(reused ? 2 : 1, static_cast<int>(std::min(byLength, 1e6)));
  for (int k = 1; k < pieces; ++k) {
    const double t = static_cast<double>(k) / pieces;
    route_.push_back({kNoVertex, from.state + t * (to.state - from.state)});
  }
}

void PathInsertion::planRoute(std::span<const State> path, std::span<const VertexId> known,
                              const GraphContext& context, bool newEnd) {
  route_.clear();
  std::size_t next = 0;  // the first vertex of `known` not matched yet
  for (const State& x : path) {
    Node node{kNoVertex, x};
    for (std::size_t m = next; m < known.size(); ++m) {
      if (context.graph.state(known[m]) == x) {
        node.vertex = known[m];
        next = m + 1;
        break;
      }
    }
    if (!route_.empty()) {
      const Node from = route_.back();
      appendPieces(from, node, context);
    }
    route_.push_back(std::move(node));
  }
  if (route_.empty() || route_.front().vertex != known.front() ||
      (route_.back().vertex != known.back() && !(newEnd && !route_.back().vertex.valid()))) {
    throw Error("internal error: a refined path must join the refined path's endpoints");
  }
}

bool PathInsertion::routeIsValid(GraphContext& context) const {
  for (std::size_t i = 1; i < route_.size(); ++i) {
    const Node& a = route_[i - 1];
    const Node& b = route_[i];
    if (a.vertex.valid() && b.vertex.valid()) continue;  // a tree edge
    // isValidMotion checks its second state: every new state is the second of its incoming edge.
    if (!context.collision.isValidMotion(a.state, b.state)) return false;
  }
  return true;
}

void PathInsertion::addToGraph(GraphContext& context) {
  ConnectivityGraph& graph = context.graph;
  const Objective& objective = context.view.objective;
  std::vector<std::size_t> newNodes;
  for (std::size_t i = 1; i < route_.size(); ++i) {
    if (route_[i].vertex.valid()) continue;
    const VertexId from = route_[i - 1].vertex;
    const VertexId v = graph.addVertex(route_[i].state);
    context.nearest.add(v);
    route_[i].vertex = v;
    graph.reserveDegree(v, 2);
    std::vector<NearEdge> edges;
    const double cost = objective.edgeCost(graph.state(from), graph.state(v));
    graph.addEdge(from, v, cost);
    edges.push_back({from, cost});
    if (const VertexId to = i + 1 < route_.size() ? route_[i + 1].vertex : kNoVertex; to.valid()) {
      const double c = objective.edgeCost(graph.state(v), graph.state(to));
      graph.addEdge(v, to, c);
      edges.push_back({to, c});
    }
    edges_.push_back(std::move(edges));
    newNodes.push_back(i);
  }
  for (std::size_t n = 0; n < newNodes.size(); ++n) {
    const std::size_t i = newNodes[n];
    added_.push_back({route_[i].vertex, route_[i - 1].vertex, edges_[n]});
  }
}

std::span<const NewVertex> PathInsertion::insert(std::span<const State> path,
                                                 std::span<const VertexId> known,
                                                 GraphContext& context, bool newEnd) {
  added_.clear();
  edges_.clear();
  rejected_ = false;
  if (known.empty()) return {};
  planRoute(path, known, context, newEnd);
  if (!routeIsValid(context)) {
    rejected_ = true;
    return {};
  }
  addToGraph(context);
  return added_;
}

}  // namespace lesplan
