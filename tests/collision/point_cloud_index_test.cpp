// PointCloudIndex against an exact (double) brute force: random clouds, padding, degenerate and
// skewed clouds, the bounds, and construction errors.
#include "lesplan/collision/point_cloud_index.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "../test_util.h"
#include "lesplan/core/rng.h"

namespace lesplan {
namespace {

struct Cloud {
  std::vector<Eigen::Vector3d> points;
  std::vector<double> radii;
};

Cloud randomCloud(Rng& rng, std::size_t n, double rMin, double rMax) {
  Cloud c;
  for (std::size_t i = 0; i < n; ++i) {
    c.points.emplace_back(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1));
    c.radii.push_back(rng.uniform(rMin, rMax));
  }
  return c;
}

/// The exact (double) brute force, every ball tested; the points are sorted by x only to skip
/// those whose x alone clears the sphere.
class ExactReference final {
 public:
  static constexpr double kBoundary = 1e-4;

  ExactReference(const Cloud& cloud, double padding) {
    for (std::size_t i = 0; i < cloud.points.size(); ++i) {
      balls_.push_back({cloud.points[i], cloud.radii[i] + padding});
      maxRadius_ = std::max(maxRadius_, balls_.back().r);
    }
    std::sort(balls_.begin(), balls_.end(),
              [](const Ball& a, const Ball& b) { return a.p.x() < b.p.x(); });
  }

  /// The exact answer, or nullopt when the sphere's clearance to some ball is within kBoundary of
  /// zero (where float rounding may decide either way).
  [[nodiscard]] std::optional<bool> answer(const Eigen::Vector3d& c, double r) const {
    const double reach = r + maxRadius_ + kBoundary;
    auto it = std::lower_bound(balls_.begin(), balls_.end(), c.x() - reach,
                               [](const Ball& b, double x) { return b.p.x() < x; });
    bool hit = false;
    for (; it != balls_.end() && it->p.x() <= c.x() + reach; ++it) {
      const double s = r + it->r;
      const double d2 = (it->p - c).squaredNorm();
      if (d2 >= (s + kBoundary) * (s + kBoundary)) continue;  // clear by more than the margin
      const double clearance = std::sqrt(d2) - s;
      if (std::abs(clearance) < kBoundary) return std::nullopt;
      hit = hit || clearance < 0;
    }
    return hit;
  }

