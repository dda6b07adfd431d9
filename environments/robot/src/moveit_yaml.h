#pragma once
/// @file moveit_yaml.h
/// Private to lesplan::robot: reading the ROS message types shared by the MoveIt readers
/// (moveit_scene.cpp, motion_plan_request.cpp) from YAML, as MoveIt and MotionBenchMaker write
/// them. Every error is a lesplan::Error of one line, "<source>:<line>: <key>: <message>".

#include <Eigen/Geometry>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lesplan/environments/yaml_reader.h"
#include "lesplan/robot/robot_model.h"
#include "lesplan/robot/srdf.h"

namespace lesplan::moveit_yaml {

/// The fields of a ROS message as YAML keys: `name` names the message type in messages
/// ("planning scene").
struct MessageType {
  std::string name;
  std::vector<std::string> fields;
};

/// The field lists of the moveit_msgs, shape_msgs, geometry_msgs and std_msgs messages the
/// MoveIt readers accept (the union over ROS 1 Noetic and ROS 2 revisions, so a file as MoveIt
/// or MotionBenchMaker writes it loads).
namespace messages {
extern const MessageType kPlanningScene, kPlanningSceneWorld, kCollisionObject, kRobotState,
    kJointState, kMultiDofJointState, kAllowedCollisionMatrix, kObjectColor, kColorRgba,
    kLinkPadding, kLinkScale, kOctomapWithPose, kOctomap, kObjectType, kSolidPrimitive, kMesh,
    kMotionPlanRequest, kConstraints, kJointConstraint, kPositionConstraint, kBoundingVolume,
    kOrientationConstraint, kWorkspaceParameters, kTrajectoryConstraints, kHeader, kStamp,
    kTransformStamped;
}  // namespace messages

/// The unknown-key check for a message (YamlReader::checkKeys with the message's name): `node`
/// must be a map of its fields, each once; otherwise "<source>:<line>: <key>: unknown key 'x' in
/// <message>; did you mean 'y'? (known: ...)".
void checkFields(const YAML::Node& node, const std::string& key, const YamlReader& reader,
                 const MessageType& type);

/// Checks that the optional field `name` of `node`, when present and not null, is a number
/// (the value is not used).
void checkNumber(const YAML::Node& node, const std::string& key, const std::string& name,
                 const YamlReader& reader);
/// Checks that the optional field `name` of `node`, when present, is a scalar (the value is not
/// used).
void checkScalar(const YAML::Node& node, const std::string& key, const std::string& name,
                 const YamlReader& reader);

/// Loads YAML text holding one message of `type` (a scene, a request): throws
/// "<source>:<line>: malformed YAML: ..." for malformed YAML, and an error naming the message
/// when the document is not a mapping or holds a key that is not a field of `type`.
[[nodiscard]] YAML::Node loadMessage(const std::string& text, const YamlReader& reader,
                                     const MessageType& type);
/// The text of the file at `path`; throws "cannot read <what> '<path>'".
[[nodiscard]] std::string readFile(const std::string& path, const std::string& what);

/// A geometry_msgs/Point or Vector3: a list [x, y, z] or a map {x:, y:, z:} (missing map
/// components are 0, as in a ROS message).
[[nodiscard]] Eigen::Vector3d readPoint(const YAML::Node& node, const std::string& key,
                                        const YamlReader& reader);
/// A geometry_msgs/Quaternion: a list [x, y, z, w] or a map {x:, y:, z:, w:}, normalised. A zero
/// or non-finite quaternion is an error. `norm`, when given, receives the norm as written.
[[nodiscard]] Eigen::Quaterniond readQuaternion(const YAML::Node& node, const std::string& key,
                                                const YamlReader& reader, double* norm = nullptr);
/// A geometry_msgs/Pose {position, orientation}; a missing position is 0, a missing orientation
/// the identity.
[[nodiscard]] Eigen::Isometry3d readPose(const YAML::Node& node, const std::string& key,
                                         const YamlReader& reader);
/// A geometry_msgs/Transform {translation, rotation}, with the defaults of readPose.
[[nodiscard]] Eigen::Isometry3d readTransform(const YAML::Node& node, const std::string& key,
                                              const YamlReader& reader);

/// The `frame_id` of a std_msgs/Header map (optional; "" when absent), without a leading '/'.
[[nodiscard]] std::string readFrameId(const YAML::Node& header, const std::string& key,
                                      const YamlReader& reader);

/// sensor_msgs/JointState: name[i] -> position[i]. A length mismatch or a repeated name is an
/// error; velocity and effort (lists of numbers) and header are not used. An absent node gives an
/// empty map.
[[nodiscard]] std::map<std::string, double> readJointState(const YAML::Node& node,
                                                           const std::string& key,
                                                           const YamlReader& reader);

/// A quaternion whose norm differs from 1 by more than this is normalised with a warning.
inline constexpr double kQuaternionNormTolerance = 1e-6;

/// sensor_msgs/MultiDOFJointState, as MoveIt's robotStateMsgToRobotState applies it: the pose of
/// the SRDF's virtual joint `virtualJoint` (world <- root link), or nullopt when the state names
/// no joint (absent, or empty lists) or the joint is fixed. Errors: joint_names and transforms of
/// different lengths; a name that is not the virtual joint (naming the one there is); without a
/// virtual joint, a transform other than the identity (identities are accepted: nothing moves);
/// a name given twice; header.frame_id other than "", "world" or the virtual joint's
/// parent_frame; a zero or non-finite quaternion. Warnings (appended to `warnings`, one line
/// each "<source>:<line>: <key>: ..."): a quaternion whose norm differs from 1 by more than
/// kQuaternionNormTolerance (normalised, as MoveIt's FloatingJointModel does); a fixed joint with
/// a pose other than the identity (ignored: a fixed joint has no variables); for a planar joint,
/// a z translation or a rotation not about z (dropped: the pose kept is x, y and MoveIt's
/// PlanarJointModel theta, the rotation angle times the z component of its unit axis). twist and
/// wrench are not used.
[[nodiscard]] std::optional<Eigen::Isometry3d> readMultiDofJointState(
    const YAML::Node& node, const std::string& key, const YamlReader& reader,
    const std::optional<Srdf::VirtualJoint>& virtualJoint, std::vector<std::string>& warnings);

/// What a moveit_msgs/RobotState gives: joint positions, and the base pose its
/// multi_dof_joint_state gives (nullopt when none).
struct RobotStateFields {
  std::map<std::string, double> jointPositions;
  std::optional<Eigen::Isometry3d> basePose;
};

/// moveit_msgs/RobotState: its joint_state (readJointState) and multi_dof_joint_state
/// (readMultiDofJointState). is_diff is not used (as in MoveIt, a request's start state is applied
/// on top of the scene's state either way); non-empty attached_collision_objects are an error
/// (lesplan does not attach objects to links).
[[nodiscard]] RobotStateFields readRobotState(const YAML::Node& node, const std::string& key,
                                              const YamlReader& reader,
                                              const std::optional<Srdf::VirtualJoint>& virtualJoint,
                                              std::vector<std::string>& warnings);

/// The poses list `name` of `object` (a collision object, a bounding volume) with `count` shapes,
/// one pose each; an absent or empty list is accepted when count is 0.
[[nodiscard]] std::vector<Eigen::Isometry3d> readPoses(const YAML::Node& object,
                                                       const std::string& key,
                                                       const std::string& name, std::size_t count,
                                                       const YamlReader& reader);
/// A shape_msgs/SolidPrimitive (type 1 box, 2 sphere, 3 cylinder, 4 cone, or their names;
/// dimensions > 0): a box, sphere, cylinder or cone CollisionPrimitive (cylinder and cone size
/// (radius, height)). PRISM (5) is an error.
[[nodiscard]] CollisionPrimitive readPrimitive(const YAML::Node& node, const std::string& key,
                                               const YamlReader& reader);
/// A shape_msgs/Mesh (`vertices`, `triangles[].vertex_indices` or bare index triples) as a
/// convex-mesh CollisionPrimitive over the distinct vertices its triangles use (at least 4).
[[nodiscard]] CollisionPrimitive readMesh(const YAML::Node& node, const std::string& key,
                                          const YamlReader& reader);

/// Whether the map `node` has the key `name`; false for an absent (undefined) node, on which
/// yaml-cpp's own queries throw.
[[nodiscard]] bool has(const YAML::Node& node, const std::string& name);

/// Whether `node` is an absent/null value or an empty list.
[[nodiscard]] bool emptyList(const YAML::Node& node);

}  // namespace lesplan::moveit_yaml
