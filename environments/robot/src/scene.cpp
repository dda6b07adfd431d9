#include "lesplan/robot/scene.h"

#include <Eigen/Geometry>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "lesplan/environments/yaml_reader.h"
#include "lesplan/robot/mesh_file.h"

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

/// Appends the obstacles of entry `n` (at key `what`) to `out`: one for a box, sphere or cylinder,
/// one per mesh part (named "<name>[i]" when the mesh has several parts).
void parseObstacle(const YAML::Node& n, const std::string& what, const std::string& baseDir,
                   std::vector<Obstacle>& out) {
  if (!n.IsMap()) throw Error(what + ": expected a map");
  Obstacle o;
  o.name = n["name"] ? kYaml.readScalar(n["name"], what + ".name") : what;
  const std::string type = kYaml.readScalar(n["type"], what + ".type");
  const YAML::Node centre = n["centre"] ? n["centre"] : n["center"];
  o.shape.origin = Eigen::Isometry3d::Identity();
  o.shape.origin.translation() = vec3(centre, what + ".centre");
  if (n["rpy"]) o.shape.origin.linear() = rpyMatrix(vec3(n["rpy"], what + ".rpy"));
  auto positive = [&](double v, const std::string& field) {
    if (!(v > 0)) throw Error(what + "." + field + " must be > 0");
    return v;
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
      out.push_back(std::move(part));
    }
    return;
  } else {
    throw Error(what + ": unknown obstacle type '" + type +
                "' (known: box, sphere, cylinder, mesh)");
  }
  out.push_back(std::move(o));
}

}  // namespace

Scene Scene::fromYamlString(const std::string& text, const std::string& baseDir) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(std::string("scene: malformed YAML: ") + e.what());
  }
  Scene scene;
  const YAML::Node list = root["obstacles"];
  if (!list) return scene;
  if (!list.IsSequence()) throw Error("scene: 'obstacles' must be a list");
  for (std::size_t i = 0; i < list.size(); ++i) {
    parseObstacle(list[i], "obstacle " + std::to_string(i), baseDir, scene.obstacles);
  }
  return scene;
}

Scene Scene::fromYamlFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read scene file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string dir = std::filesystem::path(path).parent_path().string();
  try {
    return fromYamlString(ss.str(), dir.empty() ? "." : dir);
  } catch (const Error& e) {
    throw Error("scene file '" + path + "': " + e.what());
  }
}

}  // namespace lesplan
