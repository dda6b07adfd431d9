#include "lesplan/testing/sphere_arm.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "lesplan/core/goal.h"
#include "lesplan/core/objective.h"

namespace lesplan::testing {
namespace {

constexpr const char* kArmUrdf = R"(<robot name="sphere_arm">
  <link name="base"><collision><geometry><sphere radius="0.08"/></geometry></collision></link>
  <link name="l1"><collision><origin xyz="0 0 0.1"/><geometry><sphere radius="0.06"/></geometry></collision></link>
  <link name="l2">
    <collision><origin xyz="0 0 0.05"/><geometry><sphere radius="0.05"/></geometry></collision>
    <collision><origin xyz="0 0 0.15"/><geometry><sphere radius="0.05"/></geometry></collision>
    <collision><origin xyz="0 0 0.25"/><geometry><sphere radius="0.05"/></geometry></collision>
    <collision><origin xyz="0 0 0.35"/><geometry><sphere radius="0.05"/></geometry></collision>
  </link>
  <link name="l3">
    <collision><origin xyz="0 0 0.05"/><geometry><sphere radius="0.04"/></geometry></collision>
    <collision><origin xyz="0 0 0.15"/><geometry><sphere radius="0.04"/></geometry></collision>
    <collision><origin xyz="0 0 0.25"/><geometry><sphere radius="0.04"/></geometry></collision>
  </link>
  <link name="l4">
    <collision><origin xyz="0 0 0.04"/><geometry><sphere radius="0.03"/></geometry></collision>
    <collision><origin xyz="0.02 0 0.1"/><geometry><sphere radius="0.03"/></geometry></collision>
  </link>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.05"/>
    <axis xyz="0 0 1"/><limit lower="-3.1" upper="3.1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.15"/>
    <axis xyz="0 1 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <joint name="j3" type="revolute"><parent link="l2"/><child link="l3"/><origin xyz="0 0 0.4" rpy="0.3 0 0"/>
    <axis xyz="0 1 0"/><limit lower="-2.6" upper="2.6" effort="1" velocity="1"/></joint>
  <joint name="j4" type="revolute"><parent link="l3"/><child link="l4"/><origin xyz="0 0 0.3"/>
    <axis xyz="0.6 0.8 0"/><limit lower="-2.6" upper="2.6" effort="1" velocity="1"/></joint>
</robot>)";

CollisionPrimitive primitive(CollisionPrimitive::Type type, Eigen::Vector3d size,
                             Eigen::Vector3d centre,
                             Eigen::Vector3d rpy = Eigen::Vector3d::Zero()) {
  CollisionPrimitive p;
  p.type = type;
  p.size = size;
  p.origin = Eigen::Isometry3d::Identity();
  p.origin.linear() = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                       Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                          .toRotationMatrix();
  p.origin.translation() = centre;
  return p;
}

Scene armScene() {
  using T = CollisionPrimitive::Type;
  Scene s;
  s.obstacles = {
      {"table", primitive(T::kBox, {0.5, 0.6, 0.05}, {0.55, 0.0, 0.3})},
      {"tilted", primitive(T::kBox, {0.2, 0.3, 0.4}, {-0.3, 0.45, 0.6}, {0.4, -0.3, 0.9})},
      {"ball", primitive(T::kSphere, {0.12, 0, 0}, {0.0, -0.55, 0.8})},
      {"post", primitive(T::kCylinder, {0.06, 0.8, 0}, {-0.5, -0.3, 0.4}, {0.2, 0.1, 0})},
      {"bar", primitive(T::kCapsule, {0.04, 0.7, 0}, {0.1, 0.3, 1.05}, {1.4, 0.2, 0.3})},
  };
  return s;
}

/// Distance from p to an obstacle inflated by `pad` (0 inside).
double obstacleDistance(const CollisionPrimitive& o, const Eigen::Vector3d& p, double pad) {
  const Eigen::Vector3d local = o.origin.inverse() * p;
  using T = CollisionPrimitive::Type;
  switch (o.type) {
    case T::kBox: {
      const Eigen::Vector3d half = o.size / 2 + Eigen::Vector3d::Constant(pad);
      return (local.cwiseAbs() - half).cwiseMax(0.0).norm();
    }
    case T::kSphere:
      return std::max(0.0, local.norm() - o.size.x() - pad);
    case T::kCylinder: {
      const double radial = std::max(0.0, local.head<2>().norm() - o.size.x() - pad);
      const double along = std::max(0.0, std::abs(local.z()) - o.size.y() / 2 - pad);
      return std::hypot(radial, along);
    }
    case T::kCapsule: {
      const double z = std::clamp(local.z(), -o.size.y() / 2, o.size.y() / 2);
      return std::max(0.0, (local - Eigen::Vector3d(0, 0, z)).norm() - o.size.x() - pad);
    }
    default:
      throw Error("sphereRobotClearance: obstacles must be boxes, spheres, cylinders or capsules");
  }
}

/// Whether link i moves with the configuration (an active joint on its path to the root).
std::vector<char> movingLinks(const RobotModel& robot) {
  std::vector<char> moving(static_cast<std::size_t>(robot.numLinks()), 0);
  for (std::size_t i = 0; i < moving.size(); ++i) {
    const RobotLink& l = robot.links()[i];
    moving[i] = l.parent >= 0 && (l.variable >= 0 || moving[static_cast<std::size_t>(l.parent)]);
  }
  return moving;
}

}  // namespace

