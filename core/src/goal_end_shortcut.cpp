#include "lesplan/core/goal_end_shortcut.h"

namespace lesplan {

bool shortenGoalEnd(std::vector<State>& path, const Goal& goal, const RefinementContext& context,
                    Rng& rng, const Deadline& deadline) {
  if (path.size() < 2 || goal.isPointGoal()) return false;
  const double cost = pathCost(context.objective, path);
  double best = cost - kRefinementMargin * cost;
  // The best way found so far: leave the path at fraction bestT of edge bestEdge, then to bestGoal.
  std::size_t bestEdge = path.size();
  double bestT = 0.0;
  State seed(path.front().size()), g(path.front().size()), bestGoal;
  double prefix = 0.0;  // cost(q_0 .. q_i)
  for (std::size_t i = 0; i + 1 < path.size() && !deadline.expired(); ++i) {
    const double edge = context.objective.edgeCost(path[i], path[i + 1]);
    for (int k = 0; k < kGoalEndSeedsPerEdge; ++k) {
      const double t = static_cast<double>(k) / kGoalEndSeedsPerEdge;
      seed = path[i] + t * (path[i + 1] - path[i]);
      // The way to the seed: along the edge (the objective's cost of its piece).
      const double toSeed = k == 0 ? prefix : prefix + context.objective.edgeCost(path[i], seed);
      if (!(toSeed < best) || !goal.sampleNear(seed, rng, g)) continue;
      const double through = toSeed + context.objective.edgeCost(seed, g);
      if (!(through < best) || !context.space.contains(g)) continue;
      if (!context.collision.isValidMotion(seed, g)) continue;
      best = through;
      bestEdge = i;
      bestT = t;
      bestGoal = g;
    }
    prefix += edge;
  }
  if (bestEdge == path.size()) return false;
  const State leave = path[bestEdge] + bestT * (path[bestEdge + 1] - path[bestEdge]);
  path.resize(bestEdge + 1);
  if (bestT > 0) path.push_back(leave);
  path.push_back(std::move(bestGoal));
  return true;
}

}  // namespace lesplan
