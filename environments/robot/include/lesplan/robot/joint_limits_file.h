#pragma once
/// @file joint_limits_file.h
/// MoveIt's joint_limits.yaml (written by the MoveIt Setup Assistant next to the SRDF): per-joint
/// velocity and acceleration limits that override or add to the URDF's, for time
/// parameterisation.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lesplan/core/types.h"
#include "lesplan/robot/robot_model.h"

namespace lesplan {

/// A parsed joint_limits.yaml:
/// ```
/// default_velocity_scaling_factor: 0.1        # optional, in (0, 1]
/// default_acceleration_scaling_factor: 0.1    # optional, in (0, 1]
/// joint_limits:
///   panda_joint1:
///     has_velocity_limits: true
///     max_velocity: 2.175
///     has_acceleration_limits: true
///     max_acceleration: 3.75
/// ```
/// A joint's max_velocity (max_acceleration) applies unless its has_velocity_limits
/// (has_acceleration_limits) is false; it must then be a finite number > 0. has_X_limits: false
/// turns the limit off (the URDF's too, as MoveIt does). The other keys MoveIt and ros2_control
/// define (has_position_limits, min_position, max_position, has_jerk_limits, max_jerk,
/// has_effort_limits, max_effort, has_deceleration_limits, max_deceleration, angle_wraparound,
/// has_soft_limits, k_position, k_velocity, soft_lower_limit, soft_upper_limit) are accepted
/// and checked for type, not used. Any other key is an error "<source>:<line>: <key>: unknown
/// key (valid keys: ...)"; so are a missing joint_limits map, a repeated key and a value of the
/// wrong type (lesplan::Error, one line).
struct JointLimitsFile {
  struct Joint {
    /// The limits that apply (nullopt: none given).
    std::optional<double> maxVelocity;
    std::optional<double> maxAcceleration;
    /// has_velocity_limits / has_acceleration_limits written as false.
    bool velocityOff = false;
    bool accelerationOff = false;
    /// The joint's line in the file (1-based).
    int line = 0;
  };
  std::string source;
  std::map<std::string, Joint> joints;
  std::optional<double> defaultVelocityScaling;
  std::optional<double> defaultAccelerationScaling;

  static JointLimitsFile fromYamlFile(const std::string& path);
  static JointLimitsFile fromYamlString(const std::string& text,
                                        const std::string& source = "joint limits");
};

/// The velocity limit of a joint no file limits (rad/s or m/s) and the acceleration limit of a
/// joint no joint_limits.yaml limits (rad/s^2 or m/s^2): 1.0, the defaults of MoveIt's time
/// parameterisations (DEFAULT_VEL_MAX and DEFAULT_ACCEL_MAX of its trajectory_processing).
inline constexpr double kDefaultMaxVelocity = 1.0;
inline constexpr double kDefaultMaxAcceleration = 1.0;

/// The velocity and acceleration limits of a robot's active joints, in configuration order, with
/// where each came from ("joint_limits", "urdf" or "default").
struct JointMotionLimits {
  State maxVelocity;
  State maxAcceleration;
  std::vector<std::string> velocitySource;
  std::vector<std::string> accelerationSource;
  /// One line each: a joint of the file the robot does not have (ignored), and the joints that
  /// got a default limit.
  std::vector<std::string> warnings;
};

/// The limits of `robot`'s active joints: the file's (when given and on) over the URDF's
/// velocity limit (when > 0 and not turned off by the file) over kDefaultMaxVelocity /
/// kDefaultMaxAcceleration. `file` may be null (no joint_limits.yaml).
[[nodiscard]] JointMotionLimits resolveJointMotionLimits(const RobotModel& robot,
                                                         const JointLimitsFile* file);

}  // namespace lesplan
