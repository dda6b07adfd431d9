#pragma once
/// @file goal_roots.h
/// The roots of a goal tree, for the bidirectional growth modules (connect, lean-connect).

#include <cstdint>

#include "lesplan/core/goal.h"
#include "lesplan/core/rng.h"

namespace lesplan {

/// The cap of the `goal_samples` parameter of connect and lean-connect (its declared range): the
/// roots are drawn before the first iteration, up to 100 draws each (the default is 10).
inline constexpr std::int64_t kMaxGoalSamples = 10000;

/// Calls `add(x)` with each explicit state of the goal (Goal::states()), or, for a region without
/// explicit states, with states drawn by Goal::sample from `rng` (written into `scratch`, resized
/// to the goal's dimension) until `samples` calls have returned true or 100 x `samples` states
/// were drawn. `add` returns whether it took the state as a root (false for one outside the
/// bounds, in collision or already a root).
template <class Add>
void addGoalRoots(const Goal& goal, std::int64_t samples, Rng& rng, State& scratch, Add&& add) {
  if (!goal.states().empty()) {
    for (const State& s : goal.states()) add(s);
    return;
  }
  scratch.resize(goal.dimension());
  std::int64_t roots = 0;
  for (std::int64_t draws = 0; roots < samples && draws < 100 * samples; ++draws) {
    goal.sample(rng, scratch);
    if (add(scratch)) ++roots;
  }
}

}  // namespace lesplan
