#include "bench_lib/statistics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace lesplan::bench {

double quantile(std::span<const double> values, double q) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> v(values.begin(), values.end());
  std::sort(v.begin(), v.end());
  const double h = (static_cast<double>(v.size()) - 1.0) * std::clamp(q, 0.0, 1.0);
  const std::size_t lo = static_cast<std::size_t>(std::floor(h));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  const double frac = h - static_cast<double>(lo);
  if (frac == 0.0 || v[lo] == v[hi]) return v[lo];
  if (std::isinf(v[hi])) return v[hi];
  return v[lo] + frac * (v[hi] - v[lo]);
}

double median(std::span<const double> values) { return quantile(values, 0.5); }

std::vector<double> midRanks(std::span<const double> values) {
  std::vector<std::size_t> order(values.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(),
            [&](std::size_t i, std::size_t j) { return values[i] < values[j]; });
  std::vector<double> ranks(values.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j + 1 < order.size() && values[order[j + 1]] == values[order[i]]) ++j;
    const double rank = (static_cast<double>(i) + static_cast<double>(j)) / 2.0 + 1.0;
    for (std::size_t k = i; k <= j; ++k) ranks[order[k]] = rank;
    i = j + 1;
  }
  return ranks;
}

namespace {

/// P(U <= u) under H0 without ties: counts of arrangements by U, by the recurrence
/// N(n1, n2, u) = N(n1 - 1, n2, u - n2) + N(n1, n2 - 1, u).
double exactCdf(int n1, int n2, int u) {
  const int maxU = n1 * n2;
  // table[i][j][k]: arrangements of i a's and j b's with U = k.
  std::vector<std::vector<std::vector<double>>> table(
      n1 + 1, std::vector<std::vector<double>>(n2 + 1, std::vector<double>(maxU + 1, 0.0)));
  for (int i = 0; i <= n1; ++i) {
    for (int j = 0; j <= n2; ++j) {
      if (i == 0 || j == 0) {
        table[i][j][0] = 1.0;
        continue;
      }
      for (int k = 0; k <= i * j; ++k) {
        const double withA = k >= j ? table[i - 1][j][k - j] : 0.0;  // largest is an a: beats j b's
        table[i][j][k] = withA + table[i][j - 1][k];
      }
    }
  }
  double below = 0.0;
  double total = 0.0;
  for (int k = 0; k <= maxU; ++k) {
    total += table[n1][n2][k];
    if (k <= u) below += table[n1][n2][k];
  }
  return below / total;
}

bool hasTies(std::span<const double> a, std::span<const double> b) {
  std::vector<double> all(a.begin(), a.end());
  all.insert(all.end(), b.begin(), b.end());
  std::sort(all.begin(), all.end());
  return std::adjacent_find(all.begin(), all.end()) != all.end();
}

}  // namespace

MannWhitneyResult mannWhitneyU(std::span<const double> a, std::span<const double> b) {
  MannWhitneyResult r;
  const double n1 = static_cast<double>(a.size());
  const double n2 = static_cast<double>(b.size());
  if (a.empty() || b.empty()) return r;
  std::vector<double> all(a.begin(), a.end());
  all.insert(all.end(), b.begin(), b.end());
  const std::vector<double> ranks = midRanks(all);
  const double r1 =
      std::accumulate(ranks.begin(), ranks.begin() + static_cast<long>(a.size()), 0.0);
  r.u1 = r1 - n1 * (n1 + 1.0) / 2.0;
  r.u2 = n1 * n2 - r.u1;
  const double n = n1 + n2;
  if (!hasTies(a, b) && a.size() + b.size() <= 20) {
    r.exact = true;
    const int uMin = static_cast<int>(std::lround(std::min(r.u1, r.u2)));
    r.p =
        std::min(1.0, 2.0 * exactCdf(static_cast<int>(a.size()), static_cast<int>(b.size()), uMin));
    return r;
  }
  std::vector<double> sorted = all;
  std::sort(sorted.begin(), sorted.end());
  double tieSum = 0.0;
  for (std::size_t i = 0; i < sorted.size();) {
    std::size_t j = i;
    while (j < sorted.size() && sorted[j] == sorted[i]) ++j;
    const double t = static_cast<double>(j - i);
    tieSum += t * t * t - t;
    i = j;
  }
  const double variance = n1 * n2 / 12.0 * ((n + 1.0) - tieSum / (n * (n - 1.0)));
  if (!(variance > 0.0)) return r;  // every value ties: no evidence either way
  const double deviation = std::max(0.0, std::abs(r.u1 - n1 * n2 / 2.0) - 0.5);
  r.z = (r.u1 >= n1 * n2 / 2.0 ? deviation : -deviation) / std::sqrt(variance);
  r.p = std::min(1.0, std::erfc(std::abs(r.z) / std::sqrt(2.0)));
  return r;
}

}  // namespace lesplan::bench
