#pragma once
/// @file goal_roots.h
/// The roots of a goal tree, for the bidirectional growth modules (connect, lean-connect).

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "lesplan/core/goal.h"
#include "lesplan/core/rng.h"

namespace lesplan {

/// The cap of the `goal_samples` parameter of connect and lean-connect (its declared range): the
/// roots are drawn before the first iteration, up to 100 draws each (the default is 10).
inline constexpr std::int64_t kMaxGoalSamples = 10000;

/// Goal-tree roots of a region are chosen among this many times `goal_samples` drawn states.
inline constexpr std::int64_t kGoalRootOversampling = 3;

/// Calls `add(x)` with each explicit state of the goal (Goal::states()), or, for a region without
/// explicit states, with states drawn by Goal::sample from `rng`: kGoalRootOversampling x
/// `samples` of them, offered nearest `start` first (Euclidean; the first drawn among equals),
/// so that the first connection tends to reach a goal state near the start, as a planner
/// without goal regions plans to the inverse-kinematics solution nearest it; when fewer than
/// `samples` are taken, further draws are offered as they come, until `samples` calls have
/// returned true or 100 x `samples` states were drawn. `add` returns whether it took the state
/// as a root (false for one outside the bounds, in collision or already a root). `scratch` is
/// resized to the goal's dimension.
template <class Add>
void addGoalRoots(const Goal& goal, ConstStateRef start, std::int64_t samples, Rng& rng,
                  State& scratch, Add&& add) {
  if (!goal.states().empty()) {
    for (const State& s : goal.states()) add(s);
    return;
  }
  scratch.resize(goal.dimension());
  std::vector<State> drawn(static_cast<std::size_t>(kGoalRootOversampling * samples));
  std::vector<std::pair<double, std::size_t>> order;
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    drawn[i].resize(goal.dimension());
    goal.sample(rng, drawn[i]);
    order.emplace_back((drawn[i] - start).squaredNorm(), i);
  }
  std::sort(order.begin(), order.end());
  std::int64_t roots = 0;
  for (const auto& [distance, i] : order) {
    if (roots == samples) return;
    if (add(drawn[i])) ++roots;
  }
  for (auto draws = static_cast<std::int64_t>(drawn.size());
       roots < samples && draws < 100 * samples; ++draws) {
    goal.sample(rng, scratch);
    if (add(scratch)) ++roots;
  }
}

}  // namespace lesplan
