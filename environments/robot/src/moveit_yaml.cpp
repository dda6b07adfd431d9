#include "moveit_yaml.h"

#include <cmath>
#include <fstream>
#include <sstream>

#include "lesplan/core/text_file.h"

namespace lesplan::moveit_yaml {
namespace {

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
  reader.checkKeys(node, key, names);
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (YamlReader::has(node, names[i])) {
      out[i] = reader.readDouble(node[names[i]], YamlReader::child(key, names[i]));
    }
  }
  return out;
}

}  // namespace

YAML::Node load(const std::string& text, const YamlReader& reader) { return reader.load(text); }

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
                                  const YamlReader& reader) {
  if (!node.IsDefined()) reader.fail(node, key, "missing key");
  const std::vector<double> c = components(node, key, reader, {"x", "y", "z", "w"}, 0.0);
  Eigen::Quaterniond q(c[3], c[0], c[1], c[2]);  // Eigen's constructor takes w first
  const double norm = q.norm();
  if (!(norm > 1e-12) || !std::isfinite(norm)) {
    reader.fail(node, key, "zero or non-finite quaternion (x y z w) cannot be normalised");
  }
  q.coeffs() /= norm;
  return q;
}

Eigen::Isometry3d readPose(const YAML::Node& node, const std::string& key,
                           const YamlReader& reader) {
  reader.checkKeys(node, key, {"position", "orientation"});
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
  reader.checkKeys(node, key, {"translation", "rotation"});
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
  reader.checkKeys(header, key, {"seq", "stamp", "frame_id"});
  if (!has(header, "frame_id")) return "";
  std::string frame = reader.readScalar(header["frame_id"], YamlReader::child(key, "frame_id"));
  if (!frame.empty() && frame.front() == '/') frame.erase(0, 1);  // tf1's global prefix
  return frame;
}

std::map<std::string, double> readJointState(const YAML::Node& node, const std::string& key,
                                             const YamlReader& reader) {
  std::map<std::string, double> out;
  if (!node.IsDefined() || node.IsNull()) return out;
  reader.checkKeys(node, key, {"header", "name", "position", "velocity", "effort"});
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

std::map<std::string, double> readRobotState(const YAML::Node& node, const std::string& key,
                                             const YamlReader& reader) {
  if (!node.IsDefined() || node.IsNull()) return {};
  reader.checkKeys(
      node, key, {"joint_state", "multi_dof_joint_state", "attached_collision_objects", "is_diff"});
  if (!emptyList(node["attached_collision_objects"])) {
    reader.fail(node["attached_collision_objects"],
                YamlReader::child(key, "attached_collision_objects"),
                "attached collision objects are not supported");
  }
  return readJointState(node["joint_state"], YamlReader::child(key, "joint_state"), reader);
}

}  // namespace lesplan::moveit_yaml
