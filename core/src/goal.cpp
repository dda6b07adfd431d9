#include "lesplan/core/goal.h"

#include <cmath>

namespace lesplan {

GoalState::GoalState(State state, double tolerance)
    : state_(std::move(state)), tolerance_(tolerance) {
  requireFiniteState(state_, state_.size(), "goal state");
  if (state_.size() == 0) throw Error("goal state: empty state");
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance)) {
    throw Error("goal tolerance must be finite and >= 0, got " + std::to_string(tolerance));
  }
}

double GoalState::doDistance(ConstStateRef x) const {
  return std::max(0.0, (x - state_).norm() - tolerance_);
}

GoalStates::GoalStates(std::vector<State> states, double tolerance)
    : states_(std::move(states)), tolerance_(tolerance) {
  if (states_.empty()) throw Error("goal states: no state given");
  const Eigen::Index d = states_.front().size();
  if (d == 0) throw Error("goal states: empty state");
  for (const State& s : states_) requireFiniteState(s, d, "goal state");
  if (!(tolerance >= 0.0) || !std::isfinite(tolerance)) {
    throw Error("goal tolerance must be finite and >= 0, got " + std::to_string(tolerance));
  }
}

double GoalStates::doDistance(ConstStateRef x) const {
  double best = kInfinity;
  for (const State& s : states_) best = std::min(best, (x - s).norm());
  return std::max(0.0, best - tolerance_);
}

void GoalStates::doSample(Rng& rng, StateRef out) const {
  out = states_[rng.uniformIndex(states_.size())];
}

GoalBox::GoalBox(State lower, State upper) : lower_(std::move(lower)), upper_(std::move(upper)) {
  if (lower_.size() == 0 || lower_.size() != upper_.size()) {
    throw Error("goal box: lower and upper corners must have the same, non-zero dimension");
  }
  requireFiniteState(lower_, lower_.size(), "goal box lower corner");
  requireFiniteState(upper_, upper_.size(), "goal box upper corner");
  if ((upper_.array() < lower_.array()).any()) {
    throw Error("goal box: a lower corner coordinate exceeds the upper one");
  }
  centre_ = 0.5 * (lower_ + upper_);
}

double GoalBox::doDistance(ConstStateRef x) const {
  double d2 = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double excess = std::max({lower_[i] - x[i], 0.0, x[i] - upper_[i]});
    d2 += excess * excess;
  }
  return std::sqrt(d2);
}

void GoalBox::doSample(Rng& rng, StateRef out) const {
  for (Eigen::Index i = 0; i < out.size(); ++i) out[i] = rng.uniform(lower_[i], upper_[i]);
}

}  // namespace lesplan
