#include "lesplan/core/objective.h"

#include <cmath>

namespace lesplan {

Objective::Objective(int dimension, double minStateCost, IntegrationOptions integration)
    : dimension_(dimension), minStateCost_(minStateCost), integration_(integration) {
  if (dimension < 1) throw Error("objective: dimension must be at least 1");
  if (!(minStateCost > 0.0) || !std::isfinite(minStateCost)) {
    throw Error("objective: the minimum state cost must be positive and finite");
  }
  if (!(integration.resolution > 0.0) || !std::isfinite(integration.resolution)) {
    throw Error("objective: integration resolution must be positive and finite");
  }
  if (!(integration.gradientStep > 0.0) || !std::isfinite(integration.gradientStep)) {
    throw Error("objective: gradient step must be positive and finite");
  }
  scratchA_.resize(dimension);
  scratchB_.resize(dimension);
  scratchX_.resize(dimension);
}

double Objective::numericalEdgeCost(ConstStateRef a, ConstStateRef b) const {
  const double length = (b - a).norm();
  if (length == 0.0) return 0.0;
  // Composite Simpson's rule with an even number n of sub-intervals, each <= resolution.
  long n = static_cast<long>(std::ceil(length / integration_.resolution));
  if (n < 2) n = 2;
  if (n % 2 != 0) ++n;
  const double h = 1.0 / static_cast<double>(n);
  double sum = stateCost(a) + stateCost(b);
  for (long i = 1; i < n; ++i) {
    scratchX_ = a + (static_cast<double>(i) * h) * (b - a);
    sum += (i % 2 == 1 ? 4.0 : 2.0) * stateCost(scratchX_);
  }
  return length * sum * h / 3.0;
}

void Objective::numericalEdgeCostGradient(ConstStateRef a, ConstStateRef b, EdgeEnd end,
                                          StateRef out) const {
  const double step = integration_.gradientStep;
  scratchA_ = a;
  scratchB_ = b;
  State& moving = end == EdgeEnd::kFrom ? scratchA_ : scratchB_;
  for (int i = 0; i < dimension_; ++i) {
    const double original = moving[i];
    moving[i] = original + step;
    const double plus = edgeCost(scratchA_, scratchB_);
    moving[i] = original - step;
    const double minus = edgeCost(scratchA_, scratchB_);
    moving[i] = original;
    out[i] = (plus - minus) / (2.0 * step);
  }
}

void PathLengthObjective::doEdgeCostGradient(ConstStateRef a, ConstStateRef b, EdgeEnd end,
                                             StateRef out) const {
  const double length = (b - a).norm();
  if (length == 0.0) {
    out.setZero();
    return;
  }
  if (end == EdgeEnd::kTo) {
    out = (b - a) / length;
  } else {
    out = (a - b) / length;
  }
}

}  // namespace lesplan
