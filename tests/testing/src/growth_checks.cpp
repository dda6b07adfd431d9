#include "lesplan/testing/growth_checks.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace lesplan::testing {

ContractCheckingGrowth::ContractCheckingGrowth(std::unique_ptr<Growth> inner,
                                               StateOracle isFreeState, MotionOracle isFreeMotion,
                                               bool nearEdgesWithinEta)
    : inner_(std::move(inner)),
      isFreeState_(std::move(isFreeState)),
      isFreeMotion_(std::move(isFreeMotion)),
      nearEdgesWithinEta_(nearEdgesWithinEta) {}

void ContractCheckingGrowth::violation(const std::string& message) {
  if (violations_.size() < 20) {
    violations_.push_back("extend() call " + std::to_string(calls_) + ": " + message);
  }
  ++violationCount_;
}

std::span<const NewVertex> ContractCheckingGrowth::doExtend(ConstStateRef sample,
                                                            GraphContext& context, Rng& rng) {
  const ConnectivityGraph& graph = context.graph;
  const std::size_t verticesBefore = graph.numVertices();
  const std::size_t edgesBefore = graph.numEdges();
  const std::span<const NewVertex> added = inner_->extend(sample, context, rng);
  ++calls_;
  newVertices_ += added.size();
  const double etaBound = context.view.eta * (1.0 + 1e-9);
  if (graph.numVertices() != verticesBefore + added.size()) {
    violation("the graph grew by " + std::to_string(graph.numVertices() - verticesBefore) +
              " vertices, the span lists " + std::to_string(added.size()));
  }
  if (context.nearest.size() != graph.numVertices()) {
    violation("the nearest-neighbour structure holds " + std::to_string(context.nearest.size()) +
              " of " + std::to_string(graph.numVertices()) + " vertices");
  }
  std::size_t listedEdges = 0;
  for (std::size_t i = 0; i < added.size(); ++i) {
    const NewVertex& nv = added[i];
    const std::string name = "new vertex " + std::to_string(nv.id.value());
    if (nv.id.value() != verticesBefore + i) {
      violation(name + " is not the graph's vertex " + std::to_string(verticesBefore + i));
      continue;
    }
    const auto x = graph.state(nv.id);
    if (graph.parent(nv.id).valid()) violation(name + " has a parent");
    if (graph.numChildren(nv.id) != 0) violation(name + " has children");
    if (graph.g(nv.id) != kInfinity) violation(name + " has finite g");
    if (graph.lmc(nv.id) != kInfinity) violation(name + " has finite lmc");
    if (!x.allFinite() || !context.view.space.contains(x))
      violation(name + " is outside the bounds");
    if (!isFreeState_(x)) violation(name + " is in collision");
    if (context.nearest.size() > nv.id.value() &&
        (graph.state(context.nearest.nearest(x)) - x).norm() != 0.0) {
      violation(name + " is not found by the nearest-neighbour structure");
    }
    if (!nv.from.valid() || nv.from.value() >= nv.id.value()) {
      violation(name + " was steered from vertex " + std::to_string(nv.from.value()));
      continue;
    }
    if ((graph.state(nv.from) - x).norm() > etaBound) {
      violation(name + " is farther than eta from the vertex it was steered from");
    }
    bool fromListed = false;
    std::set<std::uint32_t> seen;
    for (const NearEdge& e : nv.near) {
      ++listedEdges;
      ++edgesChecked_;
      const std::string edge =
          "edge " + std::to_string(e.vertex.value()) + "-" + std::to_string(nv.id.value());
      if (!e.vertex.valid() || e.vertex.value() >= graph.numVertices() || e.vertex == nv.id) {
        violation(edge + " has an invalid end");
        continue;
      }
      if (!seen.insert(e.vertex.value()).second) violation(edge + " is listed twice");
      fromListed = fromListed || e.vertex == nv.from;
      const auto cached = graph.edgeCost(nv.id, e.vertex);
      if (!cached || *cached != e.cost) {
        violation(edge + " is not in the graph with the listed cost");
      }
      const auto y = graph.state(e.vertex);
      const double cost = context.view.objective.edgeCost(y, x);
      if (!(std::abs(cost - e.cost) <= 1e-12 * (1.0 + cost))) {
        violation(edge + " caches cost " + std::to_string(e.cost) + ", the objective says " +
                  std::to_string(cost));
      }
      if (nearEdgesWithinEta_ && (y - x).norm() > etaBound) {
        violation(edge + " is longer than eta");
      }
      if (!isFreeMotion_(y, x)) violation(edge + " crosses an obstacle");
    }
    if (!fromListed) violation(name + ": the edge from the vertex it was steered from is missing");
  }
  if (graph.numEdges() != edgesBefore + listedEdges) {
    violation("the graph gained " + std::to_string(graph.numEdges() - edgesBefore) +
              " edges, the span lists " + std::to_string(listedEdges));
  }
  return added;
}

}  // namespace lesplan::testing
