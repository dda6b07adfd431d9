// Tests of PotentialCostmapObjective: closed-form edge costs against an independent fine
// quadrature, closed-form gradients against finite differences of the closed-form cost, and the
// numerical switch. Reference: Joshi, Hutchinson & Tsiotras, LES, Section "Numerical experiments".

#include "lesplan/environments/potential_costmap.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "lesplan/environments/potential_environments.h"

namespace lesplan {
namespace {

std::string scientific(double x) {
  std::ostringstream out;
  out << std::scientific << x;
  return out.str();
}

/// The test's own state cost, independent of the implementation.
double referenceStateCost(const PaperPotentialMap& map, const State& x, double amplitude = 9.0) {
  double sum = 0.0;
  for (const State& c : map.centres) sum += std::exp(-(x - c).squaredNorm() / map.width);
  return 1.0 + amplitude * sum;
}

/// Composite Simpson's rule on the segment with sub-intervals of at most 1e-3 in arc length,
/// accumulated in long double. Error bound: L h^4 max|C''''| / 180 with |C''''| <= 9 * 12 / w^2,
/// i.e. < 1e-12 L: far below the 1e-8 tolerance (the cost is >= L).
double referenceEdgeCost(const PaperPotentialMap& map, const State& u, const State& v) {
  const double length = (v - u).norm();
  if (length == 0.0) return 0.0;
  long n = std::max<long>(2, static_cast<long>(std::ceil(length / 1e-3)));
  if (n % 2 != 0) ++n;
  const double h = 1.0 / static_cast<double>(n);
  long double sum = 0.0L;
  State x(u.size());
  for (long k = 0; k <= n; ++k) {
    const double s = static_cast<double>(k) * h;
    x = u + s * (v - u);
    const double f = referenceStateCost(map, x);
    const long double weight = (k == 0 || k == n) ? 1.0L : (k % 2 == 1 ? 4.0L : 2.0L);
    sum += weight * f;
  }
  return static_cast<double>(static_cast<long double>(length) * sum * h / 3.0L);
}

State randomDirection(std::mt19937_64& rng, int d) {
  std::normal_distribution<double> normal;
  State dir(d);
  for (int j = 0; j < d; ++j) dir[j] = normal(rng);
  return dir.normalized();
}

State randomPoint(std::mt19937_64& rng, int d) {
  std::uniform_real_distribution<double> uniform(0.0, 10.0);
  State x(d);
  for (int j = 0; j < d; ++j) x[j] = uniform(rng);
  return x;
}

struct Edge {
  State u, v;
  std::string kind;
};

/// Very short edges, edges of about eta, long random edges, edges through or near centres, and
/// edges around the Gauss-Legendre / erf switch (L / sqrt(w) = 0.1).
std::vector<Edge> testEdges(const PaperPotentialMap& map, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int d = map.dimension;
  std::vector<Edge> edges;
  for (int i = 0; i < 100; ++i) {
    const State u = randomPoint(rng, d);
    const double length = std::pow(10.0, -7.0 + 5.0 * unit(rng));  // 1e-7 .. 1e-2
    edges.push_back({u, u + length * randomDirection(rng, d), "short"});
  }
  for (int i = 0; i < 100; ++i) {
    const State u = randomPoint(rng, d);
    const double length = map.eta * (0.5 + unit(rng));
    edges.push_back({u, u + length * randomDirection(rng, d), "eta"});
  }
  for (int i = 0; i < 100; ++i) {
    edges.push_back({randomPoint(rng, d), randomPoint(rng, d), "long"});
  }
  for (int i = 0; i < 100; ++i) {
    const State& c = map.centres[static_cast<std::size_t>(i) % map.centres.size()];
    const State dir = randomDirection(rng, d);
    const State offset = (i % 2 == 0 ? 0.0 : 0.5 * unit(rng)) * randomDirection(rng, d);
    const double before = 0.05 + 4.0 * unit(rng);
    const double after = 0.05 + 4.0 * unit(rng);
    edges.push_back({c + offset - before * dir, c + offset + after * dir, "centre"});
  }
  for (int i = 0; i < 40; ++i) {
    const State u = randomPoint(rng, d);
    const double length = 0.1 * std::sqrt(map.width) * (1.0 + (unit(rng) - 0.5) * 1e-3);
    edges.push_back({u, u + length * randomDirection(rng, d), "switch"});
  }
  return edges;
}

PotentialCostmapOptions paperOptions(const PaperPotentialMap& map, bool closedForm = true) {
  PotentialCostmapOptions options;
  options.centres = map.centres;
  options.width = map.width;
  options.amplitude = 9.0;
  options.closedForm = closedForm;
  return options;
}

class PotentialMapTest : public ::testing::TestWithParam<int> {
 protected:
  const PaperPotentialMap& map() const {
    return paperPotentialMaps()[static_cast<std::size_t>(GetParam())];
  }
};

TEST_P(PotentialMapTest, StateCostMatchesFormulaAndIsAtLeastOne) {
  const PotentialCostmapObjective objective(map().dimension, paperOptions(map()));
  EXPECT_EQ(objective.minStateCost(), 1.0);
  std::mt19937_64 rng(7);
  for (int i = 0; i < 1000; ++i) {
    const State x = randomPoint(rng, map().dimension);
    const double cost = objective.stateCost(x);
    EXPECT_GE(cost, 1.0);
    EXPECT_NEAR(cost, referenceStateCost(map(), x), 1e-14 * cost);
  }
  for (const State& c : map().centres) EXPECT_GE(objective.stateCost(c), 10.0);
  // Far away: C -> 1 from above.
  EXPECT_GE(objective.stateCost(State::Constant(map().dimension, 1e3)), 1.0);
}

TEST_P(PotentialMapTest, ClosedFormEdgeCostMatchesFineQuadrature) {
  const PotentialCostmapObjective objective(map().dimension, paperOptions(map()));
  double worst = 0.0;
  for (const Edge& e : testEdges(map(), 11 + GetParam())) {
    const double exact = objective.edgeCost(e.u, e.v);
    const double reference = referenceEdgeCost(map(), e.u, e.v);
    const double relative = std::abs(exact - reference) / reference;
    worst = std::max(worst, relative);
    EXPECT_LE(relative, 1e-8) << e.kind << " edge of length " << (e.v - e.u).norm();
    EXPECT_EQ(exact, objective.edgeCost(e.v, e.u)) << "asymmetric " << e.kind;
    EXPECT_GE(exact, objective.heuristic(e.u, e.v) * (1.0 - 1e-15));
  }
  RecordProperty("worst_relative_error", scientific(worst));
}

TEST_P(PotentialMapTest, ZeroLengthEdge) {
  const PotentialCostmapObjective objective(map().dimension, paperOptions(map()));
  const State u = State::Constant(map().dimension, 3.0);
  EXPECT_EQ(objective.edgeCost(u, u), 0.0);
  State g = State::Constant(map().dimension, 42.0);
  objective.edgeCostGradient(u, u, EdgeEnd::kTo, g);
  EXPECT_TRUE(g.isZero(0.0));
  objective.edgeCostGradient(u, u, EdgeEnd::kFrom, g);
  EXPECT_TRUE(g.isZero(0.0));
}

/// Five-point central difference of the closed-form cost along coordinate j of one endpoint.
/// Error: truncation h^4 |c^(5)| / 30 plus rounding ~1.5 eps |c| / h. With h ~ min(1e-3, L/1000):
/// long edges give < ~1e-10 (|c| <= ~100, |c^(5)| <= ~1e3), short edges (where the norm ||v-u||
/// has derivatives ~ L^-4) give ~1e-12 relative. The gradient's norm is >= 1 (its component along
/// the edge is C(endpoint) >= 1), so a 1e-8 relative tolerance has a margin of 100 or more.
double finiteDifference(const Objective& objective, const State& u, const State& v, EdgeEnd end,
                        int j, double h) {
  auto cost = [&](double t) {
    State a = u, b = v;
    (end == EdgeEnd::kFrom ? a : b)[j] += t;
    return objective.edgeCost(a, b);
  };
  return (-cost(2 * h) + 8 * cost(h) - 8 * cost(-h) + cost(-2 * h)) / (12 * h);
}

TEST_P(PotentialMapTest, ClosedFormGradientMatchesFiniteDifferences) {
  const PotentialCostmapObjective objective(map().dimension, paperOptions(map()));
  EXPECT_TRUE(objective.hasAnalyticGradient());
  const int d = map().dimension;
  State gradient(d), numeric(d);
  double worst = 0.0;
  for (const Edge& e : testEdges(map(), 23 + GetParam())) {
    const double length = (e.v - e.u).norm();
    // A power of two, so that x +- h and x +- 2h are exact (|x| < 16): the step is the one taken.
    const double h = std::ldexp(1.0, std::ilogb(std::min(1e-3, 1e-3 * length)));
    for (EdgeEnd end : {EdgeEnd::kFrom, EdgeEnd::kTo}) {
      objective.edgeCostGradient(e.u, e.v, end, gradient);
      for (int j = 0; j < d; ++j) numeric[j] = finiteDifference(objective, e.u, e.v, end, j, h);
      const double relative = (gradient - numeric).norm() / gradient.norm();
      worst = std::max(worst, relative);
      EXPECT_LE(relative, 1e-8) << e.kind << " edge of length " << length << ", end "
                                << (end == EdgeEnd::kFrom ? "from" : "to");
    }
  }
  RecordProperty("worst_relative_error", scientific(worst));
}

// The AVX2 path (four centres at a time, libmvec) against the scalar closed forms: the same
// values up to a few ulp per term.
TEST_P(PotentialMapTest, VectorizedClosedFormsAgreeWithScalar) {
  PotentialCostmapOptions scalarOptions = paperOptions(map());
  scalarOptions.vectorized = false;
  const PotentialCostmapObjective vector(map().dimension, paperOptions(map()));
  const PotentialCostmapObjective scalar(map().dimension, scalarOptions);
  if (!vector.vectorized()) GTEST_SKIP() << "this CPU has no AVX2 and FMA: no vector path";
  EXPECT_FALSE(scalar.vectorized());
  const int d = map().dimension;
  State gv(d), gs(d);
  int edges = 0;
  for (const Edge& e : testEdges(map(), 41 + GetParam())) {
    const double cv = vector.edgeCost(e.u, e.v);
    const double cs = scalar.edgeCost(e.u, e.v);
    EXPECT_NEAR(cv, cs, 1e-13 * cs) << e.kind << " edge of length " << (e.v - e.u).norm();
    EXPECT_EQ(cv, vector.edgeCost(e.v, e.u)) << "asymmetric " << e.kind;
    for (EdgeEnd end : {EdgeEnd::kFrom, EdgeEnd::kTo}) {
      vector.edgeCostGradient(e.u, e.v, end, gv);
      scalar.edgeCostGradient(e.u, e.v, end, gs);
      EXPECT_LE((gv - gs).norm(), 1e-12 * gs.norm()) << e.kind;
    }
    ++edges;
  }
  EXPECT_GT(edges, 100);
}

// The vector path pads the last block of centres; the padding must contribute nothing wherever
// the map lies (here five centres, so three padding lanes, around (0, 0, 0) and around 1e6).
TEST(PotentialCostmapObjective, VectorizedPaddingIsInert) {
  for (const double origin : {0.0, 1e6}) {
    PotentialCostmapOptions options;
    for (int i = 0; i < 5; ++i) options.centres.push_back(State::Constant(3, origin + i));
    options.width = 2.0;
    PotentialCostmapOptions scalarOptions = options;
    scalarOptions.vectorized = false;
    const PotentialCostmapObjective vector(3, options);
    const PotentialCostmapObjective scalar(3, scalarOptions);
    if (!vector.vectorized()) GTEST_SKIP() << "this CPU has no AVX2 and FMA: no vector path";
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> unit(-1.0, 6.0);
    State gv(3), gs(3);
    for (int k = 0; k < 200; ++k) {
      State u(3), v(3);
      for (int j = 0; j < 3; ++j) {
        u[j] = origin + unit(rng);
        v[j] = origin + unit(rng);
      }
      const double cs = scalar.edgeCost(u, v);
      EXPECT_NEAR(vector.edgeCost(u, v), cs, 1e-13 * cs) << "origin " << origin;
      vector.edgeCostGradient(u, v, EdgeEnd::kTo, gv);
      scalar.edgeCostGradient(u, v, EdgeEnd::kTo, gs);
      EXPECT_LE((gv - gs).norm(), 1e-12 * gs.norm()) << "origin " << origin;
    }
  }
}

TEST_P(PotentialMapTest, GradientAlongTheEdgeIsTheEndpointStateCost) {
  // d c / d L at the far end is C(v); moving the start along the edge removes C(u) per unit.
  const PotentialCostmapObjective objective(map().dimension, paperOptions(map()));
  State gradient(map().dimension);
  for (const Edge& e : testEdges(map(), 31 + GetParam())) {
    const State dir = (e.v - e.u).normalized();
    objective.edgeCostGradient(e.u, e.v, EdgeEnd::kTo, gradient);
    const double cv = objective.stateCost(e.v);
    EXPECT_NEAR(gradient.dot(dir), cv, 1e-12 * cv) << e.kind;
    objective.edgeCostGradient(e.u, e.v, EdgeEnd::kFrom, gradient);
    const double cu = objective.stateCost(e.u);
    EXPECT_NEAR(gradient.dot(dir), -cu, 1e-12 * cu) << e.kind;
  }
}

TEST_P(PotentialMapTest, NumericalSwitchUsesTheBaseRules) {
  const PotentialCostmapObjective exact(map().dimension, paperOptions(map(), true));
  const PotentialCostmapObjective numerical(map().dimension, paperOptions(map(), false));
  EXPECT_FALSE(numerical.hasAnalyticGradient());
  const int d = map().dimension;
  State g1(d), g2(d), g3(d);
  std::mt19937_64 rng(5);
  for (int i = 0; i < 50; ++i) {
    const State u = randomPoint(rng, d);
    const State v = u + map().eta * randomDirection(rng, d);
    const double value = numerical.edgeCost(u, v);
    EXPECT_EQ(value, numerical.numericalEdgeCost(u, v));
    // Simpson with sub-intervals <= 0.01: error <= L 1e-8 * 108 / 180 / w^2: about 1e-8 relative.
    EXPECT_NEAR(value, exact.edgeCost(u, v), 1e-7 * value);
    for (EdgeEnd end : {EdgeEnd::kFrom, EdgeEnd::kTo}) {
      numerical.edgeCostGradient(u, v, end, g1);
      numerical.numericalEdgeCostGradient(u, v, end, g2);
      EXPECT_EQ(g1, g2);
      exact.edgeCostGradient(u, v, end, g3);
      // Central differences with step 1e-5 of the Simpson cost: ~1e-6 (rounding/step).
      EXPECT_LE((g1 - g3).norm(), 1e-5 * g3.norm());
    }
  }
}

INSTANTIATE_TEST_SUITE_P(PaperMaps, PotentialMapTest, ::testing::Values(0, 1, 2),
                         [](const ::testing::TestParamInfo<int>& info) {
                           return std::string("d") + std::to_string(2 * (info.param + 1));
                         });

TEST(PotentialCostmapObjective, RejectsBadOptions) {
  PotentialCostmapOptions options;
  options.centres = {State::Zero(2)};
  options.width = 0.0;
  EXPECT_THROW(PotentialCostmapObjective(2, options), Error);
  options.width = std::nan("");
  EXPECT_THROW(PotentialCostmapObjective(2, options), Error);
  options.width = 1.0;
  options.amplitude = -1.0;
  EXPECT_THROW(PotentialCostmapObjective(2, options), Error);
  options.amplitude = 9.0;
  options.centres = {State::Zero(3)};
  EXPECT_THROW(PotentialCostmapObjective(2, options), Error);
  options.centres = {State::Constant(2, std::numeric_limits<double>::infinity())};
  EXPECT_THROW(PotentialCostmapObjective(2, options), Error);
  options.centres = {};
  const PotentialCostmapObjective flat(2, options);  // no centres: path length
  EXPECT_DOUBLE_EQ(flat.edgeCost(State::Zero(2), State::Constant(2, 1.0)), std::sqrt(2.0));
}

TEST(PotentialCostmapObjective, ExtremeParameters) {
  // Very narrow and very wide Gaussians, against the reference quadrature with w scaled.
  for (double width : {0.05, 30.0}) {
    PaperPotentialMap map = paperPotentialMaps()[0];
    map.width = width;
    PotentialCostmapOptions options = paperOptions(map);
    const PotentialCostmapObjective objective(2, options);
    for (const Edge& e : testEdges(map, 99)) {
      const double exact = objective.edgeCost(e.u, e.v);
      const double reference = referenceEdgeCost(map, e.u, e.v);
      // For w = 0.05 the fourth derivative is 400 x larger: Simpson with h = 1e-3 is ~1e-10.
      EXPECT_LE(std::abs(exact - reference), 1e-8 * reference) << e.kind << " w=" << width;
    }
  }
}

}  // namespace
}  // namespace lesplan
