#include "lesplan/core/extend_growth.h"

#include <cmath>
#include <numbers>

namespace lesplan {

const ParamSet<ExtendOptions>& ExtendOptions::paramSet() {
  static const ParamSet<ExtendOptions> set =
      ParamSet<ExtendOptions>("growth 'extend'")
          .add("near", &ExtendOptions::rule,
               {{"radius", NearRule::kRadius},
                {"k", NearRule::kKNearest},
                {"complete", NearRule::kComplete}},
               "near-set rule: 'radius' (min(eta, r(n))), 'k' (k-nearest, k(n)) or 'complete' "
               "(every vertex: O(n) edges per vertex, for small graphs)")
          .add("k_constant", &ExtendOptions::kConstant,
               {{"rrg", KConstant::kRrg}, {"ompl", KConstant::kOmpl}},
               "constant of the k rule: 'rrg' (2^(d+1) e (1 + 1/d), Karaman & Frazzoli 2011) or "
               "'ompl' (e (1 + 1/d), earlier OMPL releases' RRTstar; OMPL 1.5.2's RRT*, "
               "Informed RRT* and RRT# use 2^(d+1) e (1 + 1/d), the 'rrg' constant)")
          .add("rewire_factor", &ExtendOptions::rewireFactor, ParamRange::greaterThan(0.0),
               "OMPL's rewire factor scaling r_rrt and k_rrt")
          .add("goal_connection", &ExtendOptions::goalConnection,
               "add the goal state once a new vertex is within eta of it")
          .add("connect", &ExtendOptions::connect,
               "repeat the eta step towards the sample until blocked or reached (RRT-Connect's "
               "CONNECT), each vertex with its near set");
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
  const double scale = options_.kConstant == KConstant::kRrg ? std::pow(2.0, dd + 1.0) : 1.0;
  const double kRrt = options_.rewireFactor * scale * std::numbers::e * (1.0 + 1.0 / dd);
  const double nn = static_cast<double>(std::max<std::size_t>(n, 2));
  return static_cast<std::size_t>(std::ceil(kRrt * std::log(nn)));
}

bool steerTowards(ConstStateRef from, ConstStateRef to, double eta, State& out) {
  const double dist = (to - from).norm();
  if (dist < 1e-12) return false;
  if (dist > eta) {
    out = from + (eta / dist) * (to - from);
  } else {
    out = to;
  }
  return true;
}

VertexId ExtendGrowth::addVertexWithNearSet(ConstStateRef x, VertexId from, GraphContext& context,
                                            NewVertexBatch& batch) {
  ConnectivityGraph& graph = context.graph;
  const std::size_t n = graph.numVertices() + 1;
  const int d = context.view.space.dimension();
  if (options_.rule == NearRule::kRadius) {
    const double r = std::min(context.view.eta, nearRadius(n, d, context.view.space.measure()));
    context.nearest.withinRadius(x, r, nearIds_);
  } else if (options_.rule == NearRule::kKNearest) {
    context.nearest.nearestK(x, nearCount(n, d), nearIds_);
  } else {
    nearIds_.clear();
    for (std::uint32_t u = 0; u + 1 < n; ++u) nearIds_.emplace_back(u);
  }
  // Each near vertex's state and adjacency are far apart in memory: its state and its adjacency's
  // bookkeeping are fetched two motion checks ahead of their use, the slot of its edge one ahead.
  const std::size_t count = nearIds_.size();
  for (std::size_t i = 0; i < std::min<std::size_t>(count, 2); ++i) {
    graph.prefetchVertex(nearIds_[i]);
  }
  const VertexId v = graph.addVertex(x);
  context.nearest.add(v);
  const auto xs = graph.state(v);  // x may alias storage that addVertex moved: use the copy
  graph.reserveDegree(v, nearIds_.size() + 1);
  batch.beginVertex(v, from);
  const double fromCost = context.view.objective.edgeCost(graph.state(from), xs);
  graph.addEdge(from, v, fromCost);
  batch.addEdge(from, fromCost);
  if (count > 0) graph.prefetchNextEdge(nearIds_.front());
  for (std::size_t i = 0; i < count; ++i) {
    const VertexId u = nearIds_[i];
    if (i + 2 < count) graph.prefetchVertex(nearIds_[i + 2]);
    if (i + 1 < count) graph.prefetchNextEdge(nearIds_[i + 1]);
    if (u == from) continue;
    const auto us = graph.state(u);
    if (!context.collision.isValidMotion(xs, us)) continue;
    const double cost = context.view.objective.edgeCost(us, xs);
    graph.addEdge(u, v, cost);
    batch.addEdge(u, cost);
  }
  return v;
}

ExtendGrowth::Step ExtendGrowth::step(VertexId from, ConstStateRef target, GraphContext& context,
                                      NewVertexBatch& batch) {
  if (steered_.size() != target.size()) steered_.resize(target.size());
  const auto x = context.graph.state(from);
  if (!steerTowards(x, target, context.view.eta, steered_)) return {};
  if (!context.collision.isValid(steered_)) return {};
  if (!context.collision.isValidMotion(x, steered_)) return {};
  const bool reached = steered_ == target;
  return {addVertexWithNearSet(steered_, from, context, batch), reached};
}

bool ExtendGrowth::tryGoalConnection(VertexId v, GraphContext& context) {
  const Goal& goal = context.view.goal;
  const auto x = context.graph.state(v);
  if (!goal.isPointGoal() || !context.view.goalVertices.empty() || goal.isSatisfied(x)) {
    return false;
  }
  const State& target = goal.representative();
  if ((target - x).norm() <= context.view.eta && context.collision.isValid(target) &&
      context.collision.isValidMotion(x, target)) {
    addVertexWithNearSet(target, v, context, batch_);
    return true;
  }
  return false;
}

std::span<const NewVertex> ExtendGrowth::doExtend(ConstStateRef sample, GraphContext& context,
                                                  Rng&) {
  const VertexId nearest = context.nearest.nearest(sample);
  if (!nearest.valid()) return {};
  batch_.clear();
  bool goalAdded = !options_.goalConnection;
  for (VertexId from = nearest;;) {
    const Step s = step(from, sample, context, batch_);
    if (!s.vertex.valid()) break;
    if (!goalAdded) goalAdded = tryGoalConnection(s.vertex, context);
    if (!options_.connect || s.reached) break;
    from = s.vertex;
  }
  return batch_.finish();
}

}  // namespace lesplan
