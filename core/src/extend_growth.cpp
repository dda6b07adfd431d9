#include "lesplan/core/extend_growth.h"

#include <cmath>
#include <numbers>

namespace lesplan {

const ParamSet<ExtendOptions>& ExtendOptions::paramSet() {
  static const ParamSet<ExtendOptions> set =
      ParamSet<ExtendOptions>("growth 'extend'")
          .add("near", &ExtendOptions::rule,
               {{"radius", NearRule::kRadius}, {"k", NearRule::kKNearest}},
               "near-set rule: 'radius' (min(eta, r(n))) or 'k' (k-nearest, k(n))")
          .add("rewire_factor", &ExtendOptions::rewireFactor, ParamRange::greaterThan(0.0),
               "OMPL's rewire factor scaling r_rrt and k_rrt")
          .add("goal_connection", &ExtendOptions::goalConnection,
               "add the goal state once a new vertex is within eta of it");
  return set;
}

ExtendGrowth::ExtendGrowth(ExtendOptions options)
    : options_(ExtendOptions::paramSet().validated(options)) {}

double ExtendGrowth::nearRadius(std::size_t n, int d, double mu) const {
  const double dd = static_cast<double>(d);
  const double zeta = std::pow(std::numbers::pi, dd / 2.0) / std::tgamma(dd / 2.0 + 1.0);
  const double rRrt =
      options_.rewireFactor * std::pow(2.0 * (1.0 + 1.0 / dd) * mu / zeta, 1.0 / dd);
  const double nn = static_cast<double>(std::max<std::size_t>(n, 2));
  return rRrt * std::pow(std::log(nn) / nn, 1.0 / dd);
}

std::size_t ExtendGrowth::nearCount(std::size_t n, int d) const {
  const double dd = static_cast<double>(d);
  const double kRrt =
      options_.rewireFactor * std::pow(2.0, dd + 1.0) * std::numbers::e * (1.0 + 1.0 / dd);
  const double nn = static_cast<double>(std::max<std::size_t>(n, 2));
  return static_cast<std::size_t>(std::ceil(kRrt * std::log(nn)));
}

void ExtendGrowth::addVertexWithNearSet(ConstStateRef x, VertexId from,
                                        std::vector<NearEdge>& edges, GraphContext& context) {
  ConnectivityGraph& graph = context.graph;
  const std::size_t n = graph.numVertices() + 1;
  const int d = context.view.space.dimension();
  if (options_.rule == NearRule::kRadius) {
    const double r = std::min(context.view.eta, nearRadius(n, d, context.view.space.measure()));
    context.nearest.withinRadius(x, r, nearIds_);
  } else {
    context.nearest.nearestK(x, nearCount(n, d), nearIds_);
  }
  const VertexId v = graph.addVertex(x);
  context.nearest.add(v);
  const auto xs = graph.state(v);  // x may alias storage that addVertex moved: use the copy
  graph.reserveDegree(v, nearIds_.size() + 1);
  edges.clear();
  const double fromCost = context.view.objective.edgeCost(graph.state(from), xs);
  graph.addEdge(from, v, fromCost);
  edges.push_back({from, fromCost});
  for (VertexId u : nearIds_) {
    if (u == from) continue;
    const auto us = graph.state(u);
    if (!context.collision.isValidMotion(xs, us)) continue;
    const double cost = context.view.objective.edgeCost(us, xs);
    graph.addEdge(u, v, cost);
    edges.push_back({u, cost});
  }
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
  if (dist > context.view.eta) {
    steered_ = from + (context.view.eta / dist) * (sample - from);
  } else {
    steered_ = sample;
  }
  if (!context.collision.isValid(steered_)) return {};
  if (!context.collision.isValidMotion(from, steered_)) return {};

  std::size_t count = 0;
  addVertexWithNearSet(steered_, nearest, edges_[0], context);
  const VertexId v = VertexId(static_cast<std::uint32_t>(graph.numVertices() - 1));
  added_[count++] = NewVertex{v, nearest, edges_[0]};

  const Goal& goal = context.view.goal;
  if (options_.goalConnection && goal.isPointGoal() && context.view.goalVertices.empty() &&
      !goal.isSatisfied(steered_)) {
    const State& target = goal.representative();
    if ((target - steered_).norm() <= context.view.eta && context.collision.isValid(target) &&
        context.collision.isValidMotion(steered_, target)) {
      addVertexWithNearSet(target, v, edges_[1], context);
      const VertexId gv = VertexId(static_cast<std::uint32_t>(graph.numVertices() - 1));
      added_[count++] = NewVertex{gv, v, edges_[1]};
    }
  }
  return {added_, count};
}

}  // namespace lesplan
