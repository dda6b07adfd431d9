#include "lesplan/robot/sphere_model.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "convex_hull.h"

namespace lesplan {
namespace {

using Type = CollisionPrimitive::Type;

/// A set of spheres in the primitive frame with the largest bound of their protrusion.
struct Cover {
  std::vector<Sphere> spheres;
  double protrusion = kInfinity;
};

/// Whether `a` is the better cover under `options`: within tolerance with fewer spheres, or
/// within tolerance when `b` is not, or (neither within) the smaller protrusion.
bool better(std::size_t aCount, double aProtrusion, std::size_t bCount, double bProtrusion,
            double tolerance) {
  const bool aOk = aProtrusion <= tolerance;
  const bool bOk = bProtrusion <= tolerance;
  if (aOk && bOk && aCount != bCount) return aCount < bCount;
  if (aOk != bOk) return aOk;
  return aProtrusion < bProtrusion;
}

bool better(const Cover& a, const Cover& b, const SphereGenerationOptions& options) {
  return better(a.spheres.size(), a.protrusion, b.spheres.size(), b.protrusion, options.tolerance);
}

/// The surface-patch cover `patches` when it is within tolerance, or (neither within) has at most
/// half the protrusion of `simple`; else `simple` (fewer, larger spheres for a small gain are
/// not worth it).
Cover clearlyBetter(Cover patches, Cover simple, const SphereGenerationOptions& options) {
  if (simple.protrusion <= options.tolerance) return simple;
  if (patches.protrusion <= options.tolerance || patches.protrusion <= 0.5 * simple.protrusion) {
    return patches;
  }
  return simple;
}

// ---- box ----------------------------------------------------------------------------------

/// The grid with n cells per axis: each cell's circumscribed ball. Protrusion: radius minus
/// half the smallest cell edge (the depth of a corner cell's centre in the box).
Cover boxGrid(const Eigen::Vector3d& size, const Eigen::Vector3i& n) {
  const Eigen::Vector3d cell = size.cwiseQuotient(n.cast<double>());
  const double radius = 0.5 * cell.norm();
  Cover cover;
  cover.protrusion = radius - 0.5 * cell.minCoeff();
  for (int i = 0; i < n.x(); ++i) {
    for (int j = 0; j < n.y(); ++j) {
      for (int k = 0; k < n.z(); ++k) {
        const Eigen::Vector3d index(i + 0.5, j + 0.5, k + 0.5);
        cover.spheres.push_back({index.cwiseProduct(cell) - 0.5 * size, radius});
      }
    }
  }
  return cover;
}

/// The best grid with at most `budget` cells (every grid is examined).
Cover coverBox(const Eigen::Vector3d& size, const SphereGenerationOptions& options) {
  Eigen::Vector3i bestN(1, 1, 1);
  std::size_t bestCount = 0;
  double bestProtrusion = kInfinity;
  for (int nx = 1; nx <= options.budget; ++nx) {
    for (int ny = 1; nx * ny <= options.budget; ++ny) {
      for (int nz = 1; nx * ny * nz <= options.budget; ++nz) {
        const Eigen::Vector3d cell = size.cwiseQuotient(Eigen::Vector3d(nx, ny, nz));
        const double protrusion = 0.5 * cell.norm() - 0.5 * cell.minCoeff();
        const auto count = static_cast<std::size_t>(nx * ny * nz);
        if (better(count, protrusion, bestCount, bestProtrusion, options.tolerance)) {
          bestN = Eigen::Vector3i(nx, ny, nz);
          bestCount = count;
          bestProtrusion = protrusion;
        }
      }
    }
  }
  return boxGrid(size, bestN);
}

// ---- cylinder and capsule -----------------------------------------------------------------

/// k slices of the axis segment [-length/2, length/2], each in the ball of radius
/// sqrt(r^2 + (s/2)^2) at its centre; `depth` is the depth of a slice centre in the primitive.
Cover axisSlices(double r, double length, int k, double depth) {
  const double s = length / k;
  Cover cover;
  const double radius = std::hypot(r, 0.5 * s);
  cover.protrusion = radius - depth;
  for (int i = 0; i < k; ++i) {
    cover.spheres.push_back({Eigen::Vector3d(0, 0, -0.5 * length + (i + 0.5) * s), radius});
  }
  return cover;
}

Cover coverCylinderBySlices(double r, double length, const SphereGenerationOptions& options) {
  Cover best;
  for (int k = 1; k <= options.budget; ++k) {
    Cover candidate = axisSlices(r, length, k, std::min(r, 0.5 * length / k));
    if (better(candidate, best, options)) best = std::move(candidate);
  }
  return best;
}

/// The lateral surface of a cylinder whose end discs are covered otherwise: k slices of the axis
/// (protrusion measured against the capsule of the same radius and segment).
Cover coverLateral(double r, double length, const SphereGenerationOptions& options) {
  Cover best;
  for (int k = 1; k <= options.budget; ++k) {
    Cover candidate = axisSlices(r, length, k, r);
    if (better(candidate, best, options)) best = std::move(candidate);
  }
  return best;
}

Cover coverCapsule(double r, double length, const SphereGenerationOptions& options) {
  Cover best;
  for (int n = 1; n <= options.budget; ++n) {  // n sub-capsules
    Cover candidate;
    const double piece = length / n;
    candidate.protrusion = 0.5 * piece;
    for (int i = 0; i < n; ++i) {
      candidate.spheres.push_back(
          {Eigen::Vector3d(0, 0, -0.5 * length + (i + 0.5) * piece), r + 0.5 * piece});
    }
    if (better(candidate, best, options)) best = std::move(candidate);
  }
  for (int k = 1; k + 2 <= options.budget && length > 0; ++k) {  // end balls and k slices
    Cover candidate = axisSlices(r, length, k, r);
    candidate.spheres.push_back({Eigen::Vector3d(0, 0, -0.5 * length), r});
    candidate.spheres.push_back({Eigen::Vector3d(0, 0, 0.5 * length), r});
    if (better(candidate, best, options)) best = std::move(candidate);
  }
  return best;
}

// ---- surface patches ----------------------------------------------------------------------

struct Triangle {
  std::array<Eigen::Vector3d, 3> v;
  /// Outward normal (unit) of the polytope face it lies on.
  Eigen::Vector3d normal;
  [[nodiscard]] double area() const { return 0.5 * (v[1] - v[0]).cross(v[2] - v[0]).norm(); }
  [[nodiscard]] Eigen::Vector3d centroid() const { return (v[0] + v[1] + v[2]) / 3.0; }
};

struct Patch {
  std::vector<Triangle> triangles;
  Sphere ball;
  double protrusion = kInfinity;
};

/// The polytope (a convex body inside the primitive) and the margin delta by which the
/// primitive's surface may lie outside the polytope's.
struct Polytope {
  ConvexHull hull;
  double delta = 0.0;
  double diameter = 0.0;
};

/// Radius of the ball at c containing every vertex of the patch, grown by delta, and the bound
/// of its protrusion (radius - depth(c), or radius + distance to the nearest vertex outside).
std::pair<double, double> ballAt(const Patch& patch, const Polytope& body,
                                 const Eigen::Vector3d& c) {
  double far = 0.0, near = kInfinity;
  for (const Triangle& t : patch.triangles) {
    for (const Eigen::Vector3d& v : t.v) {
      far = std::max(far, (v - c).norm());
      near = std::min(near, (v - c).norm());
    }
  }
  const double radius = far + body.delta;
  const double depth = body.hull.depth(c);
  return {radius, depth >= 0 ? radius - depth : radius + near};
}

/// Fits the patch's ball: from the centre of its vertices' bounding box, moved inwards along
/// the mean inward normal by the golden-section minimiser of the protrusion bound.
void fitBall(Patch& patch, const Polytope& body) {
  Eigen::Vector3d lo = patch.triangles[0].v[0], hi = lo, inward = Eigen::Vector3d::Zero();
  for (const Triangle& t : patch.triangles) {
    for (const Eigen::Vector3d& v : t.v) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    inward -= t.area() * t.normal;
  }
  const Eigen::Vector3d c0 = 0.5 * (lo + hi);
  if (inward.norm() > 0) inward.normalize();
  auto protrusionAt = [&](double t) { return ballAt(patch, body, c0 + t * inward).second; };
  double a = 0.0, b = inward.norm() > 0 ? body.diameter : 0.0;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  for (int i = 0; i < 60 && b - a > 1e-9 * body.diameter; ++i) {
    const double x1 = b - g * (b - a), x2 = a + g * (b - a);
    if (protrusionAt(x1) <= protrusionAt(x2)) {
      b = x2;
    } else {
      a = x1;
    }
  }
  double t = 0.5 * (a + b);
  if (protrusionAt(0.0) <= protrusionAt(t)) t = 0.0;
  const auto [radius, protrusion] = ballAt(patch, body, c0 + t * inward);
  patch.ball = {c0 + t * inward, radius};
  patch.protrusion = protrusion;
}

/// The two halves of a patch: its triangles split at the median centroid along the longest
/// extent of its vertices, or a single triangle bisected at its longest edge.
std::pair<Patch, Patch> splitPatch(const Patch& patch) {
  Patch first, second;
  if (patch.triangles.size() == 1) {
    const Triangle& t = patch.triangles[0];
    int e = 0;  // the longest edge is v[e] -> v[e + 1]
    for (int k = 1; k < 3; ++k) {
      if ((t.v[(k + 1) % 3] - t.v[k]).norm() > (t.v[(e + 1) % 3] - t.v[e]).norm()) e = k;
    }
    const Eigen::Vector3d m = 0.5 * (t.v[e] + t.v[(e + 1) % 3]);
    first.triangles.push_back({{t.v[e], m, t.v[(e + 2) % 3]}, t.normal});
    second.triangles.push_back({{m, t.v[(e + 1) % 3], t.v[(e + 2) % 3]}, t.normal});
    return {first, second};
  }
  Eigen::Vector3d lo = patch.triangles[0].v[0], hi = lo;
  for (const Triangle& t : patch.triangles) {
    for (const Eigen::Vector3d& v : t.v) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  }
  Eigen::Index axis = 0;
  (hi - lo).maxCoeff(&axis);
  std::vector<Triangle> sorted = patch.triangles;
  std::sort(sorted.begin(), sorted.end(), [axis](const Triangle& x, const Triangle& y) {
    return x.centroid()[axis] < y.centroid()[axis];
  });
  const auto half = sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2);
  first.triangles.assign(sorted.begin(), half);
  second.triangles.assign(half, sorted.end());
  return {first, second};
}

/// Appends `t` bisected at its longest edge until no edge is longer than h.
void subdivide(const Triangle& t, double h, std::vector<Triangle>& out) {
  double longest = 0.0;
  for (int k = 0; k < 3; ++k) longest = std::max(longest, (t.v[(k + 1) % 3] - t.v[k]).norm());
  if (longest <= h) {
    out.push_back(t);
    return;
  }
  Patch one;
  one.triangles.push_back(t);
  const auto [a, b] = splitPatch(one);
  subdivide(a.triangles[0], h, out);
  subdivide(b.triangles[0], h, out);
}

/// The hull's triangles, subdivided to edges of at most half the side of a square of the
/// surface's area / budget (so that patches of a few triangles are compact), with at most about
/// 20000 triangles.
std::vector<Triangle> surfaceTriangles(const Polytope& body, int budget) {
  std::vector<Triangle> faces;
  double area = 0.0;
  for (std::size_t j = 0; j < body.hull.triangles.size(); ++j) {
    const auto& f = body.hull.triangles[j];
    faces.push_back({{body.hull.points[f[0]], body.hull.points[f[1]], body.hull.points[f[2]]},
                     body.hull.normals[j]});
    area += faces.back().area();
  }
  const double h = std::max(0.5 * std::sqrt(area / budget), std::sqrt(area / 5000.0));
  std::vector<Triangle> out;
  for (const Triangle& t : faces) subdivide(t, h, out);
  return out;
}

Cover coverByPatches(const Polytope& body, const SphereGenerationOptions& options) {
  Patch all;
  all.triangles = surfaceTriangles(body, options.budget);
  fitBall(all, body);
  std::vector<Patch> patches{std::move(all)};
  while (static_cast<int>(patches.size()) < options.budget) {
    auto worst = std::max_element(
        patches.begin(), patches.end(),
        [](const Patch& x, const Patch& y) { return x.protrusion < y.protrusion; });
    if (worst->protrusion <= options.tolerance) break;
    auto [first, second] = splitPatch(*worst);
    fitBall(first, body);
    fitBall(second, body);
    *worst = std::move(first);
    patches.push_back(std::move(second));
  }
  Cover cover;
  cover.protrusion = 0.0;
  for (const Patch& p : patches) {
    cover.spheres.push_back(p.ball);
    cover.protrusion = std::max(cover.protrusion, p.protrusion);
  }
  return cover;
}

Polytope makePolytope(const std::vector<Eigen::Vector3d>& points, double delta) {
  Polytope body;
  body.hull = convexHull(points);
  body.delta = delta + 2.0 * body.hull.slack;
  Eigen::Vector3d lo = points[0], hi = points[0];
  for (const Eigen::Vector3d& x : points) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  body.diameter = (hi - lo).norm();
  return body;
}

/// The polytope of a mesh; a flat (or collinear) vertex set is first thickened by h along each
/// axis (its hull then lies within h of the thickened hull's boundary: delta = h).
Polytope meshPolytope(const std::vector<Eigen::Vector3d>& vertices) {
  try {
    return makePolytope(vertices, 0.0);
  } catch (const Error&) {
  }
  Eigen::Vector3d lo = vertices[0], hi = vertices[0];
  for (const Eigen::Vector3d& x : vertices) {
    lo = lo.cwiseMin(x);
    hi = hi.cwiseMax(x);
  }
  const double extent = (hi - lo).maxCoeff();
  if (!(extent > 0)) throw Error("convex mesh: all vertices coincide");
  const double h = 1e-6 * extent;
  std::vector<Eigen::Vector3d> thick;
  for (const Eigen::Vector3d& x : vertices) {
    for (int k = 0; k < 3; ++k) {
      thick.push_back(x + h * Eigen::Vector3d::Unit(k));
      thick.push_back(x - h * Eigen::Vector3d::Unit(k));
    }
  }
  return makePolytope(thick, h * std::sqrt(3.0));
}

/// Sides of the inscribed polygon of a circle of radius r: at least 8, and enough that the
/// sagitta r (1 - cos(pi / N)) is at most a tenth of the tolerance (at most 128).
int polygonSides(double r, double tolerance) {
  const double x = std::clamp(1.0 - 0.1 * tolerance / r, -1.0, 1.0);
  const double n = std::ceil(std::numbers::pi / std::max(std::acos(x), 1e-9));
  return static_cast<int>(std::clamp(n, 8.0, 128.0));
}

/// The inscribed polygon's vertices at height z, and the sagitta of its sides.
double ring(double r, double z, int n, std::vector<Eigen::Vector3d>& out) {
  for (int i = 0; i < n; ++i) {
    const double a = 2.0 * std::numbers::pi * i / n;
    out.emplace_back(r * std::cos(a), r * std::sin(a), z);
  }
  return r * (1.0 - std::cos(std::numbers::pi / n));
}

Polytope boxPolytope(const Eigen::Vector3d& size) {
  std::vector<Eigen::Vector3d> corners;
  for (int i = 0; i < 8; ++i) {
    corners.emplace_back((i & 1 ? 0.5 : -0.5) * size.x(), (i & 2 ? 0.5 : -0.5) * size.y(),
                         (i & 4 ? 0.5 : -0.5) * size.z());
  }
  return makePolytope(corners, 0.0);
}

Cover coverCone(double r, double height, const SphereGenerationOptions& options) {
  std::vector<Eigen::Vector3d> points{Eigen::Vector3d(0, 0, 0.5 * height)};
  const double delta = ring(r, -0.5 * height, polygonSides(r, options.tolerance), points);
  return coverByPatches(makePolytope(points, delta), options);
}

Cover coverCylinder(double r, double length, const SphereGenerationOptions& options) {
  Cover best = coverCylinderBySlices(r, length, options);
  if (best.protrusion <= options.tolerance) return best;
  std::vector<Eigen::Vector3d> points;
  const int n = polygonSides(r, options.tolerance);
  ring(r, -0.5 * length, n, points);
  const double delta = ring(r, 0.5 * length, n, points);
  return clearlyBetter(coverByPatches(makePolytope(points, delta), options), std::move(best),
                       options);
}

// ---- the link's bound ---------------------------------------------------------------------

/// A ball containing every sphere: Ritter's growth pass (Ritter 1990, "An efficient bounding
/// sphere", for balls instead of points) from the sphere farthest from the first, then the radius
/// set to the largest reach of any sphere from the centre, rounded up.
Sphere boundingSphere(const std::vector<Sphere>& spheres) {
  if (spheres.empty()) return {};
  auto reach = [](const Sphere& s, const Eigen::Vector3d& c) {
    return (s.centre - c).norm() + s.radius;
  };
  Sphere b =
      *std::max_element(spheres.begin(), spheres.end(), [&](const Sphere& x, const Sphere& y) {
        return reach(x, spheres[0].centre) < reach(y, spheres[0].centre);
      });
  for (int pass = 0; pass < 2; ++pass) {
    for (const Sphere& s : spheres) {
      const double d = (s.centre - b.centre).norm();
      if (d + s.radius <= b.radius) continue;
      if (d + b.radius <= s.radius) {
        b = s;
        continue;
      }
      const double radius = 0.5 * (b.radius + d + s.radius);
      b.centre += (radius - b.radius) / d * (s.centre - b.centre);
      b.radius = radius;
    }
  }
  double radius = 0.0;
  for (const Sphere& s : spheres) radius = std::max(radius, reach(s, b.centre));
  b.radius = radius * (1.0 + 1e-12);
  return b;
}

void requirePositive(bool ok, const char* what) {
  if (!ok) throw Error(std::string("coverPrimitive: ") + what);
}

}  // namespace

