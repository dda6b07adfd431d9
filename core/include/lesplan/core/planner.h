#pragma once
/// @file planner.h
/// The pipeline: sampler -> growth -> processing, run until a budget.

#include <chrono>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <vector>

#include "lesplan/core/collision_checker.h"
#include "lesplan/core/growth.h"
#include "lesplan/core/nearest_neighbors.h"
#include "lesplan/core/path_insertion.h"
#include "lesplan/core/pipeline_options.h"
#include "lesplan/core/problem.h"
#include "lesplan/core/processing.h"
#include "lesplan/core/refinement.h"
#include "lesplan/core/sampler.h"

namespace lesplan {

/// The modules of one planner; the planner owns them.
struct PlannerModules {
  std::unique_ptr<Sampler> sampler;
  std::unique_ptr<Growth> growth;
  std::unique_ptr<Processing> processing;
  std::unique_ptr<CollisionChecker> collision;
  /// Optional: refines each new best solution (see Planner). Null: no refinement.
  std::unique_ptr<Refinement> refinement;
};

/// The planner's settings: those of PipelineOptions (see there), with eta resolved. The
/// constructor validates them through PipelineOptions::paramSet().
struct PlannerOptions {
  /// The range eta: maximum edge length (> 0).
  double eta = 1.0;
  std::uint64_t seed = PipelineOptions{}.seed;
  NearestIndex nearestIndex = PipelineOptions{}.nearestIndex;
  /// Used with a refinement module only.
  double refineShare = PipelineOptions{}.refineShare;
};

/// When run() stops: whichever budget is reached first, or as soon as the best cost reaches the
/// heuristic lower bound C_min * distance(start, X_goal) (the solution is then optimal).
struct Termination {
  double seconds = kInfinity;
  std::uint64_t iterations = std::numeric_limits<std::uint64_t>::max();
  /// Stop as soon as the best cost is <= this.
  double targetCost = -kInfinity;
};

/// One improvement of the best cost.
struct TracePoint {
  double time;
  std::uint64_t iteration;
  double cost;
};

/// Counters of the refinement module, cumulative since construction (all 0 without one).
struct RefinementStats {
  std::uint64_t calls = 0;         ///< refine() calls
  std::uint64_t improvements = 0;  ///< calls after which the best cost went down
  std::uint64_t skipped = 0;       ///< new best solutions not refined: share used up
  std::uint64_t deadlineHits = 0;  ///< calls that ran into their deadline
  std::uint64_t rejected = 0;      ///< refined paths whose insertion failed a check
  std::uint64_t insertedVertices = 0;
  std::uint64_t motionChecks = 0;  ///< motion checks of refinement and insertion
  /// Refined paths whose end moved within a goal region (shortenGoalEnd).
  std::uint64_t goalEndMoves = 0;
  double seconds = 0.0;      ///< time spent refining and inserting (planning time)
  double improvement = 0.0;  ///< sum of the best-cost decreases refinement made
  /// The last call: the cost refine() returned and the best cost after insertion and processing.
  double lastRefinedCost = kInfinity;
  double lastBestCost = kInfinity;
};

/// Counters of a planner, cumulative since construction.
struct PlannerStats {
  std::uint64_t iterations = 0;
  std::uint64_t vertices = 0;
  std::uint64_t edges = 0;
  std::uint64_t rewirings = 0;
  std::uint64_t stateChecks = 0;
  std::uint64_t motionChecks = 0;
  /// Planning time in seconds (excludes progress callbacks).
  double planningTime = 0.0;
  double firstSolutionTime = kInfinity;
  std::uint64_t firstSolutionIteration = 0;
  double firstSolutionCost = kInfinity;
  double bestCost = kInfinity;
  /// The best cost as growth and processing alone last lowered it: the c_best of the last
  /// iteration whose growth and processing found a new best, taken before that iteration's
  /// refinement. Refinement's own improvements are not counted (the paths refinement inserts are
  /// not), but such an iteration's path may pass through vertices an earlier refinement
  /// inserted. bestCost <= bestUnrefinedCost; they are equal without refinement.
  double bestUnrefinedCost = kInfinity;
  RefinementStats refinement;
  /// The best cost over time: one point per improvement (refinement's included).
  std::vector<TracePoint> trace;
};

/// A planner iteration loop (Algorithm 1 of the LES paper with pluggable modules):
///   x_rand <- sampler; new vertices <- growth.extend(x_rand); processing.process(new vertices);
///   c_best <- min lmc over goal vertices; sampler.update(changes).
/// Construction validates the problem (dimensions, bounds, finite states), eta, and the validity
/// of the start and goal, and throws Error with a one-line message otherwise.
/// Under an iteration budget, the same problem, modules and seed give the same graph bit for bit.
///
/// Refinement (optional module): the first solution is refined in full, with the run's own
/// deadline (VAMP and OMPL simplify their first path the same way), so that a short budget returns
/// a short path (with a goal region, its end then moves within the goal where that shortens it:
/// shortenGoalEnd); then, when an iteration of run() finds a new best solution and the motion
/// checks refinement has made so far are below refineShare x the run's motion checks, the best path
/// is refined again (each call bounded by its modules' own attempt budgets and the run's deadline,
/// with a generator of its own, seeded from the seed, so the sampler's stream is unchanged); a
/// cheaper result is inserted into the graph (PathInsertion) and handed to the processing module
/// like growth's vertices, so c_best, the informed set and the samplers' bookkeeping see it, and
/// the reported cost stays that of a path in the graph. The schedule counts motion checks, not
/// time, so with refinement too the same problem, modules, seed and iteration budget give the
/// same graph bit for bit (a time budget can cut a call at the run's deadline:
/// RefinementStats::deadlineHits).
class Planner final {
 public:
  using ProgressCallback = std::function<void(const PlannerStats&)>;

