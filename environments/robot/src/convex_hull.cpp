#include "convex_hull.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <set>
#include <utility>

#include "lesplan/core/types.h"

namespace lesplan {
namespace {

struct Face {
  std::array<int, 3> v;
  Eigen::Vector3d n;
  double d = 0.0;
};

/// The index of the point farthest from the value of `distance`.
template <class F>
int farthest(const std::vector<Eigen::Vector3d>& p, F distance) {
  int best = 0;
  for (int i = 1; i < static_cast<int>(p.size()); ++i) {
    if (distance(p[i]) > distance(p[best])) best = i;
  }
  return best;
}

/// Four points spanning a tetrahedron, chosen far apart; throws Error for a flat point set.
std::array<int, 4> initialTetrahedron(const std::vector<Eigen::Vector3d>& p, double eps) {
  const int a = farthest(p, [](const Eigen::Vector3d& x) { return -x.x(); });
  const int b = farthest(p, [&](const Eigen::Vector3d& x) { return (x - p[a]).norm(); });
  const Eigen::Vector3d ab = (p[b] - p[a]).normalized();
  auto lineDistance = [&](const Eigen::Vector3d& x) { return ab.cross(x - p[a]).norm(); };
  const int c = farthest(p, lineDistance);
  const Eigen::Vector3d n = ab.cross(p[c] - p[a]).normalized();
  auto planeDistance = [&](const Eigen::Vector3d& x) { return std::abs(n.dot(x - p[a])); };
  const int d = farthest(p, planeDistance);
  if (!((p[b] - p[a]).norm() > eps && lineDistance(p[c]) > eps && planeDistance(p[d]) > eps)) {
    throw Error("convex hull: the points do not span a solid (coplanar or fewer than 4)");
  }
  return {a, b, c, d};
}

Face makeFace(const std::vector<Eigen::Vector3d>& p, int a, int b, int c,
              const Eigen::Vector3d& interior) {
  Face f{{a, b, c}, (p[b] - p[a]).cross(p[c] - p[a]).normalized(), 0.0};
  f.d = f.n.dot(p[a]);
  if (f.n.dot(interior) - f.d > 0) {  // orient outwards
    std::swap(f.v[1], f.v[2]);
    f.n = -f.n;
    f.d = -f.d;
  }
  return f;
}

/// Adds point i to the hull `faces` when it lies beyond some face by more than eps: the faces it
/// sees are replaced by a cone from i over their horizon.
void addPoint(const std::vector<Eigen::Vector3d>& p, int i, double eps,
              const Eigen::Vector3d& interior, std::vector<Face>& faces) {
  std::set<std::pair<int, int>> visibleEdges;
  std::vector<Face> kept;
  for (const Face& f : faces) {
    if (f.n.dot(p[i]) - f.d > eps) {
      for (int k = 0; k < 3; ++k) visibleEdges.insert({f.v[k], f.v[(k + 1) % 3]});
    } else {
      kept.push_back(f);
    }
  }
  if (visibleEdges.empty()) return;
  for (const auto& [a, b] : visibleEdges) {
    if (visibleEdges.count({b, a}) == 0) kept.push_back(makeFace(p, a, b, i, interior));
  }
  faces = std::move(kept);
}

}  // namespace

double ConvexHull::depth(const Eigen::Vector3d& x) const {
  double best = kInfinity;
  for (std::size_t j = 0; j < normals.size(); ++j)
    best = std::min(best, offsets[j] - normals[j].dot(x));
  return best;
}

bool ConvexHull::contains(const Eigen::Vector3d& x, double grow) const {
  for (std::size_t j = 0; j < normals.size(); ++j) {
    if (normals[j].dot(x) - offsets[j] > grow) return false;
  }
  return true;
}

ConvexHull convexHull(const std::vector<Eigen::Vector3d>& points) {
  if (points.size() < 4) {
    throw Error("convex hull: the points do not span a solid (coplanar or fewer than 4)");
  }
  Eigen::Vector3d lo = points[0], hi = points[0];
  for (const Eigen::Vector3d& x : points) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const double eps = 1e-10 * std::max((hi - lo).maxCoeff(), 1e-300);
  const std::array<int, 4> t = initialTetrahedron(points, eps);
  const Eigen::Vector3d interior =
      (points[t[0]] + points[t[1]] + points[t[2]] + points[t[3]]) / 4.0;
  std::vector<Face> faces = {
      makeFace(points, t[0], t[1], t[2], interior), makeFace(points, t[0], t[1], t[3], interior),
      makeFace(points, t[0], t[2], t[3], interior), makeFace(points, t[1], t[2], t[3], interior)};
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    if (i != t[0] && i != t[1] && i != t[2] && i != t[3]) addPoint(points, i, eps, interior, faces);
  }
  ConvexHull hull;
  hull.points = points;
  for (const Face& f : faces) {
    hull.triangles.push_back(f.v);
    hull.normals.push_back(f.n);
    hull.offsets.push_back(f.d);
  }
  for (const Eigen::Vector3d& x : points) hull.slack = std::max(hull.slack, -hull.depth(x));
  return hull;
}

}  // namespace lesplan
