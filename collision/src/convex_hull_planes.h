#pragma once
/// @file convex_hull_planes.h
/// The face planes of a point set's convex hull (CGAL), for the `spheres` backend's polytopes.

#include <Eigen/Core>
#include <optional>
#include <vector>

namespace lesplan {

/// Planes (n, d), |n| = 1, with hull = {x : n.x <= d for every plane}; nullopt when the points
/// do not span a volume (fewer than four points off one plane). Coplanar neighbouring facets
/// give repeated planes, which are merged. Reference: CGAL's convex_hull_3 (quickhull).
[[nodiscard]] std::optional<std::vector<Eigen::Vector4d>> convexHullPlanes(
    const std::vector<Eigen::Vector3d>& points);

}  // namespace lesplan
