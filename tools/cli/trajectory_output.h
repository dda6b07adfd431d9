#pragma once
/// @file trajectory_output.h
/// The time-parameterised trajectory of `lesplan plan` on a robot: limits from the URDF and a
/// MoveIt joint_limits.yaml, scaling from the flags or the MoveIt request, trajectory.yaml as a
/// moveit_msgs/RobotTrajectory and the summary's "trajectory" object.

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lesplan/core/time_parameterization.h"
#include "lesplan/lesplan.h"
#include "lesplan/robot/joint_limits_file.h"

namespace lesplan::cli {

/// The trajectory options of `plan`.
struct TrajectoryOptions {
  std::optional<double> velocityScaling;      ///< --velocity-scaling, in (0, 1]
  std::optional<double> accelerationScaling;  ///< --acceleration-scaling, in (0, 1]
  std::string jointLimits;                    ///< --joint-limits FILE
  double resampleDt = 0.1;                    ///< --resample-dt (MoveIt's resample_dt)
  double pathTolerance = 0.1;                 ///< --path-tolerance (MoveIt's path_tolerance)
};

/// Everything the trajectory needs, resolved before planning (so that bad limits files fail
/// before a long run): the joint limits, the scaling factors and where each came from.
struct TrajectorySetup {
  std::vector<std::string> jointNames;
  std::string frameId;
  JointMotionLimits limits;
  std::string jointLimitsFile;
  double velocityScaling = 1.0;
  double accelerationScaling = 1.0;
  std::string velocityScalingSource = "default";
  std::string accelerationScalingSource = "default";
  double resampleDt = 0.1;
  double pathTolerance = 0.1;
};

/// The trajectory of a path and how its blend deviation was found.
struct TimedPath {
  Trajectory trajectory;
  /// Times the deviation was halved because the blended trajectory collided.
  int halvings = 0;
};

/// The setup for a robot environment (a RobotWorld geometry); nullopt for other environments
/// (then --joint-limits is an error).
std::optional<TrajectorySetup> trajectorySetup(const Environment& env,
                                               const TrajectoryOptions& options);

/// The time-optimal trajectory along `path` (Trajectory::timeOptimal under setup's limits) with
/// corners blended within setup.pathTolerance, halved (below 1e-4: 0, the exact polyline) until
/// `valid` accepts the blended trajectory; after the limits' warnings (a default limit used, a
/// joint of the file the robot lacks), one line each on stderr. nullopt (and no warnings) for an
/// empty path.
std::optional<TimedPath> parameterizePath(const TrajectorySetup& setup,
                                          const std::vector<State>& path,
                                          const std::function<bool(const Trajectory&)>& valid);

/// trajectory.yaml: a moveit_msgs/RobotTrajectory whose joint_trajectory holds the trajectory
/// resampled at setup.resampleDt and at every waypoint (positions, velocities, accelerations,
/// time_from_start {sec, nanosec}); no points without a path. Numbers in shortest round-trip
/// form.
std::string trajectoryYaml(const TrajectorySetup& setup, const std::optional<TimedPath>& t);

/// summary.json's "trajectory": duration, points, scaling and limits with their sources.
nlohmann::json trajectoryJson(const TrajectorySetup& setup, const std::optional<TimedPath>& t);

}  // namespace lesplan::cli
