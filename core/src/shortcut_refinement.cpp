#include "lesplan/core/shortcut_refinement.h"

#include <utility>

namespace lesplan {

const ParamSet<ShortcutOptions>& ShortcutOptions::paramSet() {
  static const ParamSet<ShortcutOptions> set =
      ParamSet<ShortcutOptions>("refinement 'shortcut'")
          .add("attempts", &ShortcutOptions::attempts, ParamRange::atLeast(0),
               "random waypoint pairs tried (each costs at most one motion check)");
  return set;
}

ShortcutRefinement::ShortcutRefinement(ShortcutOptions options)
    : options_(ShortcutOptions::paramSet().validated(options)) {}

void ShortcutRefinement::doRefine(std::vector<State>& path, const RefinementContext& context,
                                  Rng& rng, const Deadline& deadline) {
  const Objective& objective = context.objective;
  const double margin = kRefinementMargin * pathCost(objective, path);
  for (std::int64_t attempt = 0; attempt < options_.attempts; ++attempt) {
    if (path.size() < 3 || deadline.expired()) return;
    std::size_t i = rng.uniformIndex(path.size());
    std::size_t j = rng.uniformIndex(path.size());
    if (i > j) std::swap(i, j);
    if (j < i + 2) continue;
    const double direct = objective.edgeCost(path[i], path[j]);
    double along = 0.0;
    for (std::size_t k = i; k < j; ++k) along += objective.edgeCost(path[k], path[k + 1]);
    if (!(direct < along - margin)) continue;
    if (!context.collision.isValidMotion(path[i], path[j])) continue;
    path.erase(path.begin() + static_cast<std::ptrdiff_t>(i + 1),
               path.begin() + static_cast<std::ptrdiff_t>(j));
  }
}

}  // namespace lesplan
