#include "moveit_yaml.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "lesplan/core/text_file.h"

namespace lesplan::moveit_yaml {

namespace messages {
const MessageType kPlanningScene{
    "planning scene",
    {"name", "robot_state", "robot_model_name", "fixed_frame_transforms",
     "allowed_collision_matrix", "link_padding", "link_scale", "object_colors", "world",
     "is_diff"}};
const MessageType kPlanningSceneWorld{"planning scene world", {"collision_objects", "octomap"}};
const MessageType kCollisionObject{
    "collision object",
    {"header", "pose", "id", "type", "primitives", "primitive_poses", "meshes", "mesh_poses",
     "planes", "plane_poses", "subframe_names", "subframe_poses", "operation"}};
const MessageType kRobotState{
    "robot state",
    {"joint_state", "multi_dof_joint_state", "attached_collision_objects", "is_diff"}};
const MessageType kJointState{"joint state", {"header", "name", "position", "velocity", "effort"}};
const MessageType kMultiDofJointState{"multi-DOF joint state",
                                      {"header", "joint_names", "transforms", "twist", "wrench"}};
const MessageType kAllowedCollisionMatrix{
    "allowed collision matrix",
    {"entry_names", "entry_values", "default_entry_names", "default_entry_values"}};
const MessageType kObjectColor{"object color", {"id", "color"}};
const MessageType kColorRgba{"color", {"r", "g", "b", "a"}};
const MessageType kLinkPadding{"link padding", {"link_name", "padding"}};
const MessageType kLinkScale{"link scale", {"link_name", "scale"}};
const MessageType kOctomapWithPose{"octomap with pose", {"header", "origin", "octomap"}};
const MessageType kOctomap{"octomap", {"header", "binary", "id", "resolution", "data"}};
const MessageType kObjectType{"object type", {"key", "db"}};
const MessageType kSolidPrimitive{"solid primitive", {"type", "dimensions", "polygon"}};
const MessageType kMesh{"mesh", {"vertices", "triangles"}};
const MessageType kMotionPlanRequest{
    "motion plan request",
    {"workspace_parameters", "start_state", "goal_constraints", "path_constraints",
     "trajectory_constraints", "reference_trajectories", "pipeline_id", "planner_id", "group_name",
     "num_planning_attempts", "allowed_planning_time", "max_velocity_scaling_factor",
     "max_acceleration_scaling_factor", "cartesian_speed_end_effector_link",
     "cartesian_speed_limited_link", "max_cartesian_speed"}};
const MessageType kConstraints{"constraints",
                               {"name", "joint_constraints", "position_constraints",
                                "orientation_constraints", "visibility_constraints"}};
const MessageType kJointConstraint{
    "joint constraint", {"joint_name", "position", "tolerance_above", "tolerance_below", "weight"}};
const MessageType kPositionConstraint{
    "position constraint",
    {"header", "link_name", "target_point_offset", "constraint_region", "weight"}};
const MessageType kBoundingVolume{"bounding volume",
                                  {"primitives", "primitive_poses", "meshes", "mesh_poses"}};
const MessageType kOrientationConstraint{
    "orientation constraint",
    {"header", "orientation", "link_name", "absolute_x_axis_tolerance", "absolute_y_axis_tolerance",
     "absolute_z_axis_tolerance", "parameterization", "weight"}};
const MessageType kWorkspaceParameters{"workspace parameters",
                                       {"header", "min_corner", "max_corner"}};
const MessageType kTrajectoryConstraints{"trajectory constraints", {"constraints"}};
const MessageType kHeader{"header", {"seq", "stamp", "frame_id"}};
const MessageType kStamp{"time stamp", {"secs", "nsecs", "sec", "nanosec"}};
const MessageType kTransformStamped{"transform", {"header", "child_frame_id", "transform"}};
}  // namespace messages

namespace {

/// The time stamp of a header ({secs, nsecs} in ROS 1, {sec, nanosec} in ROS 2): integers, not
/// used.
void checkStamp(const YAML::Node& header, const std::string& key, const YamlReader& reader) {
  const YAML::Node stamp = header["stamp"];
  if (stamp.IsNull()) return;
  checkFields(stamp, key, reader, messages::kStamp);
  for (const std::string& f : messages::kStamp.fields) {
    if (has(stamp, f)) (void)reader.readInt(stamp[f], YamlReader::child(key, f));
  }
}

/// The optional list `name` of `node`, which when non-empty must hold numbers (not used).
void checkNumbers(const YAML::Node& node, const std::string& key, const std::string& name,
                  const YamlReader& reader) {
  if (!emptyList(node[name])) (void)reader.readVector(node[name], YamlReader::child(key, name));
}

/// The components `names` of a list (exactly names.size() numbers) or of a map (missing ones
/// are `missing`; other keys are an error).
std::vector<double> components(const YAML::Node& node, const std::string& key,
                               const YamlReader& reader, const std::vector<std::string>& names,
                               double missing) {
  std::vector<double> out(names.size(), missing);
  if (node.IsSequence()) {
    const State v = reader.readVector(node, key);
    if (static_cast<std::size_t>(v.size()) != names.size()) {
      reader.fail(
          node, key,
          "expected " + std::to_string(names.size()) + " numbers, got " + std::to_string(v.size()));
    }
    for (std::size_t i = 0; i < names.size(); ++i) out[i] = v[static_cast<Eigen::Index>(i)];
    return out;
  }
  if (!node.IsMap()) {
    reader.fail(node, key,
                "expected a list or a map of " + std::to_string(names.size()) + " numbers, got " +
                    YamlReader::describe(node));
  }
  reader.checkKeys(node, key, names, names.size() == 3 ? "point" : "quaternion");
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (YamlReader::has(node, names[i])) {
      out[i] = reader.readDouble(node[names[i]], YamlReader::child(key, names[i]));
    }
  }
  return out;
}

}  // namespace

