#include "convex_hull_planes.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/convex_hull_3.h>

#include <Eigen/Geometry>
#include <cmath>

namespace lesplan {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Polyhedron = CGAL::Polyhedron_3<Kernel>;

Eigen::Vector3d toEigen(const Point& p) { return {p.x(), p.y(), p.z()}; }

/// Appends the plane of a facet unless an equal one (within 1e-9) is there already.
void addPlane(const Eigen::Vector4d& plane, std::vector<Eigen::Vector4d>& planes) {
  for (const auto& p : planes) {
    if ((p - plane).cwiseAbs().maxCoeff() < 1e-9) return;
  }
  planes.push_back(plane);
}

}  // namespace

std::optional<std::vector<Eigen::Vector4d>> convexHullPlanes(
    const std::vector<Eigen::Vector3d>& points) {
  std::vector<Point> in;
  in.reserve(points.size());
  for (const auto& p : points) in.emplace_back(p.x(), p.y(), p.z());
  if (in.size() < 4) return std::nullopt;
  Polyhedron hull;
  CGAL::convex_hull_3(in.begin(), in.end(), hull);
  if (hull.size_of_facets() < 4) return std::nullopt;
  // A point inside the hull: the mean of its vertices. Each plane is oriented so that it lies on
  // the inner side, whatever the facets' orientation.
  Eigen::Vector3d inside = Eigen::Vector3d::Zero();
  for (auto v = hull.vertices_begin(); v != hull.vertices_end(); ++v) inside += toEigen(v->point());
  inside /= static_cast<double>(hull.size_of_vertices());
  std::vector<Eigen::Vector4d> planes;
  for (auto f = hull.facets_begin(); f != hull.facets_end(); ++f) {
    auto h = f->facet_begin();
    const Eigen::Vector3d a = toEigen(h->vertex()->point());
    const Eigen::Vector3d b = toEigen((++h)->vertex()->point());
    const Eigen::Vector3d c = toEigen((++h)->vertex()->point());
    const Eigen::Vector3d n = (b - a).cross(c - a);
    if (!(n.norm() > 0)) continue;
    Eigen::Vector3d u = n.normalized();
    if (u.dot(inside - a) > 0) u = -u;
    addPlane(Eigen::Vector4d(u.x(), u.y(), u.z(), u.dot(a)), planes);
  }
  if (planes.size() < 4) return std::nullopt;
  return planes;
}

}  // namespace lesplan
