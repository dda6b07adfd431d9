#pragma once
/// @file reference_cost_search.h
/// `lesplan reference-cost`: an upper bound of a problem's optimal cost, tight enough to judge
/// planners by (the reference costs of environments/). Many planner runs from different seeds,
/// samplers and near-set rules; each run's best path is relaxed to convergence under the exact
/// edge cost (about 50 edges); the cheapest few are then refined with more waypoints until the
/// cost stops falling, and the cheapest of those is kept.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "lesplan/lesplan.h"

namespace lesplan::bench {

/// The near-set rules the search runs, by name: "radius", "k" (k-nearest, RRG's constant),
/// "k-ompl" (k-nearest, OMPL's constant), "complete". Returns the growth parameters of `extend`;
/// throws Error listing the names for an unknown one.
[[nodiscard]] Params nearRuleParams(const std::string& rule);

struct ReferenceSearchOptions {
  std::vector<std::string> samplers{"les", "informed"};
  std::vector<std::string> rules{"radius", "k"};  ///< nearRuleParams() names
  std::vector<std::uint64_t> seeds{1, 2, 3, 4};
  /// Per-run budget. An iteration budget (with refinement "none") makes the search reproducible
  /// bit for bit; a time budget (seconds > 0) is used when iterations is 0.
  std::uint64_t iterations = 20000;
  double seconds = 0.0;
  /// The planners' own refinement during the runs (a makeRefinement() name; "none": none).
  std::string refinement = "none";
  /// Polishing stops when a doubling of the waypoints lowers the cost by less than this fraction
  /// of it, or when the path would exceed maxWaypoints.
  double tolerance = 1e-7;
  int maxWaypoints = 3200;
  /// The number of runs (cheapest after the first relaxation) whose paths are refined further.
  int finalists = 3;
};

/// One planner run of the search.
struct ReferenceRun {
  std::string sampler, rule;
  std::uint64_t seed = 0;
  double plannerCost = kInfinity;   ///< the run's best cost (kInfinity: no solution)
  double relaxedCost = kInfinity;   ///< after relaxPath()
  double polishedCost = kInfinity;  ///< after polishPath() (finalists only)
  std::size_t waypoints = 0;        ///< of the polished path (finalists only)
};

struct ReferenceSearchResult {
  std::vector<ReferenceRun> runs;  ///< in the order run: samplers x rules x seeds
  std::vector<State> bestPath;     ///< the cheapest polished path (empty: no run solved)
  double bestCost = kInfinity;
  std::size_t bestRun = 0;  ///< index into runs
};

/// Relaxes `path` (a valid path of the environment's problem, edges split to 1/50 of its length)
/// under the exact edge cost until a sweep lowers the cost by less than 1e-9 of it
/// (RelaxRefinement with `project`: every waypoint stays within the bounds, every new edge is
/// motion-checked). Deterministic; returns the path's cost. Reference: projected gradient descent
/// on the waypoints as in CHOMP (Zucker et al., IJRR 2013), on the exact integral cost.
double relaxPath(const Environment& environment, CollisionChecker& collision,
                 std::vector<State>& path);

/// relaxPath(), then repeatedly: split every edge longer than half the mean edge length into
/// pieces no longer than that (about doubling the waypoints) and relax again, until a round lowers
/// the cost by less than `tolerance` x the cost, raises it, or would start with more than
/// `maxWaypoints` states by the estimate 2n - 1. Deterministic; returns the path's cost.
double polishPath(const Environment& environment, CollisionChecker& collision,
                  std::vector<State>& path, double tolerance, int maxWaypoints);

/// Runs every (sampler, rule, seed) of `options` with RRT#, extend growth, the default goal bias
/// and the environment's range, relaxes each best path (relaxPath), polishes the `finalists`
/// cheapest (polishPath), and returns the runs and the cheapest polished path. `progress`
/// (optional) is called after each run and after each finalist's polishing. Throws Error for bad
/// options (no seeds, unknown names, no budget).
[[nodiscard]] ReferenceSearchResult searchReferenceCost(
    const Registries& registries, const Environment& environment,
    const ReferenceSearchOptions& options,
    const std::function<void(const ReferenceRun&)>& progress = {});

}  // namespace lesplan::bench
