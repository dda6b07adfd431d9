#include "lesplan/core/nearest_neighbors.h"

#include <gtest/gtest.h>

#include "lesplan/core/rng.h"

namespace lesplan {
namespace {

class NearestNeighborsOracle : public ::testing::TestWithParam<int> {};

TEST_P(NearestNeighborsOracle, KdTreeMatchesBruteForce) {
  const int d = GetParam();
  Rng rng(100 + d);
  ConnectivityGraph graph(d);
  BruteForceNearestNeighbors brute(graph);
  auto kd = makeKdTreeNearestNeighbors(graph);
  State x(d);
  std::vector<VertexId> a, b;
  for (int i = 0; i < 1500; ++i) {
    for (int k = 0; k < d; ++k) x[k] = rng.uniform(-1.0, 1.0);
    const VertexId v = graph.addVertex(x);
    brute.add(v);
    kd->add(v);
    if (i % 37 != 0) continue;
    // Queries interleaved with insertions (the planner's pattern).
    for (int q = 0; q < 5; ++q) {
      for (int k = 0; k < d; ++k) x[k] = rng.uniform(-1.2, 1.2);
      EXPECT_EQ(brute.nearest(x), kd->nearest(x));
      const std::size_t kk = 1 + rng.uniformIndex(20);
      brute.nearestK(x, kk, a);
      kd->nearestK(x, kk, b);
      EXPECT_EQ(a, b) << "k = " << kk;
      const double r = rng.uniform(0.0, 0.2 * std::sqrt(d));
      brute.withinRadius(x, r, a);
      kd->withinRadius(x, r, b);
      EXPECT_EQ(a, b) << "r = " << r;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Dimensions, NearestNeighborsOracle,
                         ::testing::Values(1, 2, 3, 6, 7, 14, 16));

TEST(NearestNeighbors, EmptyAndBoundaryCases) {
  ConnectivityGraph graph(2);
  auto kd = makeKdTreeNearestNeighbors(graph);
  std::vector<VertexId> out{VertexId(3)};
  EXPECT_FALSE(kd->nearest(State::Zero(2)).valid());
  kd->withinRadius(State::Zero(2), 1.0, out);
  EXPECT_TRUE(out.empty());
  kd->add(graph.addVertex(State::Zero(2)));
  kd->add(graph.addVertex(State::Constant(2, 1.0)));
  kd->nearestK(State::Zero(2), 10, out);
  EXPECT_EQ(out.size(), 2u);
  kd->withinRadius(State::Zero(2), std::sqrt(2.0), out);  // a point exactly on the radius counts
  EXPECT_EQ(out.size(), 2u);
}

}  // namespace
}  // namespace lesplan
