#include "lesplan/core/refinement.h"

#include <cmath>
#include <string>

namespace lesplan {
namespace {

using Clock = std::chrono::steady_clock;

void checkInput(std::span<const State> path, const RefinementContext& context) {
  if (path.size() < 2) {
    throw Error("refinement: a path needs at least 2 states, got " + std::to_string(path.size()));
  }
  const int d = context.objective.dimension();
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i].size() != d) {
      throw Error("refinement: state " + std::to_string(i) + " has dimension " +
                  std::to_string(path[i].size()) + ", the objective " + std::to_string(d));
    }
    context.space.requireContains(path[i], "refinement: state " + std::to_string(i));
  }
}

void checkOutput(std::span<const State> in, const std::vector<State>& out) {
  if (out.size() < 2) throw Error("refinement: the module returned fewer than 2 states");
  if (out.front() != in.front() || out.back() != in.back()) {
    throw Error("refinement: the module moved an endpoint of the path");
  }
  for (const State& x : out) {
    if (x.size() != in.front().size()) throw Error("refinement: the module changed a dimension");
  }
}

}  // namespace

double pathCost(const Objective& objective, std::span<const State> path) {
  double cost = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) cost += objective.edgeCost(path[i - 1], path[i]);
  return cost;
}

RefinedPath Refinement::refine(std::span<const State> path, const RefinementContext& context,
                               Rng& rng, const Deadline& deadline) {
  checkInput(path, context);
  RefinedPath out;
  out.inputCost = pathCost(context.objective, path);
  out.states.assign(path.begin(), path.end());
  doRefine(out.states, context, rng, deadline);
  out.deadlineReached = deadline.expired();
  checkOutput(path, out.states);
  out.cost = pathCost(context.objective, out.states);
  if (!(out.cost <= out.inputCost)) {  // rounding (or NaN): never return a costlier path
    out.states.assign(path.begin(), path.end());
    out.cost = out.inputCost;
  }
  return out;
}

}  // namespace lesplan