  Planner(const Problem& problem, PlannerModules modules, PlannerOptions options);
  ~Planner();
  Planner(const Planner&) = delete;
  Planner& operator=(const Planner&) = delete;

  /// One iteration.
  void iterate();
  /// Iterates until the termination condition. With a callback, calls it each time the planning
  /// time crosses a multiple of `period` seconds (and once at the end); the callback's own time
  /// is not planning time. An exception (a module's, the callback's) leaves run() with the clock
  /// stopped and the motion-check deadline cleared; one thrown by the sampler's sample() leaves
  /// the graph as the previous iteration left it, so the next run() goes on from there.
  const PlannerStats& run(const Termination& termination, const ProgressCallback& progress = {},
                          double period = 0.05);

  [[nodiscard]] const PlannerStats& stats() const;
  [[nodiscard]] PlannerView view() const;
  [[nodiscard]] const ConnectivityGraph& graph() const { return graph_; }
  [[nodiscard]] const Problem& problem() const { return problem_; }
  [[nodiscard]] VertexId startVertex() const { return start_; }
  [[nodiscard]] const std::vector<VertexId>& goalVertices() const { return goalVertices_; }
  [[nodiscard]] VertexId bestGoalVertex() const { return bestGoal_; }
  /// States from start to the best goal vertex along the tree; empty without a solution.
  [[nodiscard]] std::vector<State> solutionPath() const;
  /// Cost of solutionPath() recomputed from the objective's edge costs.
  [[nodiscard]] double solutionPathCost() const;
  /// Counters of the sampler and the processing module (and refinement_* with a refinement).
  [[nodiscard]] CounterList moduleCounters() const;
  [[nodiscard]] Sampler& sampler() { return *modules_.sampler; }
  /// The planner's collision checker, e.g. to check a path derived from the solution after the
  /// run with the same checker (its counters, and so stats() and moduleCounters(), then count
  /// those checks too).
  [[nodiscard]] CollisionChecker& collisionChecker() { return *modules_.collision; }
  [[nodiscard]] const PlannerOptions& options() const { return options_; }

 private:
  void validateInputs() const;
  void registerGoalVertices(std::span<const NewVertex> added);
  /// Updates bestGoal_ and c_best; true when c_best went down.
  bool updateBestCost(bool byRefinement = false);
  [[nodiscard]] std::vector<VertexId> solutionVertices() const;
  void refineNewBest();
  void insertRefinedPath(const RefinedPath& refined, std::span<const VertexId> vertices,
                         bool newEnd);
  GraphContext context();
  double stopwatchSeconds() const;
  void pauseClock();
  void resumeClock();

  const Problem& problem_;
  PlannerModules modules_;
  PlannerOptions options_;
  Rng rng_;
  ConnectivityGraph graph_;
  std::unique_ptr<NearestNeighbors> nearest_;
  std::vector<VertexId> goalVertices_;
  VertexId start_;
  VertexId bestGoal_;
  State sample_;
  double lowerBound_ = 0.0;  ///< C_min * distance(start, X_goal): no solution is cheaper
  mutable PlannerStats stats_;
  // Planning-time stopwatch: runs only inside run(), paused around progress callbacks.
  double accumulated_ = 0.0;
  bool running_ = false;
  std::chrono::steady_clock::time_point resumedAt_;
  // Refinement: its own generator and the insertion's buffers.
  Rng refineRng_;
  PathInsertion insertion_;
};

}  // namespace lesplan
