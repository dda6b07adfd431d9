#include "sphere_world_data.h"

#include <cmath>
#include <numbers>
#include <string>

#include "convex_hull_planes.h"
#include "lesplan/core/types.h"

namespace lesplan::spheres {
namespace {

/// The vertices of a cone's circumscribed pyramid (32-gon base), in the cone's frame.
std::vector<Eigen::Vector3d> conePyramid(const CollisionPrimitive& cone) {
  constexpr int kSides = 32;
  const double r = cone.size.x() / std::cos(std::numbers::pi / kSides);
  const double h = cone.size.y();
  std::vector<Eigen::Vector3d> v{Eigen::Vector3d(0, 0, h / 2)};
  for (int i = 0; i < kSides; ++i) {
    const double a = 2 * std::numbers::pi * i / kSides;
    v.emplace_back(r * std::cos(a), r * std::sin(a), -h / 2);
  }
  return v;
}

/// A cone or convex mesh as a polytope, or, for a flat one, as the spheres covering it.
void addHull(const CollisionPrimitive& shape, double pad, const SphereGenerationOptions& cover,
             WorldData& w) {
  std::vector<Eigen::Vector3d> points =
      shape.type == CollisionPrimitive::Type::kCone ? conePyramid(shape) : shape.vertices;
  for (auto& p : points) p = shape.origin * p;
  if (const auto planes = convexHullPlanes(points)) {
    w.addPolytope(*planes, points, pad);
    return;
  }
  for (const Sphere& s : coverPrimitive(shape, cover))
    putSphere(s.centre, s.radius + pad, w.spheres);
}

/// Throws Error "collision 'spheres': world view: <what>" unless `ok`.
void requireView(bool ok, const char* what) {
  if (!ok) throw Error(std::string("collision 'spheres': world view: ") + what);
}

bool presentView(const void* p, int count) { return count <= 0 || p != nullptr; }

/// `numBlocks` blocks of kLanes slots (parameter-major) hold the `n` records of `size` floats in
/// order; an empty slot's first parameter is far away (>= 1e17).
void validateBlocks(const float* records, int n, const float* blocks, int numBlocks, int size,
                    const char* what) {
  requireView(n >= 0 && presentView(records, n) && presentView(blocks, numBlocks), what);
  requireView(numBlocks == (n + kLanes - 1) / kLanes, what);
  for (int b = 0; b < numBlocks; ++b) {
    for (int slot = 0; slot < kLanes; ++slot) {
      const int k = b * kLanes + slot;
      for (int i = 0; i < size; ++i) {
        const float value = blocks[(b * size + i) * kLanes + slot];
        requireView(k < n ? value == records[k * size + i] : i > 0 || value >= 1e17f, what);
      }
    }
  }
}

/// Each primitive obstacle's AABB (in the order axis boxes, boxes, spheres, capsules,
/// cylinders) holds the first point of its record (a centre, or a capsule's end).
void validateAabbs(const WorldView& v) {
  const std::pair<const float*, int> kinds[] = {
      {v.axisBoxes, 6}, {v.boxes, 15}, {v.spheres, 4}, {v.capsules, 8}, {v.cylinders, 8}};
  const int counts[] = {v.numAxisBoxes, v.numBoxes, v.numSpheres, v.numCapsules, v.numCylinders};
  int box = 0;
  for (int kind = 0; kind < 5; ++kind) {
    for (int k = 0; k < counts[kind]; ++k, ++box) {
      const float* record = kinds[kind].first + k * kinds[kind].second;
      const float* aabb = v.aabbs + 6 * box;
      for (int d = 0; d < 3; ++d) {
        requireView(aabb[d] <= record[d] && record[d] <= aabb[3 + d],
                    "an AABB does not hold its obstacle");
      }
    }
  }
  validateBlocks(v.aabbs, box, v.aabbBlocks, v.numAabbBlocks, 6, "the AABB blocks differ");
}

void validatePolytopesAndClouds(const WorldView& v) {
  requireView(v.numPolytopes >= 0 && presentView(v.polytopes, v.numPolytopes),
              "polytopes are missing");
  const float* p = v.polytopes;
  for (int i = 0; i < v.numPolytopes; ++i) {
    const int planes = static_cast<int>(p[0]);
    requireView(planes >= 4 && float(planes) == p[0] && p[4] > 0.0f,
                "a polytope record is malformed");
    p += 5 + 4 * planes;
  }
  requireView(v.numClouds >= 0 && presentView(v.clouds, v.numClouds) &&
                  presentView(v.cloudBounds, v.numClouds) && (v.numClouds == 0 || v.cloudQuery),
              "a cloud array or the cloud query is missing");
  for (int c = 0; c < v.numClouds; ++c) {
    for (int d = 0; d < 3; ++d) {
      requireView(v.cloudBounds[6 * c + d] <= v.cloudBounds[6 * c + 3 + d],
                  "a cloud's bounds are empty");
    }
  }
}

}  // namespace

void validateView(const WorldView& v) {
  const WorldBlocks& b = v.blocks;
  validateBlocks(v.axisBoxes, v.numAxisBoxes, b.axisBoxes, b.numAxisBoxes, 6,
                 "the axis-aligned box blocks differ");
  validateBlocks(v.boxes, v.numBoxes, b.boxes, b.numBoxes, 15, "the box blocks differ");
  validateBlocks(v.spheres, v.numSpheres, b.spheres, b.numSpheres, 4, "the sphere blocks differ");
  validateBlocks(v.capsules, v.numCapsules, b.capsules, b.numCapsules, 8,
                 "the capsule blocks differ");
  validateBlocks(v.cylinders, v.numCylinders, b.cylinders, b.numCylinders, 8,
                 "the cylinder blocks differ");
  validateAabbs(v);
  validatePolytopesAndClouds(v);
}

WorldView WorldData::view() const {
  const WorldView v = viewUnchecked();
#ifndef NDEBUG
  validateView(v);
#endif
  return v;
}

void addObstacle(const CollisionPrimitive& s, double pad, const SphereGenerationOptions& cover,
                 WorldData& w) {
  using T = CollisionPrimitive::Type;
  switch (s.type) {
    case T::kBox:
      w.addBox(s.origin, s.size / 2 + Eigen::Vector3d::Constant(pad));
      break;
    case T::kSphere:
      putSphere(s.origin.translation(), s.size.x() + pad, w.spheres);
      break;
    case T::kCylinder:
      w.addCylinder(s.origin, s.size.x() + pad, s.size.y() / 2 + pad);
      break;
    case T::kCapsule:
      w.addCapsule(s.origin, s.size.x() + pad, s.size.y());
      break;
    case T::kCone:
    case T::kConvexMesh:
      addHull(s, pad, cover, w);
      break;
  }
}

void addCloud(const PointCloud& cloud, double pad, WorldData& w) {
  if (cloud.points.empty()) return;
  auto index = std::make_unique<PointCloudIndex>(cloud.points, cloud.radii, pad);
  const Eigen::Vector3f lo = index->lower(), hi = index->upper();
  for (int i = 0; i < 3; ++i) w.cloudBounds.push_back(lo[i]);
  for (int i = 0; i < 3; ++i) w.cloudBounds.push_back(hi[i]);
  w.cloudPointers.push_back(index.get());
  w.clouds.push_back(std::move(index));
}
ObstacleWorlds robotObstacleWorlds(const RobotWorld& world, const SphereGenerationOptions& cover) {
  ObstacleWorlds out;
  auto add = [&out](const std::string& name) {
    out.emplace_back(name, std::make_unique<WorldData>());
    return out.back().second.get();
  };
  for (const auto& o : world.scene().obstacles)
    addObstacle(o.shape, world.padding(), cover, *add(o.name));
  for (const auto& c : world.scene().pointClouds) addCloud(c, world.padding(), *add(c.name));
  for (auto& [name, w] : out) w->buildBlocks();
  return out;
}

void addAxisBox(const AxisBox& b, WorldData& w) {
  Eigen::Vector3d lo(0, 0, -1), hi(0, 0, 1);
  for (Eigen::Index i = 0; i < b.lower.size(); ++i) {
    lo[i] = b.lower[i];
    hi[i] = b.upper[i];
  }
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = (lo + hi) / 2;
  w.addBox(pose, (hi - lo) / 2);
}

void addPrism(const std::vector<Eigen::Vector2d>& poly, std::size_t index, WorldData& w) {
  double area = 0, sign = 0;
  const std::size_t n = poly.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d e1 = poly[(k + 1) % n] - poly[k];
    const Eigen::Vector2d e2 = poly[(k + 2) % n] - poly[(k + 1) % n];
    const double cross = e1.x() * e2.y() - e1.y() * e2.x();
    area += poly[k].x() * poly[(k + 1) % n].y() - poly[(k + 1) % n].x() * poly[k].y();
    if (cross == 0) continue;
    if (sign == 0) sign = cross;
    if (cross * sign < 0) {
      throw Error("collision 'spheres': polygon " + std::to_string(index) + " is not convex");
    }
  }
  std::vector<Eigen::Vector4d> planes{{0, 0, 1, 1}, {0, 0, -1, 1}};
  std::vector<Eigen::Vector3d> corners;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d e = poly[(k + 1) % n] - poly[k];
    if (!(e.norm() > 0)) continue;
    // Outward normal: right of the edge for counter-clockwise order (area > 0).
    Eigen::Vector2d normal =
        area > 0 ? Eigen::Vector2d(e.y(), -e.x()) : Eigen::Vector2d(-e.y(), e.x());
    normal.normalize();
    planes.emplace_back(normal.x(), normal.y(), 0.0, normal.dot(poly[k]));
    corners.emplace_back(poly[k].x(), poly[k].y(), -1.0);
    corners.emplace_back(poly[k].x(), poly[k].y(), 1.0);
  }
  w.addPolytope(planes, corners, 0.0);
}

ObstacleWorlds pointObstacleWorlds(const PointWorld& world) {
  ObstacleWorlds out;
  for (std::size_t i = 0; i < world.boxes().size(); ++i) {
    out.emplace_back("box " + std::to_string(i), std::make_unique<WorldData>());
    addAxisBox(world.boxes()[i], *out.back().second);
  }
  for (std::size_t i = 0; i < world.polygons().size(); ++i) {
    out.emplace_back("polygon " + std::to_string(i), std::make_unique<WorldData>());
    addPrism(world.polygons()[i], i, *out.back().second);
  }
  for (auto& [name, w] : out) w->buildBlocks();
  return out;
}

}  // namespace lesplan::spheres
