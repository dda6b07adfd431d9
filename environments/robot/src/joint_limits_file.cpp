#include "lesplan/robot/joint_limits_file.h"

#include <algorithm>

#include "lesplan/environments/yaml_reader.h"
#include "moveit_yaml.h"

namespace lesplan {
namespace {

const std::vector<std::string> kTopKeys = {"joint_limits", "default_velocity_scaling_factor",
                                           "default_acceleration_scaling_factor"};
const std::vector<std::string> kBoolKeys = {
    "has_position_limits", "has_velocity_limits",     "has_acceleration_limits", "has_jerk_limits",
    "has_effort_limits",   "has_deceleration_limits", "angle_wraparound",        "has_soft_limits"};
const std::vector<std::string> kNumberKeys = {"min_position",     "max_position",    "max_velocity",
                                              "max_acceleration", "max_jerk",        "max_effort",
                                              "max_deceleration", "k_position",      "k_velocity",
                                              "soft_lower_limit", "soft_upper_limit"};

bool containsName(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

std::optional<double> readScaling(const YAML::Node& root, const std::string& key,
                                  const YamlReader& reader) {
  if (!YamlReader::has(root, key)) return std::nullopt;
  const double f = reader.readDouble(root[key], key);
  if (!(f > 0 && f <= 1))
    reader.fail(root[key], key, "must be in (0, 1], got " + root[key].Scalar());
  return f;
}

/// The limit `maxKey` of joint map `j` (at `key`) unless `hasKey` is false; sets `off`.
std::optional<double> readLimit(const YAML::Node& j, const std::string& key,
                                const std::string& hasKey, const std::string& maxKey,
                                const YamlReader& reader, bool& off) {
  off = YamlReader::has(j, hasKey) && !reader.readBool(j[hasKey], YamlReader::child(key, hasKey));
  if (off || !YamlReader::has(j, maxKey)) return std::nullopt;
  const std::string k = YamlReader::child(key, maxKey);
  const double v = reader.readDouble(j[maxKey], k);
  if (!(v > 0)) reader.fail(j[maxKey], k, "a limit must be > 0, got " + j[maxKey].Scalar());
  return v;
}

JointLimitsFile::Joint readJoint(const YAML::Node& j, const std::string& key,
                                 const YamlReader& reader) {
  std::vector<std::string> valid = kBoolKeys;
  valid.insert(valid.end(), kNumberKeys.begin(), kNumberKeys.end());
  if (!j.IsMap()) reader.fail(j, key, "expected a map of limits");
  reader.checkKeys(j, key, valid);
  for (const auto& entry : j) {
    const std::string name = entry.first.Scalar();
    const std::string k = YamlReader::child(key, name);
    if (containsName(kBoolKeys, name)) (void)reader.readBool(entry.second, k);
    if (containsName(kNumberKeys, name)) (void)reader.readDouble(entry.second, k);
  }
  JointLimitsFile::Joint out;
  out.maxVelocity =
      readLimit(j, key, "has_velocity_limits", "max_velocity", reader, out.velocityOff);
  out.maxAcceleration =
      readLimit(j, key, "has_acceleration_limits", "max_acceleration", reader, out.accelerationOff);
  return out;
}

}  // namespace

JointLimitsFile JointLimitsFile::fromYamlString(const std::string& text,
                                                const std::string& source) {
  const YamlReader reader(source);
  const YAML::Node root = reader.load(text);
  if (!root.IsMap()) reader.fail(root, "", "expected a map with key joint_limits");
  reader.checkKeys(root, "", kTopKeys);
  JointLimitsFile f;
  f.source = source;
  const YAML::Node joints = reader.require(root, "", "joint_limits");
  if (!joints.IsMap()) reader.fail(joints, "joint_limits", "expected a map of joints");
  for (const auto& entry : joints) {
    const std::string name = entry.first.Scalar();
    const auto seen = f.joints.find(name);
    if (seen != f.joints.end()) {
      reader.fail(entry.first, YamlReader::child("joint_limits", name),
                  "duplicate joint (first on line " + std::to_string(seen->second.line) + ")");
    }
    f.joints[name] = readJoint(entry.second, YamlReader::child("joint_limits", name), reader);
    f.joints[name].line = YamlReader::line(entry.first);
  }
  f.defaultVelocityScaling = readScaling(root, "default_velocity_scaling_factor", reader);
  f.defaultAccelerationScaling = readScaling(root, "default_acceleration_scaling_factor", reader);
  return f;
}

JointLimitsFile JointLimitsFile::fromYamlFile(const std::string& path) {
  return fromYamlString(moveit_yaml::readFile(path, "joint limits file"), path);
}

JointMotionLimits resolveJointMotionLimits(const RobotModel& robot, const JointLimitsFile* file) {
  const int d = robot.dof();
  JointMotionLimits out;
  out.maxVelocity = State::Constant(d, kDefaultMaxVelocity);
  out.maxAcceleration = State::Constant(d, kDefaultMaxAcceleration);
  out.velocitySource.assign(d, "default");
  out.accelerationSource.assign(d, "default");
  std::vector<std::string> defaultVelocity, defaultAcceleration;
  for (int i = 0; i < d; ++i) {
    const std::string& name = robot.jointNames()[i];
    const JointLimitsFile::Joint* j = nullptr;
    if (file) {
      const auto it = file->joints.find(name);
      if (it != file->joints.end()) j = &it->second;
    }
    if (j && j->maxVelocity) {
      out.maxVelocity[i] = *j->maxVelocity, out.velocitySource[i] = "joint_limits";
    } else if (robot.maxVelocity()[i] > 0 && !(j && j->velocityOff)) {
      out.maxVelocity[i] = robot.maxVelocity()[i], out.velocitySource[i] = "urdf";
    } else {
      defaultVelocity.push_back(name);
    }
    if (j && j->maxAcceleration) {
      out.maxAcceleration[i] = *j->maxAcceleration, out.accelerationSource[i] = "joint_limits";
    } else {
      defaultAcceleration.push_back(name);
    }
  }
  if (file) {
    std::vector<std::string> robotJoints;
    for (const RobotLink& l : robot.links()) robotJoints.push_back(l.jointName);
    for (const auto& [name, j] : file->joints) {
      if (containsName(robotJoints, name) && !name.empty()) continue;
      out.warnings.push_back(file->source + ":" + std::to_string(j.line) + ": joint_limits." +
                             name + ": ignored: robot '" + robot.name() + "' has no joint '" +
                             name + "'");
    }
  }
  const auto join = [](const std::vector<std::string>& v) {
    std::string s;
    for (const std::string& x : v) s += (s.empty() ? "" : ", ") + x;
    return s;
  };
  if (!defaultVelocity.empty()) {
    out.warnings.push_back("no velocity limit for joint(s) " + join(defaultVelocity) +
                           ": the default 1 (rad/s or m/s) is used");
  }
  if (!defaultAcceleration.empty()) {
    out.warnings.push_back("no acceleration limit for joint(s) " + join(defaultAcceleration) +
                           ": the default 1 (rad/s^2 or m/s^2) is used" +
                           (file ? "" : " (give --joint-limits)"));
  }
  return out;
}

}  // namespace lesplan
