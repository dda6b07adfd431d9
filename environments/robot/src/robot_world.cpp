#include "lesplan/robot/robot_world.h"

#include <cmath>

namespace lesplan {

RobotWorld::RobotWorld(RobotModel robot, Scene scene, double padding, double resolution,
                       std::optional<AllowedCollisionMatrix> allowed)
    : robot_(std::move(robot)),
      scene_(std::move(scene)),
      padding_(padding),
      resolution_(resolution),
      stored_(allowed.has_value()),
      allowed_(std::move(allowed)) {
  trajectory_.planningFrame = robot_.links().front().name;
  if (!(padding >= 0) || !(padding <= kMaxGeometryMagnitude)) {
    throw Error("robot world: padding must be in [0, 1e4] m");
  }
  // Every obstacle, whichever reader made it (scene files, MoveIt planning scenes): finite and
  // bounded, so that no backend drops one.
  for (const Obstacle& o : scene_.obstacles)
    requireValidGeometry(o.shape, "obstacle '" + o.name + "'");
  for (const PointCloud& c : scene_.pointClouds) {
    if (c.radii.size() != c.points.size()) {
      throw Error("point cloud '" + c.name + "': one radius per point is needed");
    }
    CollisionPrimitive ball;
    for (std::size_t i = 0; i < c.points.size(); ++i) {
      ball.origin.translation() = c.points[i];
      ball.size.x() = c.radii[i];
      requireValidGeometry(ball, "point cloud '" + c.name + "'");
    }
  }
  if (!(resolution > 0) || !std::isfinite(resolution)) {
    throw Error("robot world: resolution must be > 0");
  }
  if (allowed_ && allowed_->numLinks() != robot_.numLinks()) {
    throw Error("robot world: allowed-collision matrix does not match the robot's links");
  }
}

const AllowedCollisionMatrix& RobotWorld::allowedCollisions(
    const std::function<AllowedCollisionMatrix(const RobotModel&)>& compute) const {
  std::call_once(once_, [&] {
    if (!allowed_) allowed_ = compute(robot_);
  });
  return *allowed_;
}

void RobotWorld::setTrajectorySettings(TrajectorySettings settings) {
  if (settings.planningFrame.empty()) settings.planningFrame = trajectory_.planningFrame;
  trajectory_ = std::move(settings);
}

}  // namespace lesplan
