#include "lesplan/core/planner.h"

#include <cmath>

#include "lesplan/core/goal_end_shortcut.h"

namespace lesplan {
namespace {

using Clock = std::chrono::steady_clock;

std::unique_ptr<NearestNeighbors> makeNearestIndex(NearestIndex index,
                                                   const ConnectivityGraph& graph) {
  switch (index) {
    case NearestIndex::kNanoflann:
      return makeKdTreeNearestNeighbors(graph);
    case NearestIndex::kBruteForce:
      return std::make_unique<BruteForceNearestNeighbors>(graph);
    case NearestIndex::kBucketKdTree:
      break;
  }
  return makeBucketKdTreeNearestNeighbors(graph);
}

}  // namespace

Planner::Planner(const Problem& problem, PlannerModules modules, PlannerOptions options)
    : problem_(problem),
      modules_(std::move(modules)),
      options_(options),
      rng_(options.seed),
      graph_(problem.space.dimension()),
      refineRng_(options.seed ^ 0x9e3779b97f4a7c15ULL) {
  validateInputs();
  nearest_ = makeNearestIndex(options_.nearestIndex, graph_);
  start_ = graph_.addVertex(problem_.start);
  nearest_->add(start_);
  sample_.resize(problem_.space.dimension());
  lowerBound_ = view().heuristic(problem_.start);
  GraphContext ctx = context();
  modules_.processing->setup(ctx);
  if (problem_.goal->isSatisfied(problem_.start)) goalVertices_.push_back(start_);
  updateBestCost();
  graph_.changes().clear();
  modules_.sampler->setup(view());
}

Planner::~Planner() = default;

void Planner::validateInputs() const {
  problem_.validate();
  if (!modules_.sampler) throw Error("planner: no sampler");
  if (!modules_.growth) throw Error("planner: no growth module");
  if (!modules_.processing) throw Error("planner: no processing module");
  if (!modules_.collision) throw Error("planner: no collision checker");
  // The settings' one declaration checks them; the share matters with a refinement only.
  PipelineOptions settings;
  settings.eta = options_.eta;
  settings.seed = options_.seed;
  settings.nearestIndex = options_.nearestIndex;
  if (modules_.refinement) settings.refineShare = options_.refineShare;
  PipelineOptions::paramSet().validate(settings);
  // Every edge (growth, connection, refinement shortcut) lies inside the space's box.
  modules_.collision->requireResolutionFor(
      (problem_.space.upper() - problem_.space.lower()).norm());
  if (!modules_.collision->isValid(problem_.start)) throw Error("start state is in collision");
  problem_.goal->prepare([this](ConstStateRef q) { return modules_.collision->isValid(q); });
  if (problem_.goal->isPointGoal() &&
      !modules_.collision->isValid(problem_.goal->representative())) {
    throw Error("goal state is in collision");
  }
}

GraphContext Planner::context() {
  return GraphContext{graph_, *nearest_, *modules_.collision, view()};
}

PlannerView Planner::view() const {
  return PlannerView{
      problem_.space, *problem_.objective, *problem_.goal, graph_,          problem_.start,
      start_,         goalVertices_,       bestGoal_,      stats_.bestCost, options_.eta};
}

void Planner::registerGoalVertices(std::span<const NewVertex> added) {
  for (const NewVertex& nv : added) {
    if (problem_.goal->isSatisfied(graph_.state(nv.id))) goalVertices_.push_back(nv.id);
  }
}

bool Planner::updateBestCost(bool byRefinement) {
  const BestGoal current = view().currentBestGoal();
  bestGoal_ = current.vertex;
  const double best = current.cost;
  if (!(best < stats_.bestCost)) return false;
  const double now = stopwatchSeconds();
  if (!std::isfinite(stats_.bestCost)) {
    stats_.firstSolutionTime = now;
    stats_.firstSolutionIteration = stats_.iterations;
    stats_.firstSolutionCost = best;
  }
  stats_.bestCost = best;
  if (!byRefinement) stats_.bestUnrefinedCost = best;
  stats_.trace.push_back({now, stats_.iterations, best});
  return true;
}

double Planner::stopwatchSeconds() const {
  double t = accumulated_;
  if (running_) t += std::chrono::duration<double>(Clock::now() - resumedAt_).count();
  return t;
}

void Planner::pauseClock() {
  accumulated_ = stopwatchSeconds();
  running_ = false;
}

void Planner::resumeClock() {
  resumedAt_ = Clock::now();
  running_ = true;
}

void Planner::iterate() {
  modules_.sampler->sample(view(), rng_, sample_);
  GraphContext ctx = context();
  const std::span<const NewVertex> added = modules_.growth->extend(sample_, ctx, rng_);
  registerGoalVertices(added);
  modules_.processing->process(added, ctx);
  ++stats_.iterations;
  if (updateBestCost() && modules_.refinement) refineNewBest();
  modules_.sampler->update(view(), graph_.changes());
  graph_.changes().clear();
}

const PlannerStats& Planner::run(const Termination& termination, const ProgressCallback& progress,
                                 double period) {
  const std::uint64_t firstIteration = stats_.iterations;
  resumeClock();
  const double t0 = stopwatchSeconds();
  // Motion checks stop at the end of the time budget (re-armed after each progress callback,
  // whose time is not planning time).
  const auto armDeadline = [&] {
    modules_.collision->setDeadline(
        Deadline::after(termination.seconds - (stopwatchSeconds() - t0)));
  };
  armDeadline();
  double nextReport = progress ? (std::floor(t0 / period) + 1.0) * period : kInfinity;
  // An exception (a sampler's, a progress callback's) ends the run as the budget would: the clock
  // stops and the deadline is cleared, so that stats() and a later run() see a stopped planner.
  struct StopOnExit {
    Planner& planner;
    ~StopOnExit() {
      if (planner.running_) planner.pauseClock();
      planner.modules_.collision->setDeadline(Deadline::never());
    }
  } stopOnExit{*this};
  for (;;) {
    if (stats_.iterations - firstIteration >= termination.iterations) break;
    if (stats_.bestCost <= termination.targetCost) break;
    // A solution whose cost equals the heuristic lower bound C_min ||x_goal - x_start|| is
    // optimal: nothing left to improve (and the informed set has no volume).
    if (stats_.bestCost <= lowerBound_ * (1.0 + 1e-12)) break;
    const double t = stopwatchSeconds();
    if (t - t0 >= termination.seconds) break;
    if (t >= nextReport) {
      pauseClock();
      progress(stats());
      resumeClock();
      armDeadline();
      while (nextReport <= t) nextReport += period;
    }
    iterate();
  }
  pauseClock();
  if (progress) progress(stats());
  return stats();
}

const PlannerStats& Planner::stats() const {
  stats_.vertices = graph_.numVertices();
  stats_.edges = graph_.numEdges();
  stats_.rewirings = graph_.rewirings();
  stats_.stateChecks = modules_.collision->counters().stateChecks;
  stats_.motionChecks = modules_.collision->counters().motionChecks;
  stats_.planningTime = stopwatchSeconds();
  return stats_;
}

std::vector<VertexId> Planner::solutionVertices() const {
  std::vector<VertexId> vertices;
  if (!bestGoal_.valid()) return vertices;
  for (VertexId v = bestGoal_; v.valid(); v = graph_.parent(v)) {
    vertices.push_back(v);
    if (vertices.size() > graph_.numVertices()) throw Error("internal error: cycle in the tree");
  }
  if (vertices.back() != start_) throw Error("internal error: solution does not reach start");
  std::reverse(vertices.begin(), vertices.end());
  return vertices;
}

std::vector<State> Planner::solutionPath() const {
  std::vector<State> path;
  for (VertexId v : solutionVertices()) path.emplace_back(graph_.state(v));
  return path;
}

double Planner::solutionPathCost() const {
  const std::vector<State> path = solutionPath();
  if (path.empty()) return kInfinity;
  double cost = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    cost += problem_.objective->edgeCost(path[i - 1], path[i]);
  }
  return cost;
}

