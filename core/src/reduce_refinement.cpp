#include "lesplan/core/reduce_refinement.h"

namespace lesplan {

const ParamSet<ReduceOptions>& ReduceOptions::paramSet() {
  static const ParamSet<ReduceOptions> set =
      ParamSet<ReduceOptions>("refinement 'reduce'")
          .add("max_passes", &ReduceOptions::maxPasses, ParamRange::atLeast(1),
               "upper bound on the passes over the path (they stop when one changes nothing)");
  return set;
}

ReduceRefinement::ReduceRefinement(ReduceOptions options)
    : options_(ReduceOptions::paramSet().validated(options)) {}

bool ReduceRefinement::pass(std::vector<State>& path, const RefinementContext& context,
                            double margin, const Deadline& deadline) const {
  const Objective& objective = context.objective;
  bool changed = false;
  std::size_t i = 1;
  while (i + 1 < path.size() && !deadline.expired()) {
    const double direct = objective.edgeCost(path[i - 1], path[i + 1]);
    const double through =
        objective.edgeCost(path[i - 1], path[i]) + objective.edgeCost(path[i], path[i + 1]);
    if (direct < through - margin && context.collision.isValidMotion(path[i - 1], path[i + 1])) {
      path.erase(path.begin() + static_cast<std::ptrdiff_t>(i));
      changed = true;  // the new waypoint i is tried against the same predecessor
    } else {
      ++i;
    }
  }
  return changed;
}

void ReduceRefinement::doRefine(std::vector<State>& path, const RefinementContext& context, Rng&,
                                const Deadline& deadline) {
  const double margin = kRefinementMargin * pathCost(context.objective, path);
  for (std::int64_t p = 0; p < options_.maxPasses; ++p) {
    if (!pass(path, context, margin, deadline)) return;
  }
}

}  // namespace lesplan