const ParamSet<SphereGenerationOptions>& SphereGenerationOptions::paramSet() {
  static const ParamSet<SphereGenerationOptions> set =
      ParamSet<SphereGenerationOptions>("sphere generation")
          .add("budget", &SphereGenerationOptions::budget, ParamRange::closed(1, kMaxSphereBudget),
               "at most this many spheres per collision primitive")
          .add("tolerance", &SphereGenerationOptions::tolerance, ParamRange::greaterThan(0.0),
               "splitting stops once no sphere reaches more than this far outside its primitive "
               "(bound: radius minus the depth of the centre)",
               "m");
  return set;
}

std::vector<Sphere> coverPrimitive(const CollisionPrimitive& primitive,
                                   const SphereGenerationOptions& options) {
  SphereGenerationOptions::paramSet().validate(options);
  const Eigen::Vector3d& size = primitive.size;
  Cover cover;
  switch (primitive.type) {
    case Type::kSphere:
      requirePositive(size.x() > 0, "sphere radius must be > 0");
      cover.spheres.push_back({Eigen::Vector3d::Zero(), size.x()});
      break;
    case Type::kBox:
      requirePositive(size.minCoeff() > 0, "box sizes must be > 0");
      cover = coverBox(size, options);
      if (cover.protrusion > options.tolerance) {  // flat boxes: the surface patches may be better
        cover =
            clearlyBetter(coverByPatches(boxPolytope(size), options), std::move(cover), options);
      }
      break;
    case Type::kCylinder:
      requirePositive(size.x() > 0 && size.y() > 0, "cylinder radius and length must be > 0");
      cover = coverCylinder(size.x(), size.y(), options);
      break;
    case Type::kCapsule:
      requirePositive(size.x() > 0 && size.y() >= 0, "capsule radius must be > 0, length >= 0");
      cover = coverCapsule(size.x(), size.y(), options);
      break;
    case Type::kCone:
      requirePositive(size.x() > 0 && size.y() > 0, "cone radius and height must be > 0");
      cover = coverCone(size.x(), size.y(), options);
      break;
    case Type::kConvexMesh:
      requirePositive(!primitive.vertices.empty(), "convex mesh without vertices");
      cover = coverByPatches(meshPolytope(primitive.vertices), options);
      break;
  }
  for (Sphere& s : cover.spheres) s.centre = primitive.origin * s.centre;
  return cover.spheres;
}

