#include "lesplan/core/objective.h"

#include <gtest/gtest.h>

#include <cmath>

#include "lesplan/core/rng.h"

namespace lesplan {
namespace {

/// C(x) = 1 + x0^2: the edge cost along the x0 axis has a closed form.
class QuadraticObjective final : public Objective {
 public:
  QuadraticObjective() : Objective(2, 1.0, IntegrationOptions{0.05, 1e-6}) {}
  std::string name() const override { return "quadratic"; }

 protected:
  double doStateCost(ConstStateRef x) const override { return 1.0 + x[0] * x[0]; }
};

TEST(Objective, SimpsonIsExactForQuadraticStateCost) {
  QuadraticObjective o;
  State a(2), b(2);
  a << 0.0, 0.0;
  b << 2.0, 0.0;
  // integral_0^2 (1 + x^2) dx = 2 + 8/3; Simpson integrates cubics exactly.
  EXPECT_NEAR(o.edgeCost(a, b), 2.0 + 8.0 / 3.0, 1e-12);
  EXPECT_EQ(o.edgeCost(a, a), 0.0);
  EXPECT_FALSE(o.hasAnalyticGradient());
  EXPECT_NEAR(o.heuristic(a, b), 2.0, 1e-15);
}

TEST(Objective, CentralDifferencesMatchTheDerivative) {
  QuadraticObjective o;
  State a(2), b(2), g(2);
  a << 0.0, 0.0;
  b << 2.0, 0.0;
  // d/db0 of integral_0^b0 (1 + x^2) dx = 1 + b0^2 = 5.
  o.edgeCostGradient(a, b, EdgeEnd::kTo, g);
  EXPECT_NEAR(g[0], 5.0, 1e-6);
  o.edgeCostGradient(a, b, EdgeEnd::kFrom, g);
  EXPECT_NEAR(g[0], -1.0, 1e-6);
}

TEST(Objective, PathLengthGradientIsExact) {
  PathLengthObjective o(3);
  Rng rng(1);
  State a(3), b(3), g(3), n(3);
  for (int i = 0; i < 50; ++i) {
    rng.unitBall(a);
    rng.unitBall(b);
    for (EdgeEnd end : {EdgeEnd::kFrom, EdgeEnd::kTo}) {
      o.edgeCostGradient(a, b, end, g);
      o.numericalEdgeCostGradient(a, b, end, n);
      EXPECT_LT((g - n).norm(), 1e-7);
    }
  }
  EXPECT_THROW(PathLengthObjective(0), Error);
}

}  // namespace
}  // namespace lesplan