 private:
  struct Ball {
    Eigen::Vector3d p;
    double r;
  };
  std::vector<Ball> balls_;
  double maxRadius_ = 0;
};

struct Tally {
  int hits = 0, misses = 0, skipped = 0;
};

/// Checks `queries` random spheres (centres in [-1.2, 1.2]^3, radii in [0, rMax)) against the
/// exact answer and the index's own brute force, counting the answers in t.
void compareRandomQueries(const Cloud& cloud, double padding, Rng& rng, int queries, double rMax,
                          Tally& t) {
  const PointCloudIndex index(cloud.points, cloud.radii, padding);
  const ExactReference reference(cloud, padding);
  for (int q = 0; q < queries; ++q) {
    const float x = static_cast<float>(rng.uniform(-1.2, 1.2));
    const float y = static_cast<float>(rng.uniform(-1.2, 1.2));
    const float z = static_cast<float>(rng.uniform(-1.2, 1.2));
    const float r = static_cast<float>(rng.uniform(0, rMax));
    const auto exact = reference.answer(Eigen::Vector3d(x, y, z), r);
    if (!exact) {
      ++t.skipped;
      continue;
    }
    ++(*exact ? t.hits : t.misses);
    ASSERT_EQ(index.intersectsSphere(x, y, z, r), *exact)
        << "query " << q << " at (" << x << ", " << y << ", " << z << ") r " << r;
    if (q % 4 == 0) {
      ASSERT_EQ(index.intersectsSphereBruteForce(x, y, z, r), *exact) << "query " << q;
    }
  }
}

TEST(PointCloudIndex, MatchesBruteForceOnARandomCloud) {
  Rng rng(20240611);
  const Cloud cloud = randomCloud(rng, 20000, 0.002, 0.03);
  Tally t;
  compareRandomQueries(cloud, 0.0, rng, 100000, 0.06, t);
  // Both answers are well represented; few queries lie on a boundary.
  EXPECT_GT(t.hits, 20000) << t.hits;
  EXPECT_GT(t.misses, 20000) << t.misses;
  EXPECT_LT(t.skipped, 2000) << t.skipped;
}

TEST(PointCloudIndex, PaddingGrowsEveryRadius) {
  Rng rng(7);
  const Cloud cloud = randomCloud(rng, 3000, 0.01, 0.02);
  Tally t;
  compareRandomQueries(cloud, 0.05, rng, 20000, 0.05, t);
  EXPECT_GT(t.hits, 2000);
  EXPECT_GT(t.misses, 2000);
  const PointCloudIndex index(cloud.points, cloud.radii, 0.05);
  EXPECT_NEAR(index.maxRadius(), 0.07, 1e-3);
}

TEST(PointCloudIndex, EmptyCloud) {
  const PointCloudIndex index(PointCloud{}, 0.1);
  EXPECT_EQ(index.numPoints(), 0u);
  EXPECT_EQ(index.maxRadius(), 0.0f);
  EXPECT_FALSE(index.intersectsSphere(0, 0, 0, 1e6f));
  EXPECT_FALSE(index.intersectsSphereBruteForce(0, 0, 0, 1e6f));
  EXPECT_GT(index.lower().x(), index.upper().x());  // an empty box
}

TEST(PointCloudIndex, SinglePointAndTouching) {
  const PointCloudIndex index({Eigen::Vector3d(1, 2, 3)}, {0.5});
  EXPECT_EQ(index.numPoints(), 1u);
  EXPECT_EQ(index.maxRadius(), 0.5f);
  EXPECT_TRUE(index.intersectsSphere(1, 2, 3, 0));  // the centre, radius 0: inside the ball
  EXPECT_FALSE(index.intersectsSphere(1, 2, 3.9f, 0.39f));
  EXPECT_TRUE(index.intersectsSphere(1, 2, 3.9f, 0.41f));
  EXPECT_FALSE(index.intersectsSphere(1, 2, 4, 0.5f));  // touching (exact in float) is free
  EXPECT_TRUE(index.intersectsSphere(1, 2, 4, 0.5001f));
  EXPECT_EQ(index.lower(), Eigen::Vector3f(0.5f, 1.5f, 2.5f));
  EXPECT_EQ(index.upper(), Eigen::Vector3f(1.5f, 2.5f, 3.5f));
}

TEST(PointCloudIndex, PointsOnOnePlaneAndDuplicates) {
  Rng rng(3);
  Cloud cloud;
  for (int i = 0; i < 5000; ++i) {
    cloud.points.emplace_back(rng.uniform(-1, 1), rng.uniform(-1, 1), 0.25);
    cloud.radii.push_back(rng.uniform(0.001, 0.02));
  }
  for (int i = 0; i < 100; ++i) {  // one point a hundred times
    cloud.points.emplace_back(0.5, 0.5, 0.25);
    cloud.radii.push_back(0.01);
  }
  Tally t;
  compareRandomQueries(cloud, 0.0, rng, 20000, 0.3, t);
  EXPECT_GT(t.hits, 1000);
  EXPECT_GT(t.misses, 1000);
  const PointCloudIndex index(cloud.points, cloud.radii);
  EXPECT_TRUE(index.intersectsSphere(0.5f, 0.5f, 0.25f, 0.001f));
  EXPECT_LE(index.lower().z(), 0.25f - 0.001f);
  EXPECT_GE(index.lower().z(), 0.25f - 0.02f);
  EXPECT_GE(index.upper().z(), 0.25f + 0.001f);
}

TEST(PointCloudIndex, OneHugeRadiusAmongTinyOnes) {
  Rng rng(11);
  Cloud cloud = randomCloud(rng, 10000, 0.0005, 0.001);
  cloud.points.emplace_back(0.9, -0.9, 0.9);
  cloud.radii.push_back(1.0);
  Tally t;
  compareRandomQueries(cloud, 0.0, rng, 20000, 0.01, t);
  EXPECT_GT(t.hits, 1000);
  EXPECT_GT(t.misses, 1000);
  const PointCloudIndex index(cloud.points, cloud.radii);
  EXPECT_EQ(index.maxRadius(), 1.0f);
  EXPECT_TRUE(index.intersectsSphere(0.5f, -0.5f, 0.5f, 0.0f));  // 0.69 from the huge ball's centre
  EXPECT_FLOAT_EQ(index.upper().x(), 1.9f);
  EXPECT_FLOAT_EQ(index.lower().y(), -1.9f);
}

TEST(PointCloudIndex, BoundsContainEveryBall) {
  Rng rng(5);
  const Cloud cloud = randomCloud(rng, 1000, 0.01, 0.1);
  const PointCloudIndex index(cloud.points, cloud.radii, 0.02);
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    lo = lo.cwiseMin((cloud.points[i].array() - cloud.radii[i] - 0.02).matrix());
    hi = hi.cwiseMax((cloud.points[i].array() + cloud.radii[i] + 0.02).matrix());
  }
  for (int d = 0; d < 3; ++d) {
    EXPECT_LE(index.lower()[d], lo[d] + 1e-6);
    EXPECT_NEAR(index.lower()[d], lo[d], 1e-6);
    EXPECT_GE(index.upper()[d], hi[d] - 1e-6);
    EXPECT_NEAR(index.upper()[d], hi[d], 1e-6);
  }
}

TEST(PointCloudIndex, ConstructionErrors) {
  using testing::errorOf;
  const std::vector<Eigen::Vector3d> one{Eigen::Vector3d::Zero()};
  EXPECT_NE(errorOf([&] { (void)PointCloudIndex(one, {}); }).find("1 points but 0 radii"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { (void)PointCloudIndex(one, {0.0}); }).find("radius 0 must be"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { (void)PointCloudIndex(one, {0.1}, -1); }).find("padding"),
            std::string::npos);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(errorOf([&] {
              (void)PointCloudIndex({Eigen::Vector3d(0, nan, 0)}, {0.1});
            }).find("point 0 is not finite"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { (void)PointCloudIndex(one, {nan}); }).find("radius 0"),
            std::string::npos);
}

}  // namespace
}  // namespace lesplan
