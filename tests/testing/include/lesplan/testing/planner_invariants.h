#pragma once
/// @file planner_invariants.h
/// The invariants of a planner's graph after an iteration, as a debug check: O(V + E) per call,
/// for tests and debug runs (the planning loop never calls it, so it costs the release hot path
/// nothing).

#include <string>
#include <vector>

#include "lesplan/core/planner.h"

namespace lesplan::testing {

/// One line per violation (empty when every invariant holds) of a planner whose processing
/// module is `processing` (borrowed from the planner's modules before it was built):
/// - the parent map is acyclic, every parent chain reaches the start, children lists invert it;
/// - each tree edge is a graph edge whose cost parentEdgeCost caches, and
///   lmc(v) = g(parent(v)) + c(parent(v), v); g = lmc too, except under RRT#;
/// - a vertex without a parent other than the start has lmc = infinity; g(start) = lmc(start) = 0;
/// - every goal vertex satisfies the goal;
/// - the reported best cost is the least lmc over the goal vertices, the sum of the edge costs
///   along the best goal vertex's tree path and the objective's cost of solutionPath();
/// - RRT#: its queue and lmc (RrtSharpProcessing::checkInvariants).
[[nodiscard]] std::vector<std::string> plannerInvariantViolations(const Planner& planner,
                                                                  const Processing& processing);

}  // namespace lesplan::testing
