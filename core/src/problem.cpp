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

std::vector<std::string> Environment::coordinateNames() const {
  std::vector<std::string> names;
  if (geometry) names = geometry->coordinateNames();
  const int d = problem.space.dimension();
  if (static_cast<int>(names.size()) != d) {
    names.clear();
    for (int i = 0; i < d; ++i) names.push_back("x" + std::to_string(i));
  }
  return names;
}

}  // namespace lesplan