namespace {

/// Whether the cylinder `c` of `link` is a capsule's body: a sphere primitive of radius >= its
/// own centred at each end disc's centre (within 1e-9 of its size), containing that disc.
bool hasEndSpheres(const RobotLink& link, const CollisionPrimitive& c) {
  const double r = c.size.x(), length = c.size.y();
  for (const double end : {-0.5 * length, 0.5 * length}) {
    const Eigen::Vector3d centre = c.origin * Eigen::Vector3d(0, 0, end);
    const bool found = std::any_of(
        link.collisions.begin(), link.collisions.end(), [&](const CollisionPrimitive& p) {
          return p.type == Type::kSphere && p.size.x() >= r &&
                 (p.origin.translation() - centre).norm() <= 1e-9 * (r + length);
        });
    if (!found) return false;
  }
  return true;
}

/// The spheres of one primitive of `link` (see fromRobot).
std::vector<Sphere> linkPrimitiveSpheres(const RobotLink& link, const CollisionPrimitive& p,
                                         const SphereGenerationOptions& options) {
  if (p.type == Type::kCylinder && p.size.x() > 0 && p.size.y() > 0 && hasEndSpheres(link, p)) {
    std::vector<Sphere> spheres = coverLateral(p.size.x(), p.size.y(), options).spheres;
    for (Sphere& s : spheres) s.centre = p.origin * s.centre;
    return spheres;
  }
  return coverPrimitive(p, options);
}

}  // namespace

