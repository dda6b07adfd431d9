#include "bench_lib/statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

namespace lesplan::bench {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Statistics, QuantilesInterpolateLinearly) {
  const std::vector<double> v{4.0, 1.0, 3.0, 2.0};
  EXPECT_DOUBLE_EQ(median(v), 2.5);
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 1.75);  // h = 3 * 0.25 = 0.75: 1 + 0.75 * (2 - 1)
  EXPECT_DOUBLE_EQ(quantile(v, 0.75), 3.25);
  EXPECT_DOUBLE_EQ(quantile(v, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(quantile(v, 1.0), 4.0);
  EXPECT_TRUE(std::isnan(median(std::vector<double>{})));
}

TEST(Statistics, UnsolvedRunsMakeQuantilesInfinite) {
  const std::vector<double> v{1.0, 2.0, kInf, kInf};
  EXPECT_EQ(median(v), kInf);                 // between 2 and +inf
  EXPECT_DOUBLE_EQ(quantile(v, 0.25), 1.75);  // finite part only
  EXPECT_DOUBLE_EQ(median(std::vector<double>{1.0, 2.0, 3.0, kInf}), 2.5);
}

TEST(Statistics, MidRanksAverageTies) {
  const std::vector<double> r = midRanks(std::vector<double>{5.0, 2.0, 2.0, kInf, 1.0});
  EXPECT_EQ(r, (std::vector<double>{4.0, 2.5, 2.5, 5.0, 1.0}));
}

// Hand-computed case with ties (and unsolved runs as +inf):
//   a = {1, 2, 2, 4, inf} (n1 = 5), b = {2, 3, 5, 6, 7, inf} (n2 = 6), n = 11.
//   Sorted: 1a 2a 2a 2b 3b 4a 5b 6b 7b inf_a inf_b; mid-ranks 1, 3, 3, 3, 5, 6, 7, 8,
//   9, 10.5, 10.5. R1 = 1 + 3 + 3 + 6 + 10.5 = 23.5; U1 = R1 - n1 (n1 + 1) / 2 = 23.5 - 15 = 8.5;
//   U2 = 30 - 8.5. (Check by pairs: a=1: 0; a=2: 0.5 each = 1; a=4: 2; a=inf: 5 + 0.5 = 5.5;
//   total 8.5.) Tie groups: t = 3 (the 2s) and t = 2 (the infs): sum(t^3 - t) = 24 + 6 = 30.
//   sigma^2 = n1 n2 / 12 * ((n + 1) - 30 / (n (n - 1))) = 2.5 * (12 - 30 / 110) = 29.3181818...
//   z = -(|8.5 - 15| - 0.5) / sqrt(29.3181818) = -6 / 5.4146267 = -1.1081096
//   p = erfc(|z| / sqrt 2) = 0.2678145.
TEST(Statistics, MannWhitneyNormalApproximationWithTies) {
  const std::vector<double> a{1, 2, 2, 4, kInf};
  const std::vector<double> b{2, 3, 5, 6, 7, kInf};
  const MannWhitneyResult r = mannWhitneyU(a, b);
  EXPECT_FALSE(r.exact);
  EXPECT_DOUBLE_EQ(r.u1, 8.5);
  EXPECT_DOUBLE_EQ(r.u2, 21.5);
  EXPECT_NEAR(r.z, -1.1081096, 1e-6);
  EXPECT_NEAR(r.p, 0.2678145, 1e-6);
  const MannWhitneyResult swapped = mannWhitneyU(b, a);
  EXPECT_DOUBLE_EQ(swapped.u1, 21.5);
  EXPECT_NEAR(swapped.z, 1.1081096, 1e-6);
  EXPECT_NEAR(swapped.p, r.p, 1e-12);
}

// Exact (no ties, small n): a = {1, 4}, b = {2, 3, 5}: U1 = #(a > b) = 0 + 2 = 2, U2 = 4.
// The C(5, 2) = 10 arrangements give U = 0..6 with counts 1, 1, 2, 2, 2, 1, 1, so
// P(U <= 2) = 4 / 10 and p = 2 * 0.4 = 0.8. And a = {1, 2, 3} vs b = {4, 5, 6}: U1 = 0,
// P(U <= 0) = 1 / C(6, 3) = 1 / 20, p = 0.1.
TEST(Statistics, MannWhitneyExactForSmallSamplesWithoutTies) {
  const MannWhitneyResult r = mannWhitneyU(std::vector<double>{1, 4}, std::vector<double>{2, 3, 5});
  EXPECT_TRUE(r.exact);
  EXPECT_DOUBLE_EQ(r.u1, 2.0);
  EXPECT_NEAR(r.p, 0.8, 1e-12);
  const MannWhitneyResult s =
      mannWhitneyU(std::vector<double>{1, 2, 3}, std::vector<double>{4, 5, 6});
  EXPECT_DOUBLE_EQ(s.u1, 0.0);
  EXPECT_NEAR(s.p, 0.1, 1e-12);
}

TEST(Statistics, MannWhitneyDegenerateCases) {
  EXPECT_DOUBLE_EQ(mannWhitneyU(std::vector<double>{}, std::vector<double>{1.0}).p, 1.0);
  // Every run unsolved in both: all ranks tie, no evidence.
  const MannWhitneyResult r =
      mannWhitneyU(std::vector<double>{kInf, kInf}, std::vector<double>{kInf, kInf, kInf});
  EXPECT_DOUBLE_EQ(r.p, 1.0);
  EXPECT_DOUBLE_EQ(r.u1, 3.0);
}

}  // namespace
}  // namespace lesplan::bench
