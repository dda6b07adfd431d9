#include "lesplan/core/state_space.h"

#include <cmath>

namespace lesplan {

RealVectorSpace::RealVectorSpace(State lower, State upper)
    : lower_(std::move(lower)), upper_(std::move(upper)) {
  if (lower_.size() == 0) throw Error("state space: dimension must be at least 1");
  if (lower_.size() != upper_.size()) {
    throw Error("state space: lower bounds have dimension " + std::to_string(lower_.size()) +
                " but upper bounds " + std::to_string(upper_.size()));
  }
  requireFiniteState(lower_, lower_.size(), "state space lower bound");
  requireFiniteState(upper_, upper_.size(), "state space upper bound");
  for (Eigen::Index i = 0; i < lower_.size(); ++i) {
    if (!(lower_[i] < upper_[i])) {
      throw Error("state space: lower bound " + std::to_string(lower_[i]) +
                  " is not below upper bound " + std::to_string(upper_[i]) + " in coordinate " +
                  std::to_string(i));
    }
  }
}

bool RealVectorSpace::contains(ConstStateRef x) const {
  if (x.size() != lower_.size()) return false;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (!(x[i] >= lower_[i] && x[i] <= upper_[i])) return false;  // false for NaN too
  }
  return true;
}

void RealVectorSpace::sampleUniform(Rng& rng, StateRef out) const {
  for (Eigen::Index i = 0; i < out.size(); ++i) out[i] = rng.uniform(lower_[i], upper_[i]);
}

double RealVectorSpace::measure() const { return (upper_ - lower_).prod(); }

void RealVectorSpace::requireContains(ConstStateRef x, const std::string& what) const {
  requireFiniteState(x, lower_.size(), what);
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (x[i] < lower_[i] || x[i] > upper_[i]) {
      throw Error(what + " is out of bounds: coordinate " + std::to_string(i) + " = " +
                  std::to_string(x[i]) + " not in [" + std::to_string(lower_[i]) + ", " +
                  std::to_string(upper_[i]) + "]");
    }
  }
}

}  // namespace lesplan
