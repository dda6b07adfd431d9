#pragma once
/// @file moveit_scene.h
/// MoveIt planning scenes (moveit_msgs/PlanningScene) written as YAML, as MoveIt and
/// MotionBenchMaker (Chamzas et al., RA-L 2022) save them, read into lesplan's Scene.

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lesplan/robot/allowed_collision_matrix.h"
#include "lesplan/robot/robot_model.h"
#include "lesplan/robot/scene.h"
#include "lesplan/robot/srdf.h"

namespace lesplan {

/// A moveit_msgs/PlanningScene read against a robot. The fields read:
/// - `world.collision_objects` (moveit_msgs/CollisionObject): each object's shapes become
///   obstacles posed in the world frame (the robot's root frame unless robot_state moves the
///   base). The frame `header.frame_id` is resolved as
///   (1) the root link or a link rigidly fixed to it (no movable joint on the way; a link behind
///   a movable joint is an error naming it), posed by the base pose, (2) a
///   `fixed_frame_transforms` frame
///   (geometry_msgs/TransformStamped: `child_frame_id` posed relative to `header.frame_id`, a
///   known frame; given the other way round, a known child defines its unknown parent), (3)
///   "world", "" or the virtual joint's parent frame as the world frame (without a base pose:
///   when not defined otherwise); any other frame is an error naming it. A shape's pose is frame *
///   `pose` (optional; identity) * its `primitive_poses[k]` / `mesh_poses[k]` (one per shape).
///   shape_msgs/SolidPrimitive `type` is 1..4 or box/sphere/cylinder/cone (any case); `dimensions`
///   are BOX [x, y, z] (full lengths), SPHERE [radius], CYLINDER and CONE [height, radius] (axis z,
///   centred at half height), all > 0. A shape_msgs/Mesh (`vertices`, `triangles[].vertex_indices`)
///   becomes a convex-mesh primitive of the vertices its triangles use: lesplan checks against its
///   convex hull; no triangles or fewer than 4 distinct vertices is an error. `operation` (0 ADD,
///   1 REMOVE, 2 APPEND, 3 MOVE, or add/remove/append/move; default ADD): ADD adds the object,
///   replacing one with the same id; APPEND adds shapes to it (or adds it); REMOVE removes it (an
///   unknown id is an error; an empty id removes every object); MOVE is an error ("not
///   supported"). Planes and octomaps are errors ("not supported"); subframes are ignored.
///   Obstacles are named `<id>` when the object has one shape, else `<id>/<k>` (k from 0,
///   primitives before meshes, in order), in the order objects were first added.
/// - `robot_state` (moveit_msgs/RobotState): `joint_state` name[i] -> position[i]
///   (sensor_msgs/JointState); a length mismatch or a repeated name is an error. Names are not
///   checked against the robot (a scene lists every joint, fingers included).
///   `multi_dof_joint_state` (sensor_msgs/MultiDOFJointState) may give the pose of the SRDF's
///   virtual joint (`virtualJoint`), the base pose (world <- root link; see
///   moveit_yaml::readMultiDofJointState for what is an error and what a warning); any other
///   joint name is an error. attached_collision_objects are an error.
/// - `allowed_collision_matrix` (moveit_msgs/AllowedCollisionMatrix): `entry_names` and the
///   square, symmetric `entry_values` (rows as lists of booleans or as {enabled: [...]}, the
///   ROS form); each true entry off the diagonal is an allowed link pair. `default_entry_values`
///   true allows the name with every other link. Every name must be a link of the robot.
/// - known and not used: `name`, `robot_model_name`, `is_diff`, `object_colors`, a collision
///   object's `type`, `subframe_names` and `subframe_poses`, headers' `seq` and `stamp`, joint
///   states' `velocity` and `effort`; `link_padding` and `link_scale` too, with a warning
///   (MoveItScene::warnings) naming the links whose padding is not 0 or scale not 1.
/// Every key at every level is a field of its message (moveit_yaml.h, messages::); any other is
/// an error "<source>:<line>: <key>: unknown key 'x' in <message>; did you mean 'y'? (known:
/// ...)", as is a repeated key. Numeric fields must be numbers even when not used.
/// Errors are lesplan::Error, one line: "<source>:<line>: <key>: <message>".
struct MoveItScene {
  /// `robot_model_name` as written (makeMoveItEnvironment warns when it is not the URDF's robot).
  std::string robotModelName;
  Scene scene;
  std::map<std::string, double> jointPositions;
  /// The base pose (world <- root link) robot_state's multi_dof_joint_state gives the virtual
  /// joint; nullopt when it gives none (or the joint is fixed).
  std::optional<Eigen::Isometry3d> basePose;
  /// The frames fixed to the robot's root (the fixed_frame_transforms frames, 'world', the links
  /// rigidly fixed to the root), each posed in the world frame (links at basePose): where a
  /// request's constraint headers may point.
  std::map<std::string, Eigen::Isometry3d> frames;
  /// Allowed pairs of robot link names, each once, in matrix order (row < column).
  std::vector<std::pair<std::string, std::string>> allowedPairs;
  /// One line per field read but ignored although it changes the problem (non-zero link_padding,
  /// link_scale other than 1), "<source>:<line>: <key>: ignored: ...".
  std::vector<std::string> warnings;

  /// Reads the scene file at `path`; messages start with the path. `virtualJoint`: the SRDF's
  /// virtual joint placing `robot`'s root link (Srdf::virtualJoint), if any.
  static MoveItScene fromYamlFile(const std::string& path, const RobotModel& robot,
                                  const std::optional<Srdf::VirtualJoint>& virtualJoint = {});
  /// Parses YAML text; `source` starts every message.
  static MoveItScene fromYamlString(const std::string& text, const RobotModel& robot,
                                    const std::string& source = "moveit scene",
                                    const std::optional<Srdf::VirtualJoint>& virtualJoint = {});

  /// Allows every pair of allowedPairs in `acm` (sized for `robot`) with reason "moveit scene".
  /// Throws Error for a link `robot` does not have or a matrix of another size.
  void addAllowedPairs(AllowedCollisionMatrix& acm, const RobotModel& robot) const;
};

}  // namespace lesplan
