#pragma once
/// @file moveit_yaml.h
/// Private to lesplan::robot: reading the ROS message types shared by the MoveIt readers
/// (moveit_scene.cpp, motion_plan_request.cpp) from YAML, as MoveIt and MotionBenchMaker write
/// them. Every error is a lesplan::Error of one line, "<source>:<line>: <key>: <message>".

#include <Eigen/Geometry>
#include <map>
#include <string>
#include <vector>

#include "lesplan/environments/yaml_reader.h"
#include "lesplan/robot/robot_model.h"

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
/// or non-finite quaternion is an error.
[[nodiscard]] Eigen::Quaterniond readQuaternion(const YAML::Node& node, const std::string& key,
                                                const YamlReader& reader);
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

/// sensor_msgs/MultiDOFJointState: every transform must be the identity (see readRobotState); a
/// length mismatch between joint_names and transforms is an error. An absent node is accepted.
void readMultiDofJointState(const YAML::Node& node, const std::string& key,
                            const YamlReader& reader);

/// moveit_msgs/RobotState: its joint_state (readJointState). multi_dof_joint_state
/// (sensor_msgs/MultiDOFJointState: the pose of a virtual joint placing the robot in the world)
/// must give identity transforms: another pose would move the robot against the obstacles, which
/// lesplan does not do, so it is an error naming the joint (twist and wrench are not used).
/// is_diff is not used (a file's state is a difference to nothing); non-empty
/// attached_collision_objects are an error (lesplan does not attach objects to links).
[[nodiscard]] std::map<std::string, double> readRobotState(const YAML::Node& node,
                                                           const std::string& key,
                                                           const YamlReader& reader);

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

/// Whether the map `node` has the key `name`; false for an absent (undefined) node, on which
/// yaml-cpp's own queries throw.
[[nodiscard]] bool has(const YAML::Node& node, const std::string& name);

/// Whether `node` is an absent/null value or an empty list.
[[nodiscard]] bool emptyList(const YAML::Node& node);

}  // namespace lesplan::moveit_yaml
