#pragma once
/// @file sphere_arm.h
/// A robot world made of spheres among primitives, and its exact clearance: the oracle of the
/// collision conformance suite's robot tests.

#include <memory>

#include "lesplan/core/problem.h"
#include "lesplan/robot/robot_world.h"

namespace lesplan::testing {

/// A 4-joint arm (yaw, then three pitch joints; links of 2 to 4 spheres, radii 0.03 to 0.06 m,
/// about 1 m long) on a fixed base sphere, among an axis-aligned box, a rotated box, a sphere, a
/// cylinder and a capsule, with padding 0.01 and resolution 0.01 rad. The allowed-collision
/// matrix is adjacentLinkPairs(): links two joints apart are checked against each other.
[[nodiscard]] std::unique_ptr<Environment> sphereArmScene();

/// The exact clearance of a robot world whose link volumes are all spheres and whose obstacles
/// are boxes, spheres, cylinders and capsules, in double precision: the smallest of
/// - distance(sphere centre, obstacle inflated by the padding as RobotWorld states: boxes and
///   cylinders grown by it in every direction, spheres and capsules in radius) - sphere radius,
///   over robot spheres on moving links;
/// - |c_i - c_k| - r_i - r_k over spheres of link pairs outside the allowed-collision matrix
///   (the world's stored matrix; required) with at least one moving link.
/// Negative: penetration. Throws Error for another primitive type.
[[nodiscard]] double sphereRobotClearance(const RobotWorld& world, ConstStateRef q);

}  // namespace lesplan::testing