SphereModel SphereModel::fromRobot(const RobotModel& robot,
                                   const SphereGenerationOptions& options) {
  SphereGenerationOptions::paramSet().validate(options);
  SphereModel model;
  for (const RobotLink& link : robot.links()) {
    std::vector<Sphere> spheres;
    for (const CollisionPrimitive& p : link.collisions) {
      if (p.type == Type::kSphere) {
        requirePositive(p.size.x() > 0, "sphere radius must be > 0");
        spheres.push_back({p.origin.translation(), p.size.x()});
        continue;
      }
      try {
        for (const Sphere& s : linkPrimitiveSpheres(link, p, options)) spheres.push_back(s);
      } catch (const Error& e) {
        throw Error("link '" + link.name + "': " + e.what());
      }
      model.exact_ = false;
    }
    model.bounds_.push_back(boundingSphere(spheres));
    model.spheres_.push_back(std::move(spheres));
  }
  return model;
}

const std::vector<Sphere>& SphereModel::spheres(int link) const {
  if (link < 0 || link >= numLinks()) throw Error("SphereModel: no link " + std::to_string(link));
  return spheres_[static_cast<std::size_t>(link)];
}

const Sphere& SphereModel::bound(int link) const {
  if (link < 0 || link >= numLinks()) throw Error("SphereModel: no link " + std::to_string(link));
  return bounds_[static_cast<std::size_t>(link)];
}

int SphereModel::numSpheres() const {
  int n = 0;
  for (const auto& s : spheres_) n += static_cast<int>(s.size());
  return n;
}

}  // namespace lesplan