void checkFields(const YAML::Node& node, const std::string& key, const YamlReader& reader,
                 const MessageType& type) {
  reader.checkKeys(node, key, type.fields, type.name);
}

void checkNumber(const YAML::Node& node, const std::string& key, const std::string& name,
                 const YamlReader& reader) {
  if (has(node, name) && !node[name].IsNull()) {
    (void)reader.readDouble(node[name], YamlReader::child(key, name));
  }
}

void checkScalar(const YAML::Node& node, const std::string& key, const std::string& name,
                 const YamlReader& reader) {
  if (has(node, name)) (void)reader.readScalar(node[name], YamlReader::child(key, name));
}

YAML::Node loadMessage(const std::string& text, const YamlReader& reader, const MessageType& type) {
  const YAML::Node root = reader.load(text);
  reader.requireDocumentMap(root, type.name);
  checkFields(root, "", reader, type);
  return root;
}

std::string readFile(const std::string& path, const std::string& what) {
  return readTextFile(path, what);
}

bool has(const YAML::Node& node, const std::string& name) {
  return node.IsDefined() && YamlReader::has(node, name);
}

bool emptyList(const YAML::Node& node) {
  return !node.IsDefined() || node.IsNull() || (node.IsSequence() && node.size() == 0);
}

Eigen::Vector3d readPoint(const YAML::Node& node, const std::string& key,
                          const YamlReader& reader) {
  if (!node.IsDefined()) reader.fail(node, key, "missing key");
  const std::vector<double> c = components(node, key, reader, {"x", "y", "z"}, 0.0);
  return {c[0], c[1], c[2]};
}

Eigen::Quaterniond readQuaternion(const YAML::Node& node, const std::string& key,
                                  const YamlReader& reader, double* normOut) {
  if (!node.IsDefined()) reader.fail(node, key, "missing key");
  const std::vector<double> c = components(node, key, reader, {"x", "y", "z", "w"}, 0.0);
  Eigen::Quaterniond q(c[3], c[0], c[1], c[2]);  // Eigen's constructor takes w first
  const double norm = q.norm();
  if (!(norm > 1e-12) || !std::isfinite(norm)) {
    reader.fail(node, key, "zero or non-finite quaternion (x y z w) cannot be normalised");
  }
  q.coeffs() /= norm;
  if (normOut) *normOut = norm;
  return q;
}

