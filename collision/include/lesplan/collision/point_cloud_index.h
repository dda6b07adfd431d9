#pragma once
/// @file point_cloud_index.h
/// A static index over a point cloud's balls answering "does this sphere overlap any of them?",
/// built once for the many sphere queries of a sphere-robot collision backend.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "lesplan/robot/scene.h"

namespace lesplan {

/// The balls B_i = {p : |p - p_i| < r_i + padding} of a point cloud, in a bounding-volume
/// hierarchy (a k-d tree of median splits along the longest axis of the points, each node bounded
/// by the box of its balls, so that a few large radii among small ones only widen the boxes on
/// their own root paths). Storage is float32, structure of arrays; leaves hold 8 point slots
/// (padded with unreachable points), tested without branches.
///
/// Query contract (intersectsSphere): true iff some i has |c - p_i| < r + r_i + padding. Touching
/// (equality) is free, as in Bullet's "zero depth is valid". A query allocates nothing, descends
/// the nearer child first and stops at the first overlapping ball; its cost is O(log n + k) node
/// visits for k balls near the sphere, worst case O(n). Building costs O(n log n) time and
/// O(n) memory (about 16 bytes a point slot plus 32 bytes a node, 8 points a leaf).
///
/// Float tolerance: points, radii and the query are rounded to float32 and tested in float32. The
/// answer equals the exact one except possibly when the sphere's clearance |c - p_i| - (r + r_i)
/// to some ball is within about 8 * 2^-24 * (|c| + |p_i| + r + r_i) (max norms) of zero: under a
/// micrometre in a workspace of a few metres. Box culling is conservative (bounds rounded
/// outwards), so it never adds to this.
///
/// Immutable after construction: queries may run concurrently from several threads.
class PointCloudIndex final {
 public:
  /// Indexes points[i] with radius radii[i] + padding. Throws Error unless the sizes match, every
  /// coordinate is finite, padding >= 0 and every radii[i] + padding is finite and > 0 (and
  /// representable as a float). An empty cloud is valid (no query intersects it).
  PointCloudIndex(const std::vector<Eigen::Vector3d>& points, const std::vector<double>& radii,
                  double padding = 0.0);
  /// The cloud's points and radii, padded.
  explicit PointCloudIndex(const PointCloud& cloud, double padding = 0.0)
      : PointCloudIndex(cloud.points, cloud.radii, padding) {}

  /// Whether the open ball of centre (x, y, z) and radius r overlaps some padded ball of the cloud
  /// (see the class comment). Requires finite coordinates and r >= 0; a NaN query returns false.
  [[nodiscard]] bool intersectsSphere(float x, float y, float z, float r) const;

  /// Whether any i has |c - p_i| < r + r_i + padding, by testing every point (the reference the
  /// index is tested and benchmarked against; same float arithmetic and early exit).
  [[nodiscard]] bool intersectsSphereBruteForce(float x, float y, float z, float r) const;

  [[nodiscard]] std::size_t numPoints() const { return numPoints_; }
  /// The largest padded radius (0 for an empty cloud).
  [[nodiscard]] float maxRadius() const { return maxRadius_; }
  /// The box of all padded balls: a sphere of radius r whose box misses [lower - r, upper + r]
  /// intersects nothing. For an empty cloud lower = +inf and upper = -inf (an empty box).
  [[nodiscard]] const Eigen::Vector3f& lower() const { return lower_; }
  [[nodiscard]] const Eigen::Vector3f& upper() const { return upper_; }

 private:
  static constexpr std::uint32_t kLeafSize = 8;

  /// An inflated box; a leaf when count > 0 (slots [first, first + kLeafSize) of the arrays, of
  /// which `count` are points), otherwise the children are nodes first and first + 1.
  struct Node {
    float lo[3];
    float hi[3];
    std::uint32_t first;
    std::uint32_t count;
  };

  struct BuildInput;  ///< the points, their padded float radii and the point order
  /// Makes node `node` the root of a subtree over the points order[begin, end), end > begin.
  void build(std::uint32_t node, BuildInput& in, std::uint32_t begin, std::uint32_t end);
  void makeLeaf(std::uint32_t node, const BuildInput& in, std::uint32_t begin, std::uint32_t end);
  /// 4 x the squared distance from (x, y, z) to the centre of the node's box.
  [[nodiscard]] static float centreDistance2(const Node& node, float x, float y, float z);
  [[nodiscard]] bool leafHits(const Node& leaf, float x, float y, float z, float r) const;

  std::vector<Node> nodes_;
  std::vector<float> x_, y_, z_, r_;  ///< point slots, leaf by leaf
  std::size_t numPoints_ = 0;
  float maxRadius_ = 0;
  Eigen::Vector3f lower_, upper_;
};

}  // namespace lesplan
