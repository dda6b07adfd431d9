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
  if (!(padding >= 0) || !std::isfinite(padding)) throw Error("robot world: padding must be >= 0");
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

}  // namespace lesplan
