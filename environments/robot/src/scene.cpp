#include "lesplan/robot/scene.h"

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lesplan/core/text_file.h"
#include "lesplan/environments/yaml_reader.h"
#include "lesplan/robot/mesh_file.h"
#include "lesplan/robot/point_cloud_file.h"

namespace lesplan {
namespace {

/// Messages "<key>: <problem>"; the callers prefix "scene" or the file.
const YamlReader kYaml;

Eigen::Vector3d vec3(const YAML::Node& n, const std::string& what) {
  const State v = kYaml.readVector(n, what);
  if (v.size() != 3) throw Error(what + ": expected 3 numbers, got " + std::to_string(v.size()));
  return {v[0], v[1], v[2]};
}

/// URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll).
Eigen::Matrix3d rpyMatrix(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

double requirePositive(double v, const std::string& what) {
  if (!(v > 0)) throw Error(what + " must be > 0");
  return v;
}

/// The pose given by an entry's `centre` (or `center`; the origin when absent and optional) and
/// optional `rpy`.
Eigen::Isometry3d entryPose(const YAML::Node& n, const std::string& what, bool centreRequired) {
  if (n["centre"] && n["center"]) throw Error(what + ": give one of 'centre' and 'center'");
  const YAML::Node centre = n["centre"] ? n["centre"] : n["center"];
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  if (centre || centreRequired) pose.translation() = vec3(centre, what + ".centre");
  if (n["rpy"]) {
    const Eigen::Vector3d rpy = vec3(n["rpy"], what + ".rpy");
    // Beyond 1e4 rad a double resolves an angle only to ~2e-12 rad, and 1e300 to nothing.
    if (!(rpy.cwiseAbs().maxCoeff() <= kMaxGeometryMagnitude)) {
      throw Error(what + ".rpy: angles must be at most 1e4 rad in magnitude");
    }
    pose.linear() = rpyMatrix(rpy);
  }
  return pose;
}

/// The inline points of a point-cloud entry: [x, y, z] (radius `radius`) or [x, y, z, r].
void readInlinePoints(const YAML::Node& list, const std::string& what, std::optional<double> radius,
                      PointCloud& cloud) {
  if (!list.IsSequence()) throw Error(what + ": expected a list of [x, y, z] or [x, y, z, r]");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string key = YamlReader::element(what, i);
    const State v = kYaml.readVector(list[i], key);
    if (v.size() != 3 && v.size() != 4) {
      throw Error(key + ": expected 3 or 4 numbers (x, y, z[, radius]), got " +
                  std::to_string(v.size()));
    }
    if (v.size() == 3 && !radius) {
      throw Error(key + ": the point has no radius and the entry gives no 'radius'");
    }
    cloud.points.emplace_back(v[0], v[1], v[2]);
    cloud.radii.push_back(v.size() == 4 ? requirePositive(v[3], key + " radius") : *radius);
  }
}

/// A `type: points` entry: inline `points` or a point-cloud `file` (relative to baseDir), moved
/// by the optional `centre` and `rpy`. Unknown keys are rejected.
PointCloud parsePointCloud(const YAML::Node& n, const std::string& what,
                           const std::string& baseDir) {
  kYaml.checkKeys(n, what, {"name", "type", "radius", "points", "file", "centre", "center", "rpy"});
  if (YamlReader::has(n, "points") == YamlReader::has(n, "file")) {
    throw Error(what + ": give exactly one of 'points' and 'file'");
  }
  std::optional<double> radius;
  if (n["radius"])
    radius = requirePositive(kYaml.readDouble(n["radius"], what + ".radius"), what + ".radius");
  PointCloud cloud;
  if (n["points"]) {
    readInlinePoints(n["points"], what + ".points", radius, cloud);
  } else {
    std::filesystem::path p(kYaml.readString(n["file"], what + ".file"));
    if (p.is_relative()) p = std::filesystem::path(baseDir) / p;
    try {
      cloud = readPointCloudFile(p.lexically_normal().string(), radius);
    } catch (const Error& e) {
      throw Error(what + ".file: " + e.what());
    }
  }
  cloud.name = n["name"] ? kYaml.readScalar(n["name"], what + ".name") : what;
  const Eigen::Isometry3d pose = entryPose(n, what, false);
  CollisionPrimitive frame;
  frame.origin = pose;
  requireValidGeometry(frame, what);
  for (Eigen::Vector3d& q : cloud.points) q = pose * q;
  CollisionPrimitive ball;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    ball.origin.translation() = cloud.points[i];
    ball.size.x() = cloud.radii[i];
    requireValidGeometry(ball, YamlReader::element(what + ".points", i));
  }
  return cloud;
}

/// The keys of an obstacle entry of type `type` (the entry is `what`, for the message).
std::vector<std::string> obstacleKeys(const std::string& type, const std::string& what) {
  std::vector<std::string> keys{"name", "type", "centre", "center", "rpy"};
  if (type == "box") {
    keys.push_back("size");
  } else if (type == "sphere") {
    keys.push_back("radius");
  } else if (type == "cylinder" || type == "capsule") {
    keys.insert(keys.end(), {"radius", "length"});
  } else if (type == "mesh") {
    keys.insert(keys.end(), {"file", "scale"});
  } else {
    throw Error(what + ": unknown obstacle type '" + type +
                "' (known: box, sphere, cylinder, capsule, mesh, points)");
  }
  return keys;
}

/// Appends the obstacles of entry `n` (at key `what`) to the scene: one for a box, sphere,
/// cylinder or capsule, one per mesh part (named "<name>[i]" when the mesh has several parts),
/// or a point cloud.
void parseObstacle(const YAML::Node& n, const std::string& what, const std::string& baseDir,
                   Scene& scene) {
  if (!n.IsMap()) throw Error(what + ": expected a map");
  const std::string type = kYaml.readScalar(n["type"], what + ".type");
  if (type == "points") {
    scene.pointClouds.push_back(parsePointCloud(n, what, baseDir));
    return;
  }
  kYaml.checkKeys(n, what, obstacleKeys(type, what));
  std::vector<Obstacle>& out = scene.obstacles;
  Obstacle o;
  o.name = n["name"] ? kYaml.readScalar(n["name"], what + ".name") : what;
  o.shape.origin = entryPose(n, what, true);
  auto positive = [&](double v, const std::string& field) {
    return requirePositive(v, what + "." + field);
  };
  if (type == "box") {
    o.shape.type = CollisionPrimitive::Type::kBox;
    o.shape.size = vec3(n["size"], what + ".size");
    if (!(o.shape.size.minCoeff() > 0)) throw Error(what + ".size must be > 0");
  } else if (type == "sphere") {
    o.shape.type = CollisionPrimitive::Type::kSphere;
    o.shape.size = {positive(kYaml.readDouble(n["radius"], what + ".radius"), "radius"), 0, 0};
  } else if (type == "cylinder") {
    o.shape.type = CollisionPrimitive::Type::kCylinder;
    o.shape.size = {positive(kYaml.readDouble(n["radius"], what + ".radius"), "radius"),
                    positive(kYaml.readDouble(n["length"], what + ".length"), "length"), 0};
  } else if (type == "capsule") {
    o.shape.type = CollisionPrimitive::Type::kCapsule;
    o.shape.size = {positive(kYaml.readDouble(n["radius"], what + ".radius"), "radius"),
                    positive(kYaml.readDouble(n["length"], what + ".length"), "length"), 0};
  } else if (type == "mesh") {
    o.shape.type = CollisionPrimitive::Type::kConvexMesh;
    std::filesystem::path p(kYaml.readScalar(n["file"], what + ".file"));
    if (p.is_relative()) p = std::filesystem::path(baseDir) / p;
    const Eigen::Vector3d scale =
        n["scale"] ? vec3(n["scale"], what + ".scale") : Eigen::Vector3d::Ones();
    auto parts = readMeshParts(p.lexically_normal().string(), scale);
    for (std::size_t i = 0; i < parts.size(); ++i) {
      Obstacle part = o;
      if (parts.size() > 1) part.name = YamlReader::element(part.name, i);
      part.shape.vertices = std::move(parts[i]);
      requireValidGeometry(part.shape, what);
      out.push_back(std::move(part));
    }
    return;
  }
  requireValidGeometry(o.shape, what);
  out.push_back(std::move(o));
}

}  // namespace

Scene Scene::fromYamlString(const std::string& text, const std::string& baseDir) {
  const YAML::Node root = YamlReader("scene").load(text);
  Scene scene;
  if (root.IsNull()) return scene;  // an empty file: no obstacles
  kYaml.requireDocumentMap(root, "scene");
  kYaml.checkKeys(root, "", {"obstacles"});
  const YAML::Node list = root["obstacles"];
  if (!list) return scene;
  if (!list.IsSequence()) throw Error("scene: 'obstacles' must be a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    parseObstacle(list[i], "obstacle " + std::to_string(i), baseDir, scene);
  }
  return scene;
}

Scene Scene::fromYamlFile(const std::string& path) {
  const std::string text = readTextFile(path, "scene file");
  const std::string dir = std::filesystem::path(path).parent_path().string();
  try {
    return fromYamlString(text, dir.empty() ? "." : dir);
  } catch (const Error& e) {
    throw Error("scene file '" + path + "': " + e.what());
  }
}

}  // namespace lesplan
