#pragma once
/// @file bullet_collision_checker.h
/// The `bullet` backend: a btCollisionWorld (btDbvtBroadphase) of the robot's link volumes, posed
/// by forward kinematics at each check, and the scene's obstacles. Bullet is used only inside
/// bullet_collision_checker.cpp.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>

#include "lesplan/core/collision_checker.h"
#include "lesplan/robot/allowed_collision_matrix.h"
#include "lesplan/robot/point_world.h"
#include "lesplan/robot/robot_world.h"

namespace lesplan {

/// State validity by Bullet's broadphase (dynamic AABB tree) and narrowphase (GJK/EPA and the
/// sphere/box special cases); motion validity by the base's bisection order at resolution().
/// - Robot worlds: a state is valid when no link volume penetrates an obstacle inflated by the
///   world's padding (boxes, cylinders, spheres and capsules grow by the padding; meshes and
///   cones get it as their Bullet margin, the exact Minkowski sum with a ball; each point i of a
///   scene point cloud is a sphere obstacle "<cloud>[i]" of radius r_i + padding, culled by the
///   broadphase's AABB tree like any obstacle) and no pair of links outside the
///   allowed-collision matrix penetrates (self-collision uses the bare link volumes). Touching
///   (zero depth) is valid. Volumes get a Bullet margin of 1 mm: box and cylinder edges are
///   rounded inwards by at most 1 mm, convex meshes and cones grow by 1 mm.
/// - Point worlds: the robot is a sphere of radius pointRadius at the state (z = 0 in 2-D;
///   obstacles are prisms); polygons must be convex.
/// Thread safety: one checker per thread (the Bullet world is mutable scratch). The world
/// geometry it was built from must outlive it.
class BulletCollisionChecker final : public CollisionChecker {
 public:
  /// Throws Error unless resolution > 0. The allowed-collision matrix is the world's stored one,
  /// or computed once by computeAllowedCollisions() and cached in the world.
  BulletCollisionChecker(const RobotWorld& world, double resolution);
  /// Throws Error unless resolution > 0 and pointRadius >= 0, or for a non-convex polygon.
  BulletCollisionChecker(const PointWorld& world, double resolution, double pointRadius = 0.0);
  ~BulletCollisionChecker() override;

  /// The names of a penetrating pair at q (link or obstacle names), or nullopt when q is valid.
  /// Not counted in counters(). The same as contact(q).
  [[nodiscard]] std::optional<ContactPair> findContact(ConstStateRef q);
  /// Profiling aid: poses the robot at q (forward kinematics, AABB updates, broadphase pairs)
  /// without the narrowphase; returns the number of broadphase pairs. Not counted.
  int updateBroadphase(ConstStateRef q);
  /// Number of Bullet collision objects (robot volumes plus obstacles).
  [[nodiscard]] int numObjects() const;

 protected:
  bool doIsValid(ConstStateRef x) override;
  std::optional<ContactPair> doContact(ConstStateRef x) override { return findContact(x); }

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

/// The allowed-collision matrix of a robot: adjacentLinkPairs() plus every pair of links with
/// collision volumes that was never, or always, in contact over `samples` configurations drawn
/// uniformly within the joint limits by lesplan::Rng(seed). Deterministic for a given seed.
[[nodiscard]] AllowedCollisionMatrix computeAllowedCollisions(const RobotModel& robot,
                                                              int samples = 10000,
                                                              std::uint64_t seed = 1);

/// The sample count and seed used when a robot world stores no matrix.
inline constexpr int kAllowedCollisionSamples = 10000;
inline constexpr std::uint64_t kAllowedCollisionSeed = 1;

}  // namespace lesplan
