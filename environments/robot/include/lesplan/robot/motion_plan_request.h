#pragma once
/// @file motion_plan_request.h
/// MoveIt motion-plan requests (moveit_msgs/MotionPlanRequest) written as YAML, as MoveIt and
/// MotionBenchMaker (Chamzas et al., RA-L 2022) save them: a start state and a joint-space goal.

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lesplan/core/types.h"
#include "lesplan/robot/pose_goal.h"
#include "lesplan/robot/srdf.h"

namespace lesplan {

/// One moveit_msgs/JointConstraint: the goal region position - toleranceBelow <= q <= position +
/// toleranceAbove of joint `joint` (`weight` is ignored).
struct JointGoal {
  std::string joint;
  double position = 0.0;
  double toleranceAbove = 0.0;
  double toleranceBelow = 0.0;
  /// Line of the constraint in the source (1-based; 0 when unknown), for messages.
  int line = 0;
};

/// One moveit_msgs/PositionConstraint of a goal: its region's shapes posed in `frame` (the
/// header's frame_id, resolved when the environment is built).
struct RequestPositionConstraint {
  PositionGoal goal;
  std::string frame;
  /// Line and key of the constraint in the source, for messages.
  int line = 0;
  std::string key;
};

/// One moveit_msgs/OrientationConstraint of a goal: its orientation given in `frame`.
struct RequestOrientationConstraint {
  OrientationGoal goal;
  std::string frame;
  int line = 0;
  std::string key;
};

/// A moveit_msgs/MotionPlanRequest restricted to what a joint-space planner uses:
/// - `group_name` (required), `allowed_planning_time` (optional, > 0), `num_planning_attempts`
///   and `planner_id` (optional; kept for reporting);
/// - `start_state.joint_state` name[i] -> position[i] (moveit_msgs/RobotState; a length
///   mismatch or a repeated name is an error; non-empty attached_collision_objects are an
///   error); `start_state.multi_dof_joint_state` may give the pose of the SRDF's virtual joint
///   (the base pose, as in MoveItScene; it replaces the scene's for planning, as MoveIt applies
///   the start state on top of the scene's state);
/// - `goal_constraints`: exactly one moveit_msgs/Constraints entry (more: "only one goal
///   constraint set is supported") whose `joint_constraints` are the goal (each joint once;
///   tolerances >= 0, a missing one is kDefaultJointTolerance), or whose
///   `position_constraints` and `orientation_constraints` are (a pose goal: not together with
///   joint constraints). A position constraint: header.frame_id (required), link_name,
///   target_point_offset (default 0), constraint_region.primitives (box, sphere or cylinder;
///   cone and PRISM are errors) with one primitive_poses entry each (meshes are an error), weight
///   (finite, > 0; missing: 1, what MoveIt uses for an unset weight). An orientation constraint:
///   header.frame_id (required), link_name, orientation (normalised), the three
///   absolute_*_axis_tolerance (required, >= 0), parameterization (0 XYZ Euler angles, default;
///   1 rotation vector), weight as above. Non-empty visibility_constraints are an error, as is
///   any constraint in `path_constraints` or `trajectory_constraints`;
/// - `max_velocity_scaling_factor` and `max_acceleration_scaling_factor` (optional, in [0, 1];
///   0 means not set, read as 1.0 by MoveIt's time parameterisations), for the trajectory.
/// Known and not used: workspace_parameters, pipeline_id, cartesian_speed_end_effector_link,
/// cartesian_speed_limited_link, max_cartesian_speed, a constraint set's name and a joint
/// constraint's weight (numbers must still be numbers); reference_trajectories with a warning
/// (MotionPlanRequest::warnings) when non-empty. Any other key, at any level, is an error
/// "<source>:<line>: <key>: unknown key 'x' in <message>; did you mean 'y'? (known: ...)", as is a
/// repeated key. Errors are lesplan::Error, one line: "<source>:<line>: <key>: <message>".
struct MotionPlanRequest {
  /// Tolerance of a JointConstraint that gives none (either side): 1e-3, the scale of MoveIt's
  /// default joint goal tolerance (its planning pipelines' default goal_joint_tolerance is 1e-4;
  /// MotionBenchMaker writes 1e-3 explicitly).
  static constexpr double kDefaultJointTolerance = 1e-3;

  /// The file or description the request was read from (starts every message).
  std::string source;
  std::string groupName;
  std::optional<double> allowedPlanningTime;
  std::optional<int> numPlanningAttempts;
  std::string plannerId;
  /// The request's scaling factors in (0, 1]; nullopt when absent or 0.
  std::optional<double> maxVelocityScaling;
  std::optional<double> maxAccelerationScaling;
  std::map<std::string, double> startJoints;
  /// The base pose (world <- root link) start_state.multi_dof_joint_state gives; nullopt when
  /// it gives none (or the virtual joint is fixed).
  std::optional<Eigen::Isometry3d> startBasePose;
  std::vector<JointGoal> goal;
  /// The pose goal (empty for a joint goal).
  std::vector<RequestPositionConstraint> positionGoal;
  std::vector<RequestOrientationConstraint> orientationGoal;
  /// One line per field read but ignored although it could matter (non-empty
  /// reference_trajectories), "<source>:<line>: <key>: ignored: ...".
  std::vector<std::string> warnings;

  /// Reads the request file at `path`; messages start with the path. `virtualJoint`: the SRDF's
  /// virtual joint placing the robot's root link (Srdf::virtualJoint), if any.
  static MotionPlanRequest fromYamlFile(const std::string& path,
                                        const std::optional<Srdf::VirtualJoint>& virtualJoint = {});
  /// Parses YAML text; `source` starts every message.
  static MotionPlanRequest fromYamlString(
      const std::string& text, const std::string& source = "motion plan request",
      const std::optional<Srdf::VirtualJoint>& virtualJoint = {});

  /// Whether the goal is a pose goal (position or orientation constraints).
  [[nodiscard]] bool hasPoseGoal() const {
    return !positionGoal.empty() || !orientationGoal.empty();
  }

  /// Checks that every goal joint is one of `groupJoints` (the planning group's joints, e.g.
  /// Srdf::groupJoints); throws "<source>:<line>: goal_constraints[0]...: joint 'x' is not a
  /// joint of group '<groupName>'" otherwise.
  void checkGoalJoints(const std::vector<std::string>& groupJoints) const;
  /// Checks that every start joint is one of `knownJoints` (the robot's joints: a start state
  /// usually lists joints outside the group, such as the fingers); throws naming the joint.
  void checkStartJoints(const std::vector<std::string>& knownJoints) const;
  /// The goal positions in the order of `groupJoints`; throws naming a group joint the goal does
  /// not constrain (and, by checkGoalJoints, a goal joint outside the group).
  [[nodiscard]] State goalState(const std::vector<std::string>& groupJoints) const;
  /// The start positions in the order of `groupJoints`; throws naming a group joint the start
  /// state does not give.
  [[nodiscard]] State startState(const std::vector<std::string>& groupJoints) const;
};

}  // namespace lesplan