std::unique_ptr<Environment> sphereArmScene() {
  RobotModel robot = RobotModel::fromUrdfString(kArmUrdf, {"j1", "j2", "j3", "j4"});
  AllowedCollisionMatrix allowed = adjacentLinkPairs(robot);
  const State lower = robot.lower(), upper = robot.upper();
  State start = State::Zero(4), goal(4);
  goal << 1.0, 0.5, 0.5, 0.0;
  auto world =
      std::make_unique<RobotWorld>(std::move(robot), armScene(), 0.01, 0.01, std::move(allowed));
  return std::make_unique<Environment>(Environment{
      "sphere-arm",
      Problem{RealVectorSpace(lower, upper), start, std::make_unique<GoalState>(goal, 0.0),
              std::make_unique<PathLengthObjective>(4)},
      0.5, "bullet", std::move(world)});
}

double sphereRobotClearance(const RobotWorld& world, ConstStateRef q) {
  const RobotModel& robot = world.robot();
  if (!world.hasStoredAllowedCollisions()) {
    throw Error("sphereRobotClearance: the world must store its allowed-collision matrix");
  }
  const AllowedCollisionMatrix& allowed =
      world.allowedCollisions([](const RobotModel&) -> AllowedCollisionMatrix {
        throw Error("sphereRobotClearance: no stored allowed-collision matrix");
      });
  std::vector<Eigen::Isometry3d> poses(static_cast<std::size_t>(robot.numLinks()));
  robot.forwardKinematics(q, poses);
  const std::vector<char> moving = movingLinks(robot);
  double clearance = kInfinity;
  for (int i = 0; i < robot.numLinks(); ++i) {
    const RobotLink& li = robot.links()[static_cast<std::size_t>(i)];
    for (const CollisionPrimitive& a : li.collisions) {
      if (a.type != CollisionPrimitive::Type::kSphere) {
        throw Error("sphereRobotClearance: link '" + li.name + "' has a volume that is no sphere");
      }
      const Eigen::Vector3d ca = poses[static_cast<std::size_t>(i)] * a.origin.translation();
      if (moving[static_cast<std::size_t>(i)]) {
        for (const Obstacle& o : world.scene().obstacles) {
          clearance =
              std::min(clearance, obstacleDistance(o.shape, ca, world.padding()) - a.size.x());
        }
      }
      for (int k = i + 1; k < robot.numLinks(); ++k) {
        if (allowed.allowed(i, k) ||
            !(moving[static_cast<std::size_t>(i)] || moving[static_cast<std::size_t>(k)])) {
          continue;
        }
        for (const CollisionPrimitive& b : robot.links()[static_cast<std::size_t>(k)].collisions) {
          const Eigen::Vector3d cb = poses[static_cast<std::size_t>(k)] * b.origin.translation();
          clearance = std::min(clearance, (ca - cb).norm() - a.size.x() - b.size.x());
        }
      }
    }
  }
  return clearance;
}

}  // namespace lesplan::testing
