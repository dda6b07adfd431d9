#pragma once
/// @file constant_cost_objective.h
/// An objective whose minimum state cost is not 1.

#include <string>

#include "lesplan/core/objective.h"

namespace lesplan::testing {

/// A constant state cost C(x) = cost > 0 (so C_min = cost) and c(a, b) = cost * ||b - a||: path
/// length scaled, for checking that modules scale by C_min the right way (every other shipped
/// objective has C_min = 1).
class ConstantCostObjective final : public Objective {
 public:
  ConstantCostObjective(int dimension, double cost) : Objective(dimension, cost), cost_(cost) {}
  [[nodiscard]] std::string name() const override { return "constant-cost"; }

 protected:
  double doStateCost(ConstStateRef) const override { return cost_; }
  double doEdgeCost(ConstStateRef a, ConstStateRef b) const override {
    return cost_ * (b - a).norm();
  }

 private:
  double cost_;
};

}  // namespace lesplan::testing
