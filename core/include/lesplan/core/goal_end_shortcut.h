#pragma once
/// @file goal_end_shortcut.h
/// Moving a solution's end within a goal region: the path's own waypoints seed goal states that
/// lower its cost (the exploitation of LES, applied to where the path ends).

#include <vector>

#include "lesplan/core/goal.h"
#include "lesplan/core/refinement.h"

namespace lesplan {

/// Seeds per path edge of shortenGoalEnd: its start and the points at k / kGoalEndSeedsPerEdge.
inline constexpr int kGoalEndSeedsPerEdge = 4;

/// Shortens the end of `path` (a solution: at least 2 states, the last in X_goal) within the
/// goal: from seeds along the path (each edge's start and kGoalEndSeedsPerEdge - 1 points inside
/// it, pieces of a valid edge) goal states g = goal.sampleNear(seed) are drawn, and of those that
/// lie in the space, are reached from their seed by a valid motion (context.collision.
/// isValidMotion, which checks g too) and make the cost to the seed along the path plus
/// c(seed, g) lower than the path's cost by more than kRefinementMargin of it, the lowest
/// replaces the path after its seed. Motions are checked only for candidates below the best so
/// far. Point goals leave the path as it is, drawing nothing; so do goals without a local search
/// (sampleNear false). Stops at the deadline. Returns whether the path changed; its end is then a
/// new goal state.
bool shortenGoalEnd(std::vector<State>& path, const Goal& goal, const RefinementContext& context,
                    Rng& rng, const Deadline& deadline);

}  // namespace lesplan
