// PrimitiveSolid and the Monte Carlo volume estimate of sphere_model.h.
#include <algorithm>
#include <cmath>

#include "convex_hull.h"
#include "lesplan/core/rng.h"
#include "lesplan/robot/sphere_model.h"

namespace lesplan {
namespace {

using Type = CollisionPrimitive::Type;

bool inSphere(const Sphere& s, const Eigen::Vector3d& p) {
  return (p - s.centre).squaredNorm() <= s.radius * s.radius;
}

/// The volumes of one link from `samples` points uniform in the box of its spheres.
LinkVolumes estimateLink(const RobotLink& link, const std::vector<Sphere>& spheres,
                         const VolumeEstimateOptions& options, std::uint64_t seed) {
  LinkVolumes out;
  out.link = link.name;
  out.primitives = static_cast<int>(link.collisions.size());
  out.spheres = static_cast<int>(spheres.size());
  if (spheres.empty()) return out;
  std::vector<PrimitiveSolid> solids;
  for (const CollisionPrimitive& p : link.collisions) solids.emplace_back(p);
  Eigen::Vector3d lo = spheres[0].centre, hi = lo;
  for (const Sphere& s : spheres) {
    lo = lo.cwiseMin(s.centre - Eigen::Vector3d::Constant(s.radius));
    hi = hi.cwiseMax(s.centre + Eigen::Vector3d::Constant(s.radius));
  }
  Rng rng(seed);
  std::int64_t original = 0, covered = 0, added = 0;
  for (std::int64_t i = 0; i < options.samples; ++i) {
    const Eigen::Vector3d p(rng.uniform(lo.x(), hi.x()), rng.uniform(lo.y(), hi.y()),
                            rng.uniform(lo.z(), hi.z()));
    const bool inPrimitive = std::any_of(solids.begin(), solids.end(),
                                         [&](const PrimitiveSolid& s) { return s.contains(p); });
    const bool inSpheres = std::any_of(spheres.begin(), spheres.end(),
                                       [&](const Sphere& s) { return inSphere(s, p); });
    original += inPrimitive;
    covered += inSpheres;
    added += inSpheres && !inPrimitive;
  }
  const double scale = (hi - lo).prod() / static_cast<double>(options.samples);
  out.originalVolume = scale * static_cast<double>(original);
  out.sphereVolume = scale * static_cast<double>(covered);
  out.addedVolume = scale * static_cast<double>(added);
  return out;
}

}  // namespace

PrimitiveSolid::PrimitiveSolid(const CollisionPrimitive& primitive)
    : type_(primitive.type), size_(primitive.size), inverseOrigin_(primitive.origin.inverse()) {
  if (type_ != Type::kConvexMesh) return;
  ConvexHull hull;
  try {
    hull = convexHull(primitive.vertices);
  } catch (const Error&) {  // a flat mesh: an empty solid
    normals_ = {Eigen::Vector3d::UnitX()};
    offsets_ = {-kInfinity};
    return;
  }
  normals_ = hull.normals;
  offsets_ = hull.offsets;
  Eigen::Vector3d lo = primitive.vertices[0], hi = lo;
  for (const Eigen::Vector3d& v : primitive.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  slack_ = hull.slack + 1e-9 * (hi - lo).norm();
}

bool PrimitiveSolid::contains(const Eigen::Vector3d& point) const {
  const Eigen::Vector3d p = inverseOrigin_ * point;
  const double r = size_.x();
  switch (type_) {
    case Type::kSphere:
      return p.squaredNorm() <= r * r;
    case Type::kBox:
      return (p.cwiseAbs() - 0.5 * size_).maxCoeff() <= 0;
    case Type::kCylinder:
      return p.head<2>().squaredNorm() <= r * r && std::abs(p.z()) <= 0.5 * size_.y();
    case Type::kCapsule: {
      const double z = std::clamp(p.z(), -0.5 * size_.y(), 0.5 * size_.y());
      return (p - Eigen::Vector3d(0, 0, z)).squaredNorm() <= r * r;
    }
    case Type::kCone: {  // apex at +height/2
      const double h = size_.y();
      if (std::abs(p.z()) > 0.5 * h) return false;
      return p.head<2>().norm() <= r * (0.5 * h - p.z()) / h;
    }
    case Type::kConvexMesh:
      for (std::size_t j = 0; j < normals_.size(); ++j) {
        if (normals_[j].dot(p) - offsets_[j] > slack_) return false;
      }
      return true;
  }
  return false;
}

std::vector<LinkVolumes> estimateVolumes(const RobotModel& robot, const SphereModel& model,
                                         const VolumeEstimateOptions& options) {
  if (model.numLinks() != robot.numLinks()) {
    throw Error("estimateVolumes: the sphere model has " + std::to_string(model.numLinks()) +
                " links, the robot " + std::to_string(robot.numLinks()));
  }
  if (options.samples < 1 || options.samples > kMaxVolumeSamples) {
    throw Error("estimateVolumes: samples must be in [1, " + std::to_string(kMaxVolumeSamples) +
                "], got " + std::to_string(options.samples));
  }
  std::vector<LinkVolumes> out;
  for (int i = 0; i < robot.numLinks(); ++i) {
    out.push_back(estimateLink(robot.links()[static_cast<std::size_t>(i)], model.spheres(i),
                               options, options.seed + static_cast<std::uint64_t>(i)));
  }
  return out;
}

}  // namespace lesplan
