#include "lesplan/core/rng.h"

#include <gtest/gtest.h>

namespace lesplan {
namespace {

TEST(Rng, SameSeedSameStream) {
  Rng a(42), b(42), c(43);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const auto x = a.nextU64();
    EXPECT_EQ(x, b.nextU64());
    differs |= x != c.nextU64();
  }
  EXPECT_TRUE(differs);
}

TEST(Rng, UniformIndexCoversRangeEvenly) {
  Rng rng(1);
  int counts[7] = {};
  for (int i = 0; i < 70000; ++i) {
    const auto k = rng.uniformIndex(7);
    ASSERT_LT(k, 7u);
    ++counts[k];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 500);
  for (int i = 0; i < 1000; ++i) {
    const auto v = rng.uniformInt(-3, 3);
    EXPECT_GE(v, -3);
    EXPECT_LE(v, 3);
  }
}

TEST(Rng, NormalMomentsAndUnitVectors) {
  Rng rng(5);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = rng.normal();
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.01);
  State v(5);
  for (int i = 0; i < 100; ++i) {
    rng.unitDirection(v);
    EXPECT_NEAR(v.norm(), 1.0, 1e-12);
    rng.unitBall(v);
    EXPECT_LE(v.norm(), 1.0);
  }
}

}  // namespace
}  // namespace lesplan
