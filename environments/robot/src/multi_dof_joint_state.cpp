/// @file multi_dof_joint_state.cpp
/// moveit_yaml::readMultiDofJointState: the pose of the SRDF's virtual joint from a
/// sensor_msgs/MultiDOFJointState, as MoveIt's robotStateMsgToRobotState applies it.

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <sstream>

#include "lesplan/core/nearest_name.h"
#include "moveit_yaml.h"

namespace lesplan::moveit_yaml {
namespace {

using VirtualJoint = Srdf::VirtualJoint;

std::string number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// The name of joint_names[i], which must be the virtual joint (and given once).
std::string jointName(const YAML::Node& names, std::size_t i, const std::string& namesKey,
                      const YamlReader& reader, const VirtualJoint& virtualJoint,
                      std::set<std::string>& seen) {
  const std::string k = YamlReader::element(namesKey, i);
  const std::string joint = reader.readString(names[i], k);
  if (joint != virtualJoint.name) {
    const auto near = nearestName(joint, {virtualJoint.name}, typoDistance(joint));
    reader.fail(names[i], k,
                "unknown multi-DOF joint '" + joint + "'" +
                    (near ? "; did you mean '" + *near + "'?" : "") +
                    " (known: the SRDF's virtual joint '" + virtualJoint.name + "')");
  }
  if (!seen.insert(joint).second) reader.fail(names[i], k, "duplicate joint '" + joint + "'");
  return joint;
}

/// Without a virtual joint: every transform must be the identity (there is nothing to move).
void requireIdentities(const YAML::Node& names, const YAML::Node& transforms,
                       const std::string& namesKey, const std::string& tKey,
                       const YamlReader& reader) {
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string joint = reader.readString(names[i], YamlReader::element(namesKey, i));
    const std::string k = YamlReader::element(tKey, i);
    if (readTransform(transforms[i], k, reader).isApprox(Eigen::Isometry3d::Identity(), 1e-9)) {
      continue;
    }
    reader.fail(transforms[i], k,
                "joint '" + joint +
                    "' has a pose other than the identity but is not a virtual joint: the SRDF "
                    "declares no <virtual_joint> whose child_link is the robot's root link "
                    "(known multi-DOF joints: none)");
  }
}

/// The header's frame, which must be the frame the virtual joint is posed in.
void checkFrame(const YAML::Node& node, const std::string& key, const YamlReader& reader,
                const VirtualJoint& joint) {
  const std::string headerKey = YamlReader::child(key, "header");
  const std::string frame = readFrameId(node["header"], headerKey, reader);
  if (frame.empty() || frame == "world" || frame == joint.parentFrame) return;
  reader.fail(node["header"]["frame_id"], YamlReader::child(headerKey, "frame_id"),
              "frame '" + frame + "': the pose of virtual joint '" + joint.name +
                  "' must be given in its parent frame '" + joint.parentFrame +
                  "' (or 'world', or empty)");
}

/// MoveIt's PlanarJointModel::computeVariablePositions: x, y and theta, the rotation angle
/// times the z component of its unit axis; warns when z or a rotation about x or y is dropped.
Eigen::Isometry3d planarPose(const Eigen::Isometry3d& t, const Eigen::Quaterniond& q,
                             const YAML::Node& node, const std::string& key,
                             const YamlReader& reader, const VirtualJoint& joint,
                             std::vector<std::string>& warnings) {
  const double sSquared = 1.0 - q.w() * q.w();
  const double theta =
      sSquared < 10.0 * std::numeric_limits<double>::epsilon()
          ? 0.0
          : 2.0 * std::acos(std::clamp(q.w(), -1.0, 1.0)) * q.z() / std::sqrt(sSquared);
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  out.translation() << t.translation().x(), t.translation().y(), 0.0;
  out.linear() = Eigen::AngleAxisd(theta, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::string dropped;
  if (std::abs(t.translation().z()) > 1e-9) dropped = "z " + number(t.translation().z());
  if (!out.linear().isApprox(t.linear(), 1e-9)) {
    dropped += std::string(dropped.empty() ? "" : " and ") + "the rotation about x and y";
  }
  if (!dropped.empty()) {
    warnings.push_back(reader.message(node, key,
                                      "ignored: " + dropped + ": virtual joint '" + joint.name +
                                          "' is planar (x, y, theta; theta " + number(theta) +
                                          ", as MoveIt reads it)"));
  }
  return out;
}

/// The pose transforms[i] gives the virtual joint, or nullopt for a fixed joint.
std::optional<Eigen::Isometry3d> jointPose(const YAML::Node& node, const std::string& key,
                                           const YamlReader& reader, const VirtualJoint& joint,
                                           std::vector<std::string>& warnings) {
  reader.checkKeys(node, key, {"translation", "rotation"}, "transform");
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  if (YamlReader::has(node, "translation")) {
    t.translation() = readPoint(node["translation"], YamlReader::child(key, "translation"), reader);
  }
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  if (YamlReader::has(node, "rotation")) {
    const std::string rk = YamlReader::child(key, "rotation");
    double norm = 1.0;
    q = readQuaternion(node["rotation"], rk, reader, &norm);
    if (std::abs(norm - 1.0) > kQuaternionNormTolerance) {
      warnings.push_back(
          reader.message(node["rotation"], rk,
                         "quaternion of norm " + number(norm) + " normalised (as MoveIt does)"));
    }
    t.linear() = q.toRotationMatrix();
  }
  switch (joint.type) {
    case VirtualJoint::Type::kFloating:
      return t;
    case VirtualJoint::Type::kPlanar:
      return planarPose(t, q, node, key, reader, joint, warnings);
    case VirtualJoint::Type::kFixed:
      break;
  }
  if (!t.isApprox(Eigen::Isometry3d::Identity(), 1e-9)) {
    warnings.push_back(reader.message(
        node, key,
        "ignored: virtual joint '" + joint.name +
            "' is fixed (no variables: MoveIt does not move the robot for it; declare it "
            "floating or planar in the SRDF to move the base)"));
  }
  return std::nullopt;
}

}  // namespace

std::optional<Eigen::Isometry3d> readMultiDofJointState(
    const YAML::Node& node, const std::string& key, const YamlReader& reader,
    const std::optional<Srdf::VirtualJoint>& virtualJoint, std::vector<std::string>& warnings) {
  if (!node.IsDefined() || node.IsNull()) return std::nullopt;
  checkFields(node, key, reader, messages::kMultiDofJointState);
  const YAML::Node names = node["joint_names"];
  const YAML::Node transforms = node["transforms"];
  const std::string namesKey = YamlReader::child(key, "joint_names");
  const std::string tKey = YamlReader::child(key, "transforms");
  const std::size_t n = emptyList(names) ? 0 : names.size();
  if (n > 0 && !names.IsSequence()) reader.fail(names, namesKey, "expected a list of joint names");
  const std::size_t m = emptyList(transforms) ? 0 : transforms.size();
  if (m > 0 && !transforms.IsSequence()) reader.fail(transforms, tKey, "expected a list");
  if (m != n) {
    reader.fail(emptyList(transforms) ? node : transforms, tKey,
                std::to_string(m) + " transforms for " + std::to_string(n) + " joint names");
  }
  if (n == 0) {
    (void)readFrameId(node["header"], YamlReader::child(key, "header"), reader);
    return std::nullopt;
  }
  if (!virtualJoint) {
    (void)readFrameId(node["header"], YamlReader::child(key, "header"), reader);
    requireIdentities(names, transforms, namesKey, tKey, reader);
    return std::nullopt;
  }
  std::set<std::string> seen;
  std::optional<Eigen::Isometry3d> pose;
  for (std::size_t i = 0; i < n; ++i) {
    (void)jointName(names, i, namesKey, reader, *virtualJoint, seen);
    pose = jointPose(transforms[i], YamlReader::element(tKey, i), reader, *virtualJoint, warnings);
  }
  checkFrame(node, key, reader, *virtualJoint);
  return pose;
}

}  // namespace lesplan::moveit_yaml
