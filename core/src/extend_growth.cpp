#include "lesplan/core/extend_growth.h"

#include <cmath>
#include <numbers>

namespace lesplan {

ExtendGrowth::ExtendGrowth(ExtendOptions options) : options_(options) {
  if (!(options.rewireFactor > 0.0) || !std::isfinite(options.rewireFactor)) {
    throw Error("extend: rewire_factor must be positive and finite");
  }
}

double ExtendGrowth::nearRadius(std::size_t n, int d, double mu) const {
  const double dd = static_cast<double>(d);
  const double zeta = std::pow(std::numbers::pi, dd / 2.0) / std::tgamma(dd / 2.0 + 1.0);
  const double rRrt = options_.rewireFactor * std::pow(2.0 * (1.0 + 1.0 / dd) * mu / zeta, 1.0 / dd);
  const double nn = static_cast<double>(std::max<std::size_t>(n, 2));
  return rRrt * std::pow(std::log(nn) / nn, 1.0 / dd);
}

std::size_t ExtendGrowth::nearCount(std::size_t n, int d) const {
  const double dd = static_cast<double>(d);
  const double kRrt = options_.rewireFactor * std::pow(2.0, dd + 1.0) * std::numbers::e * (1.0 + 1.0 / dd);
  const double nn = static_cast<double>(std::max<std::size_t>(n, 2));
  return static_cast<std::size_t>(std::ceil(kRrt * std::log(nn)));
}

bool ExtendGrowth::addVertexWithNearSet(ConstStateRef x, VertexId from,
                                        std::vector<NearEdge>& edges, GraphContext& context) {
  ConnectivityGraph& graph = context.graph;
  const std::size_t n = graph.numVertices() + 1;
  const int d = context.space.dimension();
  if (options_.rule == NearRule::kRadius) {
    const double r = std::min(context.eta, nearRadius(n, d, context.space.measure()));
    context.nearest.withinRadius(x, r, nearIds_);
  } else {
    context.nearest.nearestK(x, nearCount(n, d), nearIds_);
  }
  const VertexId v = graph.addVertex(x);
  context.nearest.add(v);
  const auto xs = graph.state(v);  // x may alias storage that addVertex moved: use the copy
  graph.reserveDegree(v, nearIds_.size() + 1);
  edges.clear();
  const double fromCost = context.objective.edgeCost(graph.state(from), xs);
  graph.addEdge(from, v, fromCost);
  edges.push_back({from, fromCost});
  for (VertexId u : nearIds_) {
    if (u == from) continue;
    const auto us = graph.state(u);
    if (!context.collision.isValidMotion(xs, us)) continue;
    const double cost = context.objective.edgeCost(us, xs);
    graph.addEdge(u, v, cost);
    edges.push_back({u, cost});
  }
  return true;
}

std::span<const NewVertex> ExtendGrowth::doExtend(ConstStateRef sample, GraphContext& context,
                                                  Rng&) {
  ConnectivityGraph& graph = context.graph;
  const VertexId nearest = context.nearest.nearest(sample);
  if (!nearest.valid()) return {};
  if (steered_.size() != sample.size()) steered_.resize(sample.size());
  const auto from = graph.state(nearest);
  const double dist = (sample - from).norm();
  if (dist < 1e-12) return {};
  if (dist > context.eta) {
    steered_ = from + (context.eta / dist) * (sample - from);
  } else {
    steered_ = sample;
  }
  if (!context.collision.isValid(steered_)) return {};
  if (!context.collision.isValidMotion(from, steered_)) return {};

  std::size_t count = 0;
  addVertexWithNearSet(steered_, nearest, edges_[0], context);
  const VertexId v = VertexId(static_cast<std::uint32_t>(graph.numVertices() - 1));
  added_[count++] = NewVertex{v, nearest, edges_[0]};

  const Goal& goal = context.goal;
  if (options_.goalConnection && goal.isPointGoal() && context.goalVertices.empty() &&
      !goal.isSatisfied(steered_)) {
    const State& target = goal.representative();
    if ((target - steered_).norm() <= context.eta && context.collision.isValid(target) &&
        context.collision.isValidMotion(steered_, target)) {
      addVertexWithNearSet(target, v, edges_[1], context);
      const VertexId gv = VertexId(static_cast<std::uint32_t>(graph.numVertices() - 1));
      added_[count++] = NewVertex{gv, v, edges_[1]};
    }
  }
  return {added_, count};
}

}  // namespace lesplan
