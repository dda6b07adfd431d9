#include "lesplan/samplers/les_sampler.h"

#include <algorithm>
#include <cmath>

namespace lesplan {

const ParamSet<LesOptions>& LesOptions::paramSet() {
  static const ParamSet<LesOptions> set =
      ParamSet<LesOptions>("sampler 'les'")
          .add("p_les", &LesOptions::probability, ParamRange::closed(0.0, 1.0),
               "probability of an LES sample once a solution exists")
          .add("depth", &LesOptions::depth, ParamCodec<int>{formatLesDepth, parseLesDepth},
               "depth k of the objective J-hat: '1', '2' (the paper's), '3', ... or 'exact' "
               "(J_T(v))")
          .add("gradient", &LesOptions::gradient,
               {{"auto", GradientChoice::kAuto},
                {"analytic", GradientChoice::kAnalytic},
                {"numeric", GradientChoice::kNumeric}},
               "'auto' (analytic where the objective has it), 'analytic' or 'numeric' (central "
               "differences)")
          .add("delta", &LesOptions::delta, ParamRange::greaterThan(0.0),
               "the step search stops when gamma_max <= delta", "state units")
          .add("children_subset", &LesOptions::childrenSubset,
               {{"contiguous", ChildrenSubset::kContiguous},
                {"all", ChildrenSubset::kAll},
                {"bernoulli", ChildrenSubset::kBernoulli}},
               "'contiguous' (the published code's index range), 'all' or 'bernoulli'")
          .include(&LesOptions::local, LocalSamplingOptions::paramSet());
  return set;
}

LesSampler::LesSampler(LesOptions options)
    : options_(LesOptions::paramSet().validated(options)),
      local_(options.local, /*skipStartGoalLeaves=*/true, "les_") {}

void LesSampler::doSetup(const PlannerView& view) {
  local_.setup(view);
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
  local_.update(view, changes);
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
  record.gammaRel =
      std::min(local_.vertices().maxStep(view, v, minusDirection_).gamma, local_.epsilon(view));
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
  const VertexId v = local_.chooseVertex(view, rng);
  if (!v.valid()) return false;
  chooseChildren(view, v, rng);
  objective_.assign(view.graph, v, subset_, options_.depth,
                    options_.depth == kExactDepth ? &sizes_ : nullptr);
  LesSearchRecord record;
  record.vertex = v;
  if (gradientDirection(view)) {
    stepSize(view, rng, record);
    out = view.graph.state(v) - record.gamma * direction_;
    view.space.clamp(out);
  } else {
    // No descent direction: a relevant-ball sample around v instead.
    const RelevantBallStep step = local_.sampleRelevantBall(view, v, rng, out);
    record.gammaRel = step.gammaRel;
    record.gamma = step.gamma;
    record.outcome = LesStepOutcome::kFallback;
  }
  if (!out.allFinite()) return false;
  this->record(record);
  return true;
}

void LesSampler::record(const LesSearchRecord& record) {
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
}

void LesSampler::doSample(const PlannerView& view, Rng& rng, StateRef out) {
  local_.sample(view, rng, out, options_.probability,
                [&](StateRef x) { return sampleLes(view, rng, x); });
}

void LesSampler::doCounters(CounterList& out) const {
  local_.counters(out);
  out.emplace_back("les_step_success", success_);
  out.emplace_back("les_step_hit_delta", hitDelta_);
  out.emplace_back("les_step_fallback", fallback_);
  out.emplace_back("les_j_evaluations", evaluations_);
  if (options_.depth == kExactDepth) out.emplace_back("les_subtree_recounts", sizes_.recounts());
}

}  // namespace lesplan
