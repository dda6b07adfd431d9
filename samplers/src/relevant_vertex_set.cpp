#include "lesplan/samplers/relevant_vertex_set.h"

#include <algorithm>
#include <cmath>

namespace lesplan {

RelevantStep maxRelevantStep(const RelevantStepInput& in, double fallback, RelevantStepForm form) {
  const double c = in.stateCost;
  const double G = in.budget;
  const double p = in.projection;
  const double k = G * G - in.goalDistance * in.goalDistance;
  double gamma = 0.0;
  if (form == RelevantStepForm::kPublished && std::abs(c - 1.0) < 0.1) {
    const double denominator = 2.0 * (p + G);
    if (denominator == 0.0) return {fallback, RelevantStepGuard::kZeroDenominator};
    gamma = k / denominator;
  } else {
    const double a = c * c - 1.0;
    const double b = G * c + p;
    const double discriminant = b * b - a * k;
    if (discriminant < 0.0) return {fallback, RelevantStepGuard::kNegativeDiscriminant};
    const double root = std::sqrt(discriminant);
    if (form == RelevantStepForm::kPublished) {
      if (a == 0.0) return {fallback, RelevantStepGuard::kZeroDenominator};
      gamma = (b - root) / a;
    } else {
      const double denominator = b + root;
      if (denominator == 0.0) return {fallback, RelevantStepGuard::kZeroDenominator};
      gamma = k / denominator;
    }
  }
  if (!(gamma > 0.0) || !std::isfinite(gamma)) return {fallback, RelevantStepGuard::kNegativeStep};
  return {gamma, RelevantStepGuard::kNone};
}

RelevantVertexSet::RelevantVertexSet(const LocalSamplingOptions& options, bool skipStartGoalLeaves)
    : options_(options), skipStartGoalLeaves_(skipStartGoalLeaves) {
  LocalSamplingOptions::paramSet().validate(options_);
}

void RelevantVertexSet::growTo(const PlannerView& view, std::size_t n) {
  const std::size_t old = h_.size();
  if (n <= old) return;
  h_.resize(n);
  stateCost_.resize(n);
  expanded_.resize(n, 0);
  isGoal_.resize(n, 0);
  stamp_.resize(n, 0);
  const double invMin = 1.0 / view.objective.minStateCost();
  for (std::size_t i = old; i < n; ++i) {
    const VertexId v(static_cast<std::uint32_t>(i));
    h_[i] = view.heuristic(v);
    stateCost_[i] = view.objective.stateCost(view.graph.state(v)) * invMin;
  }
}

void RelevantVertexSet::markGoals(const PlannerView& view) {
  for (; goalsSeen_ < view.goalVertices.size(); ++goalsSeen_) {
    const VertexId g = view.goalVertices[goalsSeen_];
    isGoal_[g.value()] = 1;
    touch(g);
  }
}

void RelevantVertexSet::setup(const PlannerView& view) {
  heap_.clear();
  h_.clear();
  stateCost_.clear();
  expanded_.clear();
  isGoal_.clear();
  stamp_.clear();
  goalsSeen_ = 0;
  built_ = false;
  growTo(view, view.graph.numVertices());
  markGoals(view);
  touched_.clear();
  if (view.hasSolution()) rebuild(view);
}

bool RelevantVertexSet::isRelevant(const PlannerView& view, VertexId v) const {
  const double f = view.graph.g(v) + h_[v.value()];
  return f < view.bestCost;  // false for g = infinity
}

bool RelevantVertexSet::isEligible(const PlannerView& view, VertexId v) const {
  if (!isRelevant(view, v)) return false;
  if (!skipStartGoalLeaves_) return true;
  return v != view.start && isGoal_[v.value()] == 0 && view.graph.numChildren(v) > 0 &&
         view.graph.parent(v).valid();
}

double RelevantVertexSet::key(const PlannerView& view, VertexId v) const {
  const double f = view.graph.g(v) + h_[v.value()];
  return 10.0 * expanded_[v.value()] + 5.0 * static_cast<double>(view.graph.degree(v)) +
         100.0 * f / view.bestCost;
}

void RelevantVertexSet::refresh(const PlannerView& view, VertexId v) {
  if (isEligible(view, v)) {
    heap_.insertOrUpdate(v, key(view, v));
  } else {
    heap_.remove(v);
  }
}

void RelevantVertexSet::touch(VertexId v) {
  if (!v.valid()) return;
  std::uint32_t& s = stamp_[v.value()];
  if (s == epoch_) return;
  s = epoch_;
  touched_.push_back(v);
}

void RelevantVertexSet::rebuild(const PlannerView& view) {
  heap_.clear();
  const std::size_t n = view.graph.numVertices();
  for (std::size_t i = 0; i < n; ++i) refresh(view, VertexId(static_cast<std::uint32_t>(i)));
  built_ = true;
}

void RelevantVertexSet::update(const PlannerView& view, const ChangeLog& changes) {
  ++epoch_;
  if (epoch_ == 0) {  // wrapped around: reset the stamps once every 2^32 updates
    std::fill(stamp_.begin(), stamp_.end(), 0);
    epoch_ = 1;
  }
  touched_.clear();
  growTo(view, view.graph.numVertices());
  markGoals(view);
  if (!view.hasSolution()) return;
  if (!built_) {  // the first solution: one pass over the vertices, once per run
    rebuild(view);
    touched_.clear();
    return;
  }
  for (VertexId v : changes.added) {
    touch(v);
    view.graph.forEachNeighbor(v, [&](VertexId u, double) { touch(u); });
  }
  for (const ParentChange& pc : changes.reparented) {
    touch(pc.vertex);
    touch(pc.oldParent);
    touch(pc.newParent);
  }
  for (VertexId v : changes.costChanged) touch(v);
  for (VertexId v : touched_) refresh(view, v);
  touched_.clear();
}

bool RelevantVertexSet::pruneFirstSlots(const PlannerView& view) {
  const std::size_t m = std::min(options_.heapSlots, heap_.size());
  for (std::size_t i = 0; i < m; ++i) {
    const VertexId v = heap_.slot(i);
    if (!isEligible(view, v)) {
      heap_.remove(v);
      ++lazyRemovals_;
      return true;
    }
  }
  return false;
}

VertexId RelevantVertexSet::chooseVertex(const PlannerView& view, Rng& rng) {
  if (!built_) {
    growTo(view, view.graph.numVertices());
    rebuild(view);
  }
  while (!heap_.empty() && pruneFirstSlots(view)) {
  }
  if (heap_.empty()) return kNoVertex;
  const std::size_t m = std::min(options_.heapSlots, heap_.size());
  const VertexId v = heap_.slot(static_cast<std::size_t>(rng.uniformIndex(m)));
  ++expanded_[v.value()];
  heap_.insertOrUpdate(v, key(view, v));
  return v;
}

RelevantStep RelevantVertexSet::maxStep(const PlannerView& view, VertexId v, ConstStateRef e) {
  const auto x = view.graph.state(v);
  const State& goal = view.goal.representative();
  const double invMin = 1.0 / view.objective.minStateCost();
  RelevantStepInput in;
  in.stateCost = stateCost_[v.value()];
  in.budget = (view.bestCost - view.graph.g(v)) * invMin;
  in.goalDistance = (x - goal).norm();
  in.projection = (x - goal).dot(e);
  const RelevantStep step = maxRelevantStep(in, view.eta, options_.stepForm);
  switch (step.guard) {
    case RelevantStepGuard::kNone:
      break;
    case RelevantStepGuard::kNegativeDiscriminant:
      ++guardNegativeDiscriminant_;
      break;
    case RelevantStepGuard::kZeroDenominator:
      ++guardZeroDenominator_;
      break;
    case RelevantStepGuard::kNegativeStep:
      ++guardNegativeStep_;
      break;
  }
  return step;
}

void RelevantVertexSet::counters(const std::string& prefix, CounterList& out) const {
  out.emplace_back(prefix + "heap_size", static_cast<std::int64_t>(heap_.size()));
  out.emplace_back(prefix + "heap_lazy_removals", lazyRemovals_);
  out.emplace_back(prefix + "gamma_rel_negative_discriminant", guardNegativeDiscriminant_);
  out.emplace_back(prefix + "gamma_rel_zero_denominator", guardZeroDenominator_);
  out.emplace_back(prefix + "gamma_rel_negative_step", guardNegativeStep_);
}

}  // namespace lesplan
