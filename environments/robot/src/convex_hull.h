#pragma once
/// @file convex_hull.h
/// A small 3-D convex hull for the sphere generator and the point-in-mesh test (internal to
/// lesplan_robot; the robot library does not link CGAL).

#include <Eigen/Core>
#include <array>
#include <vector>

namespace lesplan {

/// The convex hull of a point set: outward-oriented triangles over `points` and one half-space
/// n . x <= d per triangle (|n| = 1).
struct ConvexHull {
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<int, 3>> triangles;
  std::vector<Eigen::Vector3d> normals;
  std::vector<double> offsets;
  /// The largest amount by which an input point exceeds a half-space (rounding; about 1e-10 of
  /// the hull's size): every input point lies within the half-spaces grown by it.
  double slack = 0.0;

  /// min over the half-spaces of d - n . x: the distance from x to the boundary when x is inside
  /// (>= 0), negative outside.
  [[nodiscard]] double depth(const Eigen::Vector3d& x) const;
  /// Whether x lies in every half-space grown by `grow`.
  [[nodiscard]] bool contains(const Eigen::Vector3d& x, double grow) const;
};

/// The hull by the incremental (beneath-beyond) method, O(n h) for n points and h triangles.
/// A point within 1e-10 of the size of the point set beyond the current faces is taken as on the
/// hull. Throws Error when the points do not span a solid (fewer than 4 points that are not
/// coplanar).
[[nodiscard]] ConvexHull convexHull(const std::vector<Eigen::Vector3d>& points);

}  // namespace lesplan
