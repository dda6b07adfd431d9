#pragma once
/// @file moveit_environment.h
/// Planning problems as MoveIt writes them: a robot (URDF, SRDF, planning group), a planning
/// scene (moveit_msgs/PlanningScene YAML) and a motion-plan request (moveit_msgs/MotionPlanRequest
/// YAML), as in MotionBenchMaker's problem sets.

#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "lesplan/core/problem.h"
#include "lesplan/robot/pose_goal.h"

namespace lesplan {

/// A start or goal given in an environment file instead of the request's: a state, or a named
/// state of the SRDF (`{named: ready}`).
struct MoveItStateChoice {
  std::vector<double> values;
  std::string named;
  [[nodiscard]] bool given() const { return !values.empty() || !named.empty(); }
};

/// A pose goal given instead of the request's goal (`lesplan plan --goal-pose`), as MoveIt's
/// kinematic_constraints::constructGoalConstraints builds one: the origin of `link` within a
/// sphere of radius positionTolerance around `position`, and its orientation within
/// orientationTolerance per XYZ Euler angle of `orientation`, both in the planning frame (the
/// world: the robot's root frame unless a base pose moves the robot).
struct MoveItPoseTarget {
  std::string link;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  /// MoveIt's MoveGroupInterface defaults (goal_position_tolerance, goal_orientation_tolerance).
  double positionTolerance = 1e-4;
  double orientationTolerance = 1e-3;
};

/// What a `type: moveit` environment (file keys, or `lesplan plan --urdf ... --request ...`)
/// holds. Paths are as given (package:// URIs allowed for urdf and srdf).
struct MoveItProblemSpec {
  std::string name;
  std::string urdf;
  std::string srdf;
  /// The SRDF planning group whose joints form a configuration; empty: the request's group_name.
  std::string group;
  std::string scene;    ///< optional: no obstacles, every joint not planned for at 0
  std::string request;  ///< required unless both start and goal are given
  std::vector<std::string> packagePaths;
  /// Edge-check spacing in joint space (radians or metres); 0.01 when unset.
  std::optional<double> resolution;
  /// Range; OMPL's default when unset: 0.2 times the diagonal of the joint-limit box.
  std::optional<double> eta;
  std::string collision = "bullet";
  /// Clearance around the scene's obstacles (metres).
  double padding = 0.0;
  MoveItStateChoice start;
  MoveItStateChoice goal;
  /// A pose goal replacing the request's goal (not with `goal`).
  std::optional<MoveItPoseTarget> goalPose;
  /// How a pose goal (goalPose or the request's position and orientation constraints) is planned
  /// to: the region, or the collision-free one of nearestIkSolutions inverse-kinematics solutions
  /// (drawn from a generator seeded 1) nearest the start (see PoseGoalMode, NearestIkGoal).
  /// Ignored for joint goals.
  PoseGoalMode poseGoalMode = PoseGoalMode::kRegion;
  int nearestIkSolutions = kDefaultNearestIkSolutions;
  /// Values of joints the URDF declares fixed in the scene's robot_state or the request's
  /// start_state: false: ignored (listed in Environment::ignoredJoints); true: an error.
  bool strict = false;
};

/// Builds the environment:
/// - the robot from the URDF (meshes through package://, file:// or relative paths, searched in
///   packagePaths, ROS_PACKAGE_PATH and AMENT_PREFIX_PATH's share/), the configuration from the
///   SRDF group's joints (in the model's tree order), the SRDF checked against the model;
/// - obstacles from the scene's world.collision_objects; joints the problem does not plan for
///   held at the scene's robot_state (then the request's start_state) values; values of joints
///   the URDF declares fixed are ignored and listed in Environment::ignoredJoints (an error with
///   spec.strict); a name that is no joint of the URDF is an error naming the joint and the file;
/// - the base pose (the SRDF virtual joint's pose, world <- root link): the request's
///   start_state.multi_dof_joint_state, else the scene's robot_state one (MoveIt applies the
///   start state on top of the scene's); the robot model carries it (RobotModel::withBasePose),
///   so collision checking, pose goals and views place the robot there; scene obstacles posed in
///   a robot link's frame are placed with the scene's base pose;
/// - the allowed-collision matrix: adjacent links, the SRDF's disable_collisions and the scene's
///   allowed_collision_matrix;
/// - the start from the request's start_state (without a request: the scene's robot_state, when
///   it gives every planned joint); the goal from `goalPose` when given, else from
///   goal_constraints[0]'s joint constraints: with every planned joint constrained, the largest
///   ball inside the tolerance box (a conservative point goal: every state it accepts satisfies the
///   constraints), else the box (unconstrained joints span their limits); or from its position and
///   orientation constraints, a PoseGoal (all on one link; regions and orientations given in
///   'world', a link fixed to the root (at the planned base pose) or a fixed_frame_transforms
///   frame of the scene, posed in the world frame; the robot's held joints at their held
///   positions);
/// - objective: path length in joint space.
/// Throws Error naming the file and the problem (unknown joints, unsupported constraints, ...).
[[nodiscard]] std::unique_ptr<Environment> makeMoveItEnvironment(const MoveItProblemSpec& spec);

/// The pose target of `link` at `pose` (x, y, z, qx, qy, qz, qw) with its tolerances (MoveIt's
/// defaults where unset), the quaternion normalised. Throws Error for a value that is not finite
/// or a zero quaternion ("WHAT: ..."), or a tolerance that is not finite and > 0 (named by
/// `toleranceNames`: position's, orientation's), as `plan --goal-pose` and Python's goal_pose
/// report them.
[[nodiscard]] MoveItPoseTarget makePoseTarget(std::string link, const std::array<double, 7>& pose,
                                              std::optional<double> positionTolerance,
                                              std::optional<double> orientationTolerance,
                                              const std::string& what,
                                              const std::array<std::string, 2>& toleranceNames);

/// A MotionBenchMaker problem set: the pairs DIR/sceneNNNN.yaml + DIR/requestNNNN.yaml, in order
/// of their number; at most maxProblems (0: all). Throws Error for a missing directory, a scene
/// without its request (or the reverse), or an empty set.
struct MoveItProblemFiles {
  std::string id;  ///< "0001"
  std::string scene;
  std::string request;
};
[[nodiscard]] std::vector<MoveItProblemFiles> listProblemSet(const std::string& directory,
                                                             std::size_t maxProblems = 0);

}  // namespace lesplan
