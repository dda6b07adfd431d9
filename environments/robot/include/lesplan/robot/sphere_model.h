#pragma once
/// @file sphere_model.h
/// A robot as spheres per link: the model the `spheres` collision backend poses and checks.
/// Either the URDF's own collision spheres (a "spherized" URDF, as VAMP, cuRobo and MoveIt's
/// tools write them) or spheres generated to cover the link's other collision primitives.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

#include "lesplan/core/params.h"
#include "lesplan/robot/robot_model.h"

namespace lesplan {

/// A ball: centre and radius (> 0), in the frame of its owner (link or world).
struct Sphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

/// How spheres are generated for a collision primitive that is not a sphere.
struct SphereGenerationOptions {
  /// At most this many spheres per primitive (>= 1).
  int budget = 16;
  /// Splitting stops once no sphere reaches more than this far outside its primitive (metres).
  double tolerance = 0.01;

  static const ParamSet<SphereGenerationOptions>& paramSet();
};

/// Spheres whose union contains every point of the primitive's surface (conservative), in the
/// frame the primitive's `origin` maps to (the link frame for link volumes, the world frame for
/// obstacles). A sphere primitive gives itself. Throws Error for a degenerate primitive.
[[nodiscard]] std::vector<Sphere> coverPrimitive(const CollisionPrimitive& primitive,
                                                 const SphereGenerationOptions& options);

/// The spheres of a robot's links, in link frames, indexed like RobotModel::links().
/// Immutable after construction.
class SphereModel final {
 public:
  /// Sphere primitives are kept as they are; every other primitive is covered by coverPrimitive.
  static SphereModel fromRobot(const RobotModel& robot, const SphereGenerationOptions& options = {});

  /// spheres(i): the spheres of link i (empty for a link without collision volumes).
  [[nodiscard]] const std::vector<Sphere>& spheres(int link) const;
  /// The smallest-found sphere containing all of link i's spheres (radius 0 when it has none).
  [[nodiscard]] const Sphere& bound(int link) const;
  [[nodiscard]] int numLinks() const { return static_cast<int>(spheres_.size()); }
  [[nodiscard]] int numSpheres() const;
  /// Whether every collision primitive of the robot was a sphere (nothing generated).
  [[nodiscard]] bool exact() const { return exact_; }

 private:
  std::vector<std::vector<Sphere>> spheres_;
  std::vector<Sphere> bounds_;
  bool exact_ = true;
};

}  // namespace lesplan
