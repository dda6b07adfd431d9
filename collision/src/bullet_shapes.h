#pragma once
/// @file bullet_shapes.h
/// The Bullet shapes of the `bullet` backend's collision primitives (private to
/// lesplan::collision; Bullet is included only here and in bullet_collision_checker.cpp).

#include <btBulletCollisionCommon.h>

#include <Eigen/Geometry>
#include <memory>

#include "lesplan/robot/robot_model.h"

namespace lesplan::bullet {

/// The collision margin of the shapes whose margin lies inside their geometry (box, cylinder).
inline constexpr btScalar kMargin = 0.001;

/// `t` as a Bullet transform.
btTransform toBullet(const Eigen::Isometry3d& t);

/// The shape of primitive `p` (in its own frame: the caller poses it at p.origin), grown by
/// `inflate` in every direction: boxes, spheres, cylinders and capsules by their dimensions,
/// cones and convex hulls by their (outside) margin, so that each is the primitive's Minkowski
/// sum with a ball of radius `inflate` (the box's and cylinder's edges rounded by kMargin).
std::unique_ptr<btCollisionShape> makeShape(const CollisionPrimitive& p, double inflate);

}  // namespace lesplan::bullet
