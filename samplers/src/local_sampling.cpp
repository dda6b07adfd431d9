#include "lesplan/samplers/local_sampling.h"

#include <algorithm>
#include <cmath>

namespace lesplan {

const ParamSet<LocalSamplingOptions>& LocalSamplingOptions::paramSet() {
  static const ParamSet<LocalSamplingOptions> set =
      ParamSet<LocalSamplingOptions>("local sampling")
          .add("epsilon_factor", &LocalSamplingOptions::epsilonFactor, ParamRange::greaterThan(0.0),
               "epsilon = epsilon_factor * eta caps the step gamma_rel", "eta")
          .add("heap_slots", &LocalSamplingOptions::heapSlots, ParamRange::atLeast(1),
               "chooseVertex picks uniformly among the first min(heap_slots, |heap|) slots of "
               "the q_v heap")
          .add("gamma_rel_form", &LocalSamplingOptions::stepForm,
               {{"published", RelevantStepForm::kPublished}, {"stable", RelevantStepForm::kStable}},
               "'published' (linear formula when |C(v) - 1| < 0.1, as the published code) or "
               "'stable' (the exact root for every C(v))");
  return set;
}

LocalSampling::LocalSampling(const LocalSamplingOptions& options, bool skipStartGoalLeaves,
                             std::string counterPrefix)
    : options_(options), prefix_(std::move(counterPrefix)), set_(options, skipStartGoalLeaves) {}

void LocalSampling::setup(const PlannerView& view) {
  informed_.setup(view);
  set_.setup(view);
  direction_.resize(view.space.dimension());
}

RelevantBallStep LocalSampling::sampleRelevantBall(const PlannerView& view, VertexId v, Rng& rng,
                                                   StateRef out) {
  rng.unitDirection(direction_);
  RelevantBallStep step;
  step.gammaRel = std::min(set_.maxStep(view, v, direction_).gamma, epsilon(view));
  const double d = static_cast<double>(view.space.dimension());
  step.gamma = std::pow(rng.uniform01(), 1.0 / d) * step.gammaRel;
  out = view.graph.state(v) + step.gamma * direction_;
  view.space.clamp(out);
  return step;
}

void LocalSampling::counters(CounterList& out) const {
  out.emplace_back(prefix_ + "samples", localSamples_);
  out.emplace_back(prefix_ + "informed_samples", informedSamples_);
  out.emplace_back(prefix_ + "no_vertex", noVertex_);
  set_.counters(prefix_, out);
  informed_.counters(out);
}

}  // namespace lesplan
