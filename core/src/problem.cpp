#include "lesplan/core/problem.h"

namespace lesplan {

void Problem::validate() const {
  const int d = space.dimension();
  if (!objective) throw Error("problem has no objective");
  if (!goal) throw Error("problem has no goal");
  if (objective->dimension() != d) {
    throw Error("objective has dimension " + std::to_string(objective->dimension()) +
                " but the state space has " + std::to_string(d));
  }
  if (goal->dimension() != d) {
    throw Error("goal has dimension " + std::to_string(goal->dimension()) +
                " but the state space has " + std::to_string(d));
  }
  space.requireContains(start, "start state");
  if (goal->isPointGoal()) space.requireContains(goal->representative(), "goal state");
  for (const State& g : goal->states()) space.requireContains(g, "goal state");
}

}  // namespace lesplan
