#pragma once
/// @file robot_world.h
/// WorldGeometry of the manipulator environments: a robot model and its scene.

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include "lesplan/core/problem.h"
#include "lesplan/robot/allowed_collision_matrix.h"
#include "lesplan/robot/robot_model.h"
#include "lesplan/robot/scene.h"

namespace lesplan {

/// What a problem's files say about the trajectory of a plan (MoveIt's planning frame and the
/// request's scaling factors), for the programs that time-parameterise its path.
struct TrajectorySettings {
  /// The frame of the trajectory's header: the SRDF virtual joint's parent frame, or the URDF's
  /// root link when the environment knows no other (the default RobotWorld gives).
  std::string planningFrame;
  /// A motion-plan request's max_velocity_scaling_factor / max_acceleration_scaling_factor in
  /// (0, 1], with the file that gave them; nullopt when not given (or 0).
  std::optional<double> velocityScaling;
  std::optional<double> accelerationScaling;
  std::string scalingSource;
};

/// A robot among static obstacles. Configurations are the robot's active joint positions.
/// Thread safety: immutable after construction except the lazily computed allowed-collision
/// matrix, which is computed once under std::call_once; share it freely between checkers.
class RobotWorld final : public WorldGeometry {
 public:
  static constexpr const char* kKind = "robot";

  /// padding >= 0: clearance added around the scene obstacles (robot-vs-scene only; self-collision
  /// uses the bare link volumes). resolution > 0: the stated edge-check spacing (joint space,
  /// radians) for backends that check motions by sampling. `allowed`: the stored
  /// allowed-collision matrix, or nullopt to have it computed when first needed.
  RobotWorld(RobotModel robot, Scene scene, double padding, double resolution,
             std::optional<AllowedCollisionMatrix> allowed);

  [[nodiscard]] std::string kind() const override { return kKind; }
  /// The robot's active joint names, in configuration order.
  [[nodiscard]] std::vector<std::string> coordinateNames() const override {
    return robot_.jointNames();
  }
  [[nodiscard]] const RobotModel& robot() const { return robot_; }
  [[nodiscard]] const Scene& scene() const { return scene_; }
  [[nodiscard]] double padding() const { return padding_; }
  [[nodiscard]] double resolution() const { return resolution_; }
  /// The trajectory settings; planningFrame is the robot's root link unless set.
  [[nodiscard]] const TrajectorySettings& trajectorySettings() const { return trajectory_; }
  /// Sets them while the environment is built (before the world is shared); an empty
  /// planningFrame keeps the root link.
  void setTrajectorySettings(TrajectorySettings settings);

  /// The stored matrix, or the one computed by `compute` on the first call (thread-safe, once).
  [[nodiscard]] const AllowedCollisionMatrix& allowedCollisions(
      const std::function<AllowedCollisionMatrix(const RobotModel&)>& compute) const;
  [[nodiscard]] bool hasStoredAllowedCollisions() const { return stored_; }

 private:
  RobotModel robot_;
  Scene scene_;
  double padding_;
  double resolution_;
  bool stored_;
  TrajectorySettings trajectory_;
  mutable std::once_flag once_;
  mutable std::optional<AllowedCollisionMatrix> allowed_;
};

}  // namespace lesplan