CounterList Planner::moduleCounters() const {
  CounterList out;
  modules_.sampler->counters(out);
  modules_.processing->counters(out);
  if (modules_.refinement) {
    const RefinementStats& r = stats_.refinement;
    const auto i64 = [](std::uint64_t v) { return static_cast<std::int64_t>(v); };
    out.emplace_back("refinement_calls", i64(r.calls));
    out.emplace_back("refinement_improvements", i64(r.improvements));
    out.emplace_back("refinement_skipped", i64(r.skipped));
    out.emplace_back("refinement_deadline_hits", i64(r.deadlineHits));
    out.emplace_back("refinement_rejected", i64(r.rejected));
    out.emplace_back("refinement_inserted_vertices", i64(r.insertedVertices));
    out.emplace_back("refinement_motion_checks", i64(r.motionChecks));
    if (!problem_.goal->isPointGoal()) out.emplace_back("goal_end_moves", i64(r.goalEndMoves));
  }
  return out;
}

// ---- Refinement (planner.h: "Refinement"; only with a refinement module) ----

void Planner::refineNewBest() {
  RefinementStats& r = stats_.refinement;
  const double t0 = stopwatchSeconds();
  const std::uint64_t checks0 = modules_.collision->counters().motionChecks;
  // Refined while refinement's motion checks are below the share of the run's (a count, so that
  // the schedule is the same in every run of the same seed and iteration budget); the first
  // solution always is (nothing spent yet), in full: every call runs to the run's deadline.
  const double allowance =
      options_.refineShare * static_cast<double>(checks0) - static_cast<double>(r.motionChecks);
  if (!(allowance > 0.0)) {
    ++r.skipped;
    return;
  }
  const std::vector<VertexId> vertices = solutionVertices();
  std::vector<State> path;
  for (VertexId v : vertices) path.emplace_back(graph_.state(v));
  if (path.size() >= 2) {
    const RefinementContext context{problem_.space, *problem_.objective, *modules_.collision};
    const Deadline& deadline = modules_.collision->deadline();
    RefinedPath refined = modules_.refinement->refine(path, context, refineRng_, deadline);
    ++r.calls;
    // Within a goal region the end may move too (point goals draw nothing here).
    const bool newEnd =
        shortenGoalEnd(refined.states, *problem_.goal, context, refineRng_, deadline);
    if (newEnd) {  // the moved path is refined once more (its new edges, its new corner)
      ++r.goalEndMoves;
      const double input = refined.inputCost;
      refined = modules_.refinement->refine(refined.states, context, refineRng_, deadline);
      refined.inputCost = input;
    }
    if (refined.deadlineReached) ++r.deadlineHits;
    r.lastRefinedCost = refined.cost;
    if (refined.cost < refined.inputCost) insertRefinedPath(refined, vertices, newEnd);
    r.lastBestCost = stats_.bestCost;
  }
  r.motionChecks += modules_.collision->counters().motionChecks - checks0;
  r.seconds += stopwatchSeconds() - t0;
}

void Planner::insertRefinedPath(const RefinedPath& refined, std::span<const VertexId> vertices,
                                bool newEnd) {
  RefinementStats& r = stats_.refinement;
  GraphContext ctx = context();
  const std::span<const NewVertex> added = insertion_.insert(refined.states, vertices, ctx, newEnd);
  if (insertion_.rejected()) ++r.rejected;
  if (added.empty()) return;
  r.insertedVertices += added.size();
  registerGoalVertices(added);
  modules_.processing->process(added, ctx);
  const double before = stats_.bestCost;
  if (updateBestCost(true)) {
    ++r.improvements;
    r.improvement += before - stats_.bestCost;
  }
}

}  // namespace lesplan
