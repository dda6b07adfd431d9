#include "lesplan/samplers/les_sampler.h"

#include <algorithm>
#include <cmath>

namespace lesplan {

void LesOptions::validate() const {
  if (!(probability >= 0.0 && probability <= 1.0)) {
    throw Error("sampler 'les': p_les must be in [0, 1], got " + std::to_string(probability));
  }
  if (!(epsilonFactor > 0.0) || !std::isfinite(epsilonFactor)) {
    throw Error("sampler 'les': epsilon_factor must be positive and finite, got " +
                std::to_string(epsilonFactor));
  }
  if (depth != kExactDepth && depth < 1) {
    throw Error("sampler 'les': depth must be >= 1 or exact, got " + std::to_string(depth));
  }
  if (!(delta > 0.0) || !std::isfinite(delta)) {
    throw Error("sampler 'les': delta must be positive and finite, got " + std::to_string(delta));
  }
  if (heapSlots < 1) throw Error("sampler 'les': heap_slots must be >= 1");
}

LesSampler::LesSampler(LesOptions options)
    : options_(options), set_(RelevantVertexSetOptions{options.heapSlots, true, options.stepForm}) {
  options_.validate();
}

void LesSampler::doSetup(const PlannerView& view) {
  informed_.setup(view);
  set_.setup(view);
  if (options_.depth == kExactDepth) sizes_.setup(view.graph);
  const int d = view.space.dimension();
  direction_.resize(d);
  candidate_.resize(d);
  minusDirection_.resize(d);
  switch (options_.gradient) {
    case GradientChoice::kAuto:
      mode_ =
          view.objective.hasAnalyticGradient() ? GradientMode::kAnalytic : GradientMode::kNumeric;
      break;
    case GradientChoice::kAnalytic:
      if (!view.objective.hasAnalyticGradient()) {
        throw Error("sampler 'les': gradient=analytic but objective '" + view.objective.name() +
                    "' has no analytic gradient (use auto or numeric)");
      }
      mode_ = GradientMode::kAnalytic;
      break;
    case GradientChoice::kNumeric:
      mode_ = GradientMode::kNumeric;
      break;
  }
  last_.reset();
}

void LesSampler::doUpdate(const PlannerView& view, const ChangeLog& changes) {
  if (options_.depth == kExactDepth) sizes_.update(view.graph, changes);
  set_.update(view, changes);
}

void LesSampler::chooseChildren(const PlannerView& view, VertexId v, Rng& rng) {
  children_.clear();
  view.graph.forEachChild(v, [&](VertexId c) { children_.push_back(c); });
  subset_.clear();
  const std::size_t n = children_.size();
  switch (options_.childrenSubset) {
    case ChildrenSubset::kContiguous: {
      const std::size_t b = static_cast<std::size_t>(rng.uniformIndex(n));
      std::size_t e = b;
      if (b + 1 <= n - 1) {
        e = static_cast<std::size_t>(
            rng.uniformInt(static_cast<std::int64_t>(b + 1), static_cast<std::int64_t>(n - 1)));
      }
      subset_.assign(children_.begin() + static_cast<std::ptrdiff_t>(b),
                     children_.begin() + static_cast<std::ptrdiff_t>(e + 1));
      break;
    }
    case ChildrenSubset::kAll:
      subset_ = children_;
      break;
    case ChildrenSubset::kBernoulli:
      while (subset_.empty()) {
        for (VertexId c : children_) {
          if (rng.uniform01() < 0.5) subset_.push_back(c);
        }
      }
      break;
  }
}

bool LesSampler::gradientDirection(const PlannerView& view) {
  objective_.gradient(view.objective, view.graph, view.graph.state(objective_.vertex()), mode_,
                      direction_);
  const double norm = direction_.norm();
  if (!(norm > 0.0) || !std::isfinite(norm)) return false;
  direction_ /= norm;
  return true;
}

void LesSampler::stepSize(const PlannerView& view, Rng& rng, LesSearchRecord& record) {
  const VertexId v = objective_.vertex();
  const auto x = view.graph.state(v);
  const double invD = 1.0 / static_cast<double>(view.space.dimension());
  minusDirection_ = -direction_;
  const double epsilon = options_.epsilonFactor * view.eta;
  record.gammaRel = std::min(set_.maxStep(view, v, minusDirection_).gamma, epsilon);
  record.jAtVertex = objective_.valueAtVertex(view.graph);
  double gammaMax = record.gammaRel;
  while (gammaMax > options_.delta) {
    const double gamma = std::pow(rng.uniform01(), invD) * gammaMax;
    candidate_ = x - gamma * direction_;
    view.space.clamp(candidate_);
    const double j = objective_.value(view.objective, view.graph, candidate_);
    ++record.trials;
    if (j < record.jAtVertex) {
      record.gamma = gamma;
      record.jAtSample = j;
      record.outcome = LesStepOutcome::kSuccess;
      return;
    }
    gammaMax = gamma;
  }
  record.gamma = std::pow(rng.uniform01(), invD) * record.gammaRel;
  record.outcome = LesStepOutcome::kHitDelta;
}

bool LesSampler::sampleLes(const PlannerView& view, Rng& rng, StateRef out) {
  const VertexId v = set_.chooseVertex(view, rng);
  if (!v.valid()) return false;
  chooseChildren(view, v, rng);
  objective_.assign(view.graph, v, subset_, options_.depth,
                    options_.depth == kExactDepth ? &sizes_ : nullptr);
  LesSearchRecord record;
  record.vertex = v;
  const auto x = view.graph.state(v);
  if (gradientDirection(view)) {
    stepSize(view, rng, record);
    out = x - record.gamma * direction_;
  } else {
    // No descent direction: a relevant-region sample around v instead.
    rng.unitDirection(direction_);
    const double epsilon = options_.epsilonFactor * view.eta;
    record.gammaRel = std::min(set_.maxStep(view, v, direction_).gamma, epsilon);
    record.gamma = std::pow(rng.uniform01(), 1.0 / static_cast<double>(view.space.dimension())) *
                   record.gammaRel;
    record.outcome = LesStepOutcome::kFallback;
    out = x + record.gamma * direction_;
  }
  view.space.clamp(out);
  if (!out.allFinite()) return false;
  evaluations_ += record.trials;
  switch (record.outcome) {
    case LesStepOutcome::kSuccess:
      ++success_;
      break;
    case LesStepOutcome::kHitDelta:
      ++hitDelta_;
      break;
    case LesStepOutcome::kFallback:
      ++fallback_;
      break;
  }
  last_ = record;
  return true;
}

void LesSampler::doSample(const PlannerView& view, Rng& rng, StateRef out) {
  // No draw before the first solution: all samplers are uniform then, and with paired seeds they
  // grow the same tree up to the same first solution (a paired comparison starts there).
  const bool useLes = view.hasSolution() && rng.uniform01() < options_.probability;
  if (useLes) {
    if (sampleLes(view, rng, out)) {
      ++lesSamples_;
      return;
    }
    ++noVertex_;
  }
  ++informedSamples_;
  informed_.sampleInformed(view, view.bestCost, rng, out);
}

void LesSampler::doCounters(CounterList& out) const {
  out.emplace_back("les_samples", lesSamples_);
  out.emplace_back("les_informed_samples", informedSamples_);
  out.emplace_back("les_no_vertex", noVertex_);
  out.emplace_back("les_step_success", success_);
  out.emplace_back("les_step_hit_delta", hitDelta_);
  out.emplace_back("les_step_fallback", fallback_);
  out.emplace_back("les_j_evaluations", evaluations_);
  if (options_.depth == kExactDepth) out.emplace_back("les_subtree_recounts", sizes_.recounts());
  set_.counters("les_", out);
  informed_.counters(out);
}

}  // namespace lesplan