Eigen::Isometry3d readPose(const YAML::Node& node, const std::string& key,
                           const YamlReader& reader) {
  reader.checkKeys(node, key, {"position", "orientation"}, "pose");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (YamlReader::has(node, "position")) {
    pose.translation() = readPoint(node["position"], YamlReader::child(key, "position"), reader);
  }
  if (YamlReader::has(node, "orientation")) {
    pose.linear() =
        readQuaternion(node["orientation"], YamlReader::child(key, "orientation"), reader)
            .toRotationMatrix();
  }
  return pose;
}

Eigen::Isometry3d readTransform(const YAML::Node& node, const std::string& key,
                                const YamlReader& reader) {
  reader.checkKeys(node, key, {"translation", "rotation"}, "transform");
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  if (YamlReader::has(node, "translation")) {
    t.translation() = readPoint(node["translation"], YamlReader::child(key, "translation"), reader);
  }
  if (YamlReader::has(node, "rotation")) {
    t.linear() = readQuaternion(node["rotation"], YamlReader::child(key, "rotation"), reader)
                     .toRotationMatrix();
  }
  return t;
}

std::string readFrameId(const YAML::Node& header, const std::string& key,
                        const YamlReader& reader) {
  if (!header.IsDefined() || header.IsNull()) return "";
  checkFields(header, key, reader, messages::kHeader);
  checkNumber(header, key, "seq", reader);
  if (has(header, "stamp")) checkStamp(header, YamlReader::child(key, "stamp"), reader);
  if (!has(header, "frame_id")) return "";
  std::string frame = reader.readScalar(header["frame_id"], YamlReader::child(key, "frame_id"));
  if (!frame.empty() && frame.front() == '/') frame.erase(0, 1);  // tf1's global prefix
  return frame;
}

std::map<std::string, double> readJointState(const YAML::Node& node, const std::string& key,
                                             const YamlReader& reader) {
  std::map<std::string, double> out;
  if (!node.IsDefined() || node.IsNull()) return out;
  checkFields(node, key, reader, messages::kJointState);
  (void)readFrameId(node["header"], YamlReader::child(key, "header"), reader);
  checkNumbers(node, key, "velocity", reader);
  checkNumbers(node, key, "effort", reader);
  const std::string namesKey = YamlReader::child(key, "name");
  const std::string positionsKey = YamlReader::child(key, "position");
  const YAML::Node names = node["name"];
  const YAML::Node positions = node["position"];
  if (emptyList(names) && emptyList(positions)) return out;
  if (!names.IsDefined() || !names.IsSequence())
    reader.fail(names, namesKey, "expected a list of joint names");
  const State p = reader.readVector(positions, positionsKey);
  if (static_cast<std::size_t>(p.size()) != names.size()) {
    reader.fail(positions, positionsKey,
                std::to_string(p.size()) + " positions for " + std::to_string(names.size()) +
                    " joint names");
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string k = YamlReader::element(namesKey, i);
    const std::string name = reader.readString(names[i], k);
    if (!out.emplace(name, p[static_cast<Eigen::Index>(i)]).second) {
      reader.fail(names[i], k, "duplicate joint '" + name + "'");
    }
  }
  return out;
}

RobotStateFields readRobotState(const YAML::Node& node, const std::string& key,
                                const YamlReader& reader,
                                const std::optional<Srdf::VirtualJoint>& virtualJoint,
                                std::vector<std::string>& warnings) {
  if (!node.IsDefined() || node.IsNull()) return {};
  checkFields(node, key, reader, messages::kRobotState);
  if (has(node, "is_diff"))
    (void)reader.readBool(node["is_diff"], YamlReader::child(key, "is_diff"));
  RobotStateFields out;
  out.basePose = readMultiDofJointState(node["multi_dof_joint_state"],
                                        YamlReader::child(key, "multi_dof_joint_state"), reader,
                                        virtualJoint, warnings);
  if (!emptyList(node["attached_collision_objects"])) {
    reader.fail(node["attached_collision_objects"],
                YamlReader::child(key, "attached_collision_objects"),
                "attached collision objects are not supported");
  }
  out.jointPositions =
      readJointState(node["joint_state"], YamlReader::child(key, "joint_state"), reader);
  return out;
}

}  // namespace lesplan::moveit_yaml
