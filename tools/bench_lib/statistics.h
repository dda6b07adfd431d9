#pragma once
/// @file statistics.h
/// Order statistics and the two-sided Mann-Whitney U test. +infinity is a valid value (an
/// unsolved run's cost): it ranks above every finite value and ties with other infinities.

#include <span>
#include <vector>

namespace lesplan::bench {

/// The q-quantile (0 <= q <= 1) with linear interpolation between order statistics (R's type 7,
/// numpy's default); NaN for an empty sample; +inf when the interpolation touches +inf.
[[nodiscard]] double quantile(std::span<const double> values, double q);
[[nodiscard]] double median(std::span<const double> values);

struct MannWhitneyResult {
  double u1 = 0.0;  // U of the first sample: pairs (a, b) with a > b, plus half the ties
  double u2 = 0.0;  // n1 n2 - u1
  double z = 0.0;   // normal approximation with tie and continuity correction (0 when exact)
  double p = 1.0;   // two-sided p-value
  bool exact = false;
};

/// Two-sided Mann-Whitney U test of samples a and b. Ranks use mid-ranks for ties. The p-value
/// is exact (the permutation distribution of U) when there are no ties and n1 + n2 <= 20;
/// otherwise the normal approximation with tie correction
///   sigma^2 = n1 n2 / 12 * ((n + 1) - sum(t^3 - t) / (n (n - 1)))
/// and continuity correction |U1 - n1 n2 / 2| - 1/2. p = 1 when either sample is empty or all
/// values tie.
[[nodiscard]] MannWhitneyResult mannWhitneyU(std::span<const double> a, std::span<const double> b);

/// Mid-ranks (1-based) of the values, in their order.
[[nodiscard]] std::vector<double> midRanks(std::span<const double> values);

}  // namespace lesplan::bench
