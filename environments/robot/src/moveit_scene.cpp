#include "lesplan/robot/moveit_scene.h"

#include <algorithm>
#include <cctype>
#include <optional>
#include <sstream>

#include "moveit_scene_limits.h"
#include "moveit_yaml.h"

namespace lesplan {
namespace {

using moveit_yaml::checkFields;
using moveit_yaml::emptyList;
namespace messages = moveit_yaml::messages;

/// The frames an obstacle header may name, each posed in the world frame: the robot's root at
/// `basePose` (the identity when none is given; then 'world' is the root frame unless
/// fixed_frame_transforms define it). With a base pose, 'world', '' and `worldName` (the virtual
/// joint's parent frame) are the world frame before any fixed_frame_transforms entry is read.
class Frames final {
 public:
  Frames(const RobotModel& robot, const YAML::Node& fixedFrameTransforms, const YamlReader& reader,
         const std::optional<Eigen::Isometry3d>& basePose, const std::string& worldName)
      : robot_(robot), reader_(reader), worldName_(worldName), baseGiven_(basePose.has_value()) {
    const auto& links = robot.links();
    linkPoses_.resize(links.size(), basePose.value_or(Eigen::Isometry3d::Identity()));
    movingJoint_.resize(links.size());
    for (std::size_t i = 0; i < links.size(); ++i) {
      const RobotLink& l = links[i];
      if (l.parent < 0) continue;
      const auto p = static_cast<std::size_t>(l.parent);
      linkPoses_[i] = linkPoses_[p] * l.jointOrigin;
      movingJoint_[i] = !movingJoint_[p].empty()           ? movingJoint_[p]
                        : l.jointType != JointType::kFixed ? l.jointName
                                                           : "";
    }
    if (basePose) defineWorld();
    readFixedFrames(fixedFrameTransforms);
  }

  /// The pose of `frame` in the world frame; throws naming the frame (at `node`, key `key`).
  [[nodiscard]] Eigen::Isometry3d pose(const std::string& frame, const YAML::Node& node,
                                       const std::string& key) const {
    if (const auto p = known(frame)) return *p;
    const auto& links = robot_.links();
    for (std::size_t i = 0; i < links.size(); ++i) {
      if (links[i].name == frame) {
        reader_.fail(node, key,
                     "frame '" + frame + "' is a link that moves with joint '" + movingJoint_[i] +
                         "'; obstacles must be posed in a frame fixed to the root link '" +
                         links.front().name + "'");
      }
    }
    reader_.fail(node, key,
                 "unknown frame '" + frame + "' (neither a link of robot '" + robot_.name() +
                     "' fixed to its root, a fixed_frame_transforms frame, nor 'world')");
  }

  /// Every frame fixed to the root: the fixed_frame_transforms frames, 'world' and the links
  /// rigidly fixed to the root, each with its pose in the world frame.
  [[nodiscard]] std::map<std::string, Eigen::Isometry3d> fixedFrames() const {
    std::map<std::string, Eigen::Isometry3d> out;
    for (const auto& [name, pose] : extra_) {
      if (!name.empty()) out[name] = pose;
    }
    const auto& links = robot_.links();
    for (std::size_t i = 0; i < links.size(); ++i) {
      if (movingJoint_[i].empty()) out[links[i].name] = linkPoses_[i];
    }
    return out;
  }

 private:
  /// The pose of a frame defined so far, or nullopt.
  [[nodiscard]] std::optional<Eigen::Isometry3d> known(const std::string& frame) const {
    if (const auto it = extra_.find(frame); it != extra_.end()) return it->second;
    const auto& links = robot_.links();
    for (std::size_t i = 0; i < links.size(); ++i) {
      if (links[i].name == frame && movingJoint_[i].empty()) return linkPoses_[i];
    }
    return std::nullopt;
  }

  /// One entry of fixed_frame_transforms.
  struct FixedFrame {
    std::string parent, child, key;
    Eigen::Isometry3d transform;
    YAML::Node node;
  };

  std::vector<FixedFrame> readFixedFrameList(const YAML::Node& list, const std::string& key) {
    std::vector<FixedFrame> entries;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string k = YamlReader::element(key, i);
      const YAML::Node n = list[i];
      checkFields(n, k, reader_, messages::kTransformStamped);
      FixedFrame e;
      e.parent = moveit_yaml::readFrameId(n["header"], YamlReader::child(k, "header"), reader_);
      e.child = reader_.readScalar(reader_.require(n, k, "child_frame_id"),
                                   YamlReader::child(k, "child_frame_id"));
      if (!e.child.empty() && e.child.front() == '/') e.child.erase(0, 1);
      e.transform = moveit_yaml::readTransform(reader_.require(n, k, "transform"),
                                               YamlReader::child(k, "transform"), reader_);
      e.key = k;
      e.node = n;
      entries.push_back(std::move(e));
    }
    return entries;
  }

  /// Applies an entry one of whose frames is known: defines the other, or checks that the two
  /// agree when both are known. False when neither is known yet.
  bool applyFixedFrame(const FixedFrame& f) {
    const auto parent = known(f.parent);
    const auto child = known(f.child);
    if (parent && child) {
      const Eigen::Isometry3d implied = *parent * f.transform;
      if ((implied.matrix() - child->matrix()).cwiseAbs().maxCoeff() > 1e-6) {
        reader_.fail(f.node, f.key,
                     "the transform of '" + f.child + "' relative to '" + f.parent +
                         "' contradicts the robot's or an earlier one" +
                         (baseGiven_ ? " (robot_state.multi_dof_joint_state poses the root "
                                       "link in the world frame)"
                                     : ""));
      }
    } else if (parent) {
      define(f.child, *parent * f.transform, f);
    } else if (child) {
      define(f.parent, *child * f.transform.inverse(), f);
    } else {
      return false;
    }
    return true;
  }

  /// Defines the fixed_frame_transforms frames, each relative to a known frame, in as many
  /// passes as the chain of definitions needs; then "world" and "" as the root when undefined.
  void readFixedFrames(const YAML::Node& list) {
    const std::string key = "fixed_frame_transforms";
    if (emptyList(list)) {
      defineWorld();
      return;
    }
    if (!list.IsSequence()) reader_.fail(list, key, "expected a list");
    std::vector<FixedFrame> pending = readFixedFrameList(list, key);
    bool worldDefined = false;
    while (!pending.empty()) {
      const auto applied = std::remove_if(pending.begin(), pending.end(),
                                          [&](const FixedFrame& f) { return applyFixedFrame(f); });
      const bool progress = applied != pending.end();
      pending.erase(applied, pending.end());
      if (!progress) {
        if (worldDefined) break;  // the rest names frames unrelated to the robot: unused
        defineWorld();
        worldDefined = true;
      }
    }
    if (!worldDefined) defineWorld();
  }

  template <class Entry>
  void define(const std::string& frame, const Eigen::Isometry3d& pose, const Entry& e) {
    for (std::size_t i = 0; i < robot_.links().size(); ++i) {
      if (robot_.links()[i].name == frame) {
        reader_.fail(e.node, e.key,
                     "frame '" + frame + "' is a link that moves with joint '" + movingJoint_[i] +
                         "' and cannot be a fixed frame");
      }
    }
    extra_[frame] = pose;
  }

  void defineWorld() {
    for (const std::string& w : {std::string("world"), std::string(""), worldName_}) {
      if (!known(w)) extra_[w] = Eigen::Isometry3d::Identity();
    }
  }

  const RobotModel& robot_;
  const YamlReader& reader_;
  std::string worldName_;
  bool baseGiven_;
  std::vector<Eigen::Isometry3d> linkPoses_;
  /// Per link: the first movable joint between the root and it ("" when rigidly fixed).
  std::vector<std::string> movingJoint_;
  std::map<std::string, Eigen::Isometry3d> extra_;
};

std::string lowerCased(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

enum class Operation { kAdd, kRemove, kAppend, kMove };

Operation readOperation(const YAML::Node& node, const std::string& key, const YamlReader& reader) {
  if (!node.IsDefined() || node.IsNull()) return Operation::kAdd;
  if (const auto i = YamlReader::toInteger(node)) {
    if (*i >= 0 && *i <= 3) return static_cast<Operation>(*i);
  } else if (node.IsScalar()) {
    const std::string s = lowerCased(node.Scalar());
    if (s == "add") return Operation::kAdd;
    if (s == "remove") return Operation::kRemove;
    if (s == "append") return Operation::kAppend;
    if (s == "move") return Operation::kMove;
  }
  reader.fail(
      node, key,
      "expected 0 (ADD), 1 (REMOVE), 2 (APPEND) or 3 (MOVE), got " + YamlReader::describe(node));
}

}  // namespace

namespace moveit_yaml {

/// The poses list `name` of an object with `count` shapes (one pose each).
std::vector<Eigen::Isometry3d> readPoses(const YAML::Node& object, const std::string& key,
                                         const std::string& name, std::size_t count,
                                         const YamlReader& reader) {
  const std::string k = YamlReader::child(key, name);
  const YAML::Node list = object[name];
  if (emptyList(list) && count == 0) return {};
  if (!list.IsDefined()) reader.fail(object, k, "missing key (one pose per shape)");
  if (!list.IsSequence() || list.size() != count) {
    reader.fail(list, k,
                "expected a list of " + std::to_string(count) + " poses (one per shape), got " +
                    (list.IsSequence() ? std::to_string(list.size()) + " poses"
                                       : YamlReader::describe(list)));
  }
  std::vector<Eigen::Isometry3d> poses;
  for (std::size_t i = 0; i < count; ++i) {
    poses.push_back(moveit_yaml::readPose(list[i], YamlReader::element(k, i), reader));
  }
  return poses;
}

/// A shape_msgs/SolidPrimitive.
CollisionPrimitive readPrimitive(const YAML::Node& node, const std::string& key,
                                 const YamlReader& reader) {
  checkFields(node, key, reader, messages::kSolidPrimitive);
  const YAML::Node typeNode = reader.require(node, key, "type");
  const std::string typeKey = YamlReader::child(key, "type");
  std::string type;
  if (const auto i = YamlReader::toInteger(typeNode)) {
    static const char* kNames[] = {"", "box", "sphere", "cylinder", "cone"};
    if (*i >= 1 && *i <= 4) type = kNames[*i];
    if (*i == 5) reader.fail(typeNode, typeKey, "PRISM (5) primitives are not supported");
  } else {
    type = lowerCased(reader.readScalar(typeNode, typeKey));
  }
  const std::string dimsKey = YamlReader::child(key, "dimensions");
  const State d = reader.readVector(reader.require(node, key, "dimensions"), dimsKey);
  auto expect = [&](Eigen::Index n, const std::string& form) {
    if (d.size() != n) {
      reader.fail(node["dimensions"], dimsKey,
                  type + " expects " + form + ", got " + std::to_string(d.size()) + " numbers");
    }
    if (!(d.minCoeff() > 0)) reader.fail(node["dimensions"], dimsKey, "dimensions must be > 0");
  };
  CollisionPrimitive p;
  if (type == "box") {
    expect(3, "[x, y, z]");
    p.type = CollisionPrimitive::Type::kBox;
    p.size = {d[0], d[1], d[2]};
  } else if (type == "sphere") {
    expect(1, "[radius]");
    p.type = CollisionPrimitive::Type::kSphere;
    p.size = {d[0], 0, 0};
  } else if (type == "cylinder" || type == "cone") {
    expect(2, "[height, radius]");
    p.type = type == "cone" ? CollisionPrimitive::Type::kCone : CollisionPrimitive::Type::kCylinder;
    p.size = {d[1], d[0], 0};  // SolidPrimitive: [HEIGHT, RADIUS]; lesplan: (radius, height)
  } else {
    reader.fail(typeNode, typeKey,
                "unknown primitive type " + YamlReader::describe(typeNode) +
                    " (known: 1 box, 2 sphere, 3 cylinder, 4 cone)");
  }
  return p;
}

CollisionPrimitive readMesh(const YAML::Node& node, const std::string& key,
                            const YamlReader& reader) {
  checkFields(node, key, reader, messages::kMesh);
  const std::string vKey = YamlReader::child(key, "vertices");
  const std::string tKey = YamlReader::child(key, "triangles");
  const YAML::Node vertices = reader.require(node, key, "vertices");
  const YAML::Node triangles = node["triangles"];
  if (!vertices.IsSequence()) reader.fail(vertices, vKey, "expected a list of points");
  if (emptyList(triangles)) reader.fail(node, tKey, "a mesh needs at least one triangle");
  if (!triangles.IsSequence()) reader.fail(triangles, tKey, "expected a list of triangles");
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    points.push_back(moveit_yaml::readPoint(vertices[i], YamlReader::element(vKey, i), reader));
  }
  std::vector<char> used(points.size(), 0);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const std::string k = YamlReader::element(tKey, t);
    YAML::Node indices = triangles[t];  // shape_msgs/MeshTriangle, or a bare list
    std::string indicesKey = k;
    if (indices.IsMap()) {
      reader.checkKeys(indices, k, {"vertex_indices"}, "mesh triangle");
      indicesKey = YamlReader::child(k, "vertex_indices");
      indices = reader.require(triangles[t], k, "vertex_indices");
    }
    if (!indices.IsSequence() || indices.size() != 3) {
      reader.fail(indices, indicesKey, "expected 3 vertex indices");
    }
    for (std::size_t j = 0; j < 3; ++j) {
      const std::int64_t v = reader.readInt(indices[j], YamlReader::element(indicesKey, j));
      if (v < 0 || static_cast<std::size_t>(v) >= points.size()) {
        reader.fail(indices[j], YamlReader::element(indicesKey, j),
                    "vertex index " + std::to_string(v) + " out of range (" +
                        std::to_string(points.size()) + " vertices)");
      }
      used[static_cast<std::size_t>(v)] = 1;
    }
  }
  CollisionPrimitive p;
  p.type = CollisionPrimitive::Type::kConvexMesh;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (used[i] && std::find(p.vertices.begin(), p.vertices.end(), points[i]) == p.vertices.end()) {
      p.vertices.push_back(points[i]);
    }
  }
  if (p.vertices.size() < 4) {
    reader.fail(node, key,
                "a mesh needs at least 4 distinct vertices for a convex hull, got " +
                    std::to_string(p.vertices.size()));
  }
  return p;
}

}  // namespace moveit_yaml

namespace {

using moveit_yaml::readMesh;
using moveit_yaml::readPoses;
using moveit_yaml::readPrimitive;

/// The object_recognition_msgs/ObjectType `type` of a collision object: not used.
void checkObjectType(const YAML::Node& object, const std::string& key, const YamlReader& reader) {
  const YAML::Node type = object["type"];
  if (!type.IsDefined() || type.IsNull()) return;
  const std::string k = YamlReader::child(key, "type");
  checkFields(type, k, reader, messages::kObjectType);
  moveit_yaml::checkScalar(type, k, "key", reader);
  moveit_yaml::checkScalar(type, k, "db", reader);
}

/// One object's shapes, in the root frame.
struct ObjectShapes {
  std::string id;
  std::vector<CollisionPrimitive> shapes;
};

/// The pose of a collision object's frame: its header's frame, then its `pose` when given.
Eigen::Isometry3d objectBase(const YAML::Node& n, const std::string& key, const Frames& frames,
                             const YamlReader& reader) {
  const std::string frame =
      moveit_yaml::readFrameId(n["header"], YamlReader::child(key, "header"), reader);
  const std::string frameKey = YamlReader::child(YamlReader::child(key, "header"), "frame_id");
  const YAML::Node frameNode =
      moveit_yaml::has(n["header"], "frame_id") ? n["header"]["frame_id"] : n;
  Eigen::Isometry3d base = frames.pose(frame, frameNode, frameKey);
  if (YamlReader::has(n, "pose")) {
    base = base * moveit_yaml::readPose(n["pose"], YamlReader::child(key, "pose"), reader);
  }
  return base;
}

/// A collision object's primitives and meshes, each posed by `base` and its own pose.
std::vector<CollisionPrimitive> objectShapes(const YAML::Node& n, const std::string& key,
                                             const Eigen::Isometry3d& base,
                                             const YamlReader& reader) {
  std::vector<CollisionPrimitive> shapes;
  for (const char* kind : {"primitives", "meshes"}) {
    const std::string listKey = YamlReader::child(key, kind);
    const YAML::Node list = n[kind];
    std::size_t count = 0;
    if (!emptyList(list)) {
      if (!list.IsSequence()) reader.fail(list, listKey, "expected a list");
      count = list.size();
    }
    const bool primitives = std::string(kind) == "primitives";
    const std::vector<Eigen::Isometry3d> poses =
        readPoses(n, key, primitives ? "primitive_poses" : "mesh_poses", count, reader);
    for (std::size_t i = 0; i < count; ++i) {
      const std::string k = YamlReader::element(listKey, i);
      CollisionPrimitive p =
          primitives ? readPrimitive(list[i], k, reader) : readMesh(list[i], k, reader);
      p.origin = base * poses[i];
      shapes.push_back(std::move(p));
    }
  }
  return shapes;
}

void readCollisionObject(const YAML::Node& n, const std::string& key, const Frames& frames,
                         const YamlReader& reader, std::vector<ObjectShapes>& objects) {
  checkFields(n, key, reader, messages::kCollisionObject);
  checkObjectType(n, key, reader);
  const std::string id =
      YamlReader::has(n, "id") ? reader.readScalar(n["id"], YamlReader::child(key, "id")) : "";
  const Operation op = readOperation(n["operation"], YamlReader::child(key, "operation"), reader);
  auto existing = std::find_if(objects.begin(), objects.end(),
                               [&](const ObjectShapes& o) { return o.id == id; });
  if (op == Operation::kMove) {
    reader.fail(n["operation"], YamlReader::child(key, "operation"),
                "MOVE (3) is not supported: give the object's new pose with ADD");
  }
  if (op == Operation::kRemove) {
    if (id.empty()) {
      objects.clear();  // MoveIt: REMOVE without an id removes every world object
    } else if (existing == objects.end()) {
      reader.fail(n, key, "REMOVE of unknown collision object '" + id + "'");
    } else {
      objects.erase(existing);
    }
    return;
  }
  if (id.empty()) reader.fail(n, YamlReader::child(key, "id"), "a collision object needs an id");
  if (!emptyList(n["planes"])) {
    reader.fail(n["planes"], YamlReader::child(key, "planes"), "planes are not supported");
  }
  std::vector<CollisionPrimitive> shapes =
      objectShapes(n, key, objectBase(n, key, frames, reader), reader);
  if (shapes.empty() && op == Operation::kAdd) {
    reader.fail(n, key, "collision object '" + id + "' has no primitives or meshes");
  }
  if (existing != objects.end() && op == Operation::kAdd) existing->shapes.clear();
  if (existing == objects.end()) {
    objects.push_back({id, {}});
    existing = objects.end() - 1;
  }
  for (auto& s : shapes) existing->shapes.push_back(std::move(s));
}

/// octomap_msgs/OctomapWithPose: an octomap with data is an error ("not supported").
void checkOctomap(const YAML::Node& octomap, const YamlReader& reader) {
  const std::string key = "world.octomap";
  if (!octomap.IsDefined() || octomap.IsNull()) return;
  checkFields(octomap, key, reader, messages::kOctomapWithPose);
  const YAML::Node inner = octomap["octomap"];
  if (!inner.IsDefined() || inner.IsNull()) return;
  checkFields(inner, YamlReader::child(key, "octomap"), reader, messages::kOctomap);
  if (!emptyList(inner["data"])) reader.fail(octomap, key, "octomaps are not supported");
}

/// moveit_msgs/PlanningSceneWorld.
Scene readWorld(const YAML::Node& world, const Frames& frames, const YamlReader& reader) {
  Scene scene;
  if (!world.IsDefined() || world.IsNull()) return scene;
  checkFields(world, "world", reader, messages::kPlanningSceneWorld);
  checkOctomap(world["octomap"], reader);
  const YAML::Node list = world["collision_objects"];
  if (emptyList(list)) return scene;
  if (!list.IsSequence()) reader.fail(list, "world.collision_objects", "expected a list");
  moveit_yaml::checkSceneSize(list, reader);
  std::vector<ObjectShapes> objects;
  for (std::size_t i = 0; i < list.size(); ++i) {
    readCollisionObject(list[i], YamlReader::element("world.collision_objects", i), frames, reader,
                        objects);
  }
  for (const ObjectShapes& o : objects) {
    for (std::size_t k = 0; k < o.shapes.size(); ++k) {
      scene.obstacles.push_back(
          {o.shapes.size() == 1 ? o.id : o.id + "/" + std::to_string(k), o.shapes[k]});
    }
  }
  return scene;
}

/// One row of entry_values: a list of booleans, or {enabled: [...]} (moveit_msgs/
/// AllowedCollisionEntry).
YAML::Node acmRow(const YAML::Node& row, const std::string& key, const YamlReader& reader) {
  if (row.IsMap()) {
    reader.checkKeys(row, key, {"enabled"}, "allowed collision entry");
    return reader.require(row, key, "enabled");
  }
  return row;
}

using LinkPairs = std::vector<std::pair<std::string, std::string>>;

/// The link names of the allowed_collision_matrix's list `field`, each a link of the robot.
std::vector<std::string> readAcmNames(const YAML::Node& acm, const char* field,
                                      const RobotModel& robot, const YamlReader& reader) {
  std::vector<std::string> names;
  const std::string k = YamlReader::child("allowed_collision_matrix", field);
  const YAML::Node list = acm[field];
  if (emptyList(list)) return names;
  if (!list.IsSequence()) reader.fail(list, k, "expected a list of link names");
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string name = reader.readString(list[i], YamlReader::element(k, i));
    const auto& links = robot.links();
    if (std::none_of(links.begin(), links.end(),
                     [&](const RobotLink& l) { return l.name == name; })) {
      reader.fail(list[i], YamlReader::element(k, i),
                  "'" + name + "' is not a link of robot '" + robot.name() + "'");
    }
    names.push_back(name);
  }
  return names;
}

/// The pairs entry_values allows: a square, symmetric matrix of booleans over `names`.
LinkPairs readAcmMatrix(const YAML::Node& acm, const std::vector<std::string>& names,
                        const YamlReader& reader) {
  const std::string vKey = "allowed_collision_matrix.entry_values";
  const YAML::Node values = acm["entry_values"];
  const std::size_t n = names.size();
  if (!(emptyList(values) && n == 0)) {
    if (!values.IsDefined() || !values.IsSequence() || values.size() != n) {
      reader.fail(values, vKey,
                  "expected a square matrix: " + std::to_string(n) + " rows of " +
                      std::to_string(n) + " booleans");
    }
  }
  std::vector<std::vector<char>> m(n, std::vector<char>(n, 0));
  for (std::size_t i = 0; i < n; ++i) {
    const std::string rk = YamlReader::element(vKey, i);
    const YAML::Node row = acmRow(values[i], rk, reader);
    if (!row.IsSequence() || row.size() != n) {
      reader.fail(row, rk,
                  "expected a square matrix: row of " + std::to_string(n) + " booleans, got " +
                      (row.IsSequence() ? std::to_string(row.size()) : YamlReader::describe(row)));
    }
    for (std::size_t j = 0; j < n; ++j) {
      m[i][j] = reader.readBool(row[j], YamlReader::element(rk, j)) ? 1 : 0;
    }
  }
  LinkPairs pairs;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (m[i][j] != m[j][i]) {
        reader.fail(values, vKey,
                    "not symmetric: entry (" + names[i] + ", " + names[j] + ") differs from (" +
                        names[j] + ", " + names[i] + ")");
      }
      if (m[i][j] && names[i] != names[j]) pairs.emplace_back(names[i], names[j]);
    }
  }
  return pairs;
}

/// The pairs default_entry_values allows: each allowed default entry with every other link.
LinkPairs readAcmDefaults(const YAML::Node& acm, const RobotModel& robot,
                          const YamlReader& reader) {
  const std::vector<std::string> defaults = readAcmNames(acm, "default_entry_names", robot, reader);
  const std::string dKey = "allowed_collision_matrix.default_entry_values";
  const YAML::Node dv = acm["default_entry_values"];
  if (!(emptyList(dv) && defaults.empty()) &&
      (!dv.IsDefined() || !dv.IsSequence() || dv.size() != defaults.size())) {
    reader.fail(dv, dKey, "expected one boolean per default_entry_names entry");
  }
  LinkPairs pairs;
  for (std::size_t i = 0; i < defaults.size(); ++i) {
    if (!reader.readBool(dv[i], YamlReader::element(dKey, i))) continue;
    for (const RobotLink& l : robot.links()) {
      if (l.name != defaults[i]) pairs.emplace_back(defaults[i], l.name);
    }
  }
  return pairs;
}

LinkPairs readAllowed(const YAML::Node& acm, const RobotModel& robot, const YamlReader& reader) {
  if (!acm.IsDefined() || acm.IsNull()) return {};
  checkFields(acm, "allowed_collision_matrix", reader, messages::kAllowedCollisionMatrix);
  LinkPairs pairs = readAcmMatrix(acm, readAcmNames(acm, "entry_names", robot, reader), reader);
  const LinkPairs defaults = readAcmDefaults(acm, robot, reader);
  pairs.insert(pairs.end(), defaults.begin(), defaults.end());
  // Each unordered pair once (a default entry may repeat a matrix entry).
  LinkPairs unique;
  for (const auto& pair : pairs) {
    const std::string& a = pair.first;
    const std::string& b = pair.second;
    if (std::none_of(unique.begin(), unique.end(), [&](const auto& p) {
          return (p.first == a && p.second == b) || (p.first == b && p.second == a);
        })) {
      unique.emplace_back(a, b);
    }
  }
  return unique;
}

/// The list field `name` of the scene (absent, null or a list); its entries, checked by `entry`.
template <class EntryCheck>
void forEachEntry(const YAML::Node& root, const std::string& name, const YamlReader& reader,
                  EntryCheck entry) {
  const YAML::Node list = root[name];
  if (emptyList(list)) return;
  if (!list.IsSequence()) reader.fail(list, name, "expected a list");
  for (std::size_t i = 0; i < list.size(); ++i) entry(list[i], YamlReader::element(name, i));
}

/// link_padding (moveit_msgs/LinkPadding) or link_scale (LinkScale): lists of {link_name,
/// <field>}. lesplan neither pads nor scales robot links: entries whose value is not `neutral`
/// (0 padding, scale 1) are named in one warning line; the others are the defaults MoveIt writes.
void checkLinkValues(const YAML::Node& root, const std::string& name, const std::string& field,
                     double neutral, const YamlReader& reader, std::vector<std::string>& warnings) {
  const moveit_yaml::MessageType& type =
      field == "padding" ? messages::kLinkPadding : messages::kLinkScale;
  std::string changed;
  forEachEntry(root, name, reader, [&](const YAML::Node& e, const std::string& k) {
    checkFields(e, k, reader, type);
    const std::string link =
        YamlReader::has(e, "link_name")
            ? reader.readScalar(e["link_name"], YamlReader::child(k, "link_name"))
            : "";
    const double value = YamlReader::has(e, field)
                             ? reader.readDouble(e[field], YamlReader::child(k, field))
                             : neutral;
    if (value != neutral) {
      std::ostringstream v;
      v << value;
      changed += (changed.empty() ? "'" : ", '") + link + "' " + v.str();
    }
  });
  if (!changed.empty()) {
    warnings.push_back(reader.message(
        root[name], name,
        "ignored: lesplan does not apply a " + field + " to robot links (" + changed + ")"));
  }
}

/// object_colors (moveit_msgs/ObjectColor {id, color: std_msgs/ColorRGBA}): display only, checked
/// and not used.
void checkObjectColors(const YAML::Node& root, const YamlReader& reader) {
  forEachEntry(root, "object_colors", reader, [&](const YAML::Node& e, const std::string& k) {
    checkFields(e, k, reader, messages::kObjectColor);
    moveit_yaml::checkScalar(e, k, "id", reader);
    const YAML::Node color = e["color"];
    if (!color.IsDefined() || color.IsNull()) return;
    const std::string ck = YamlReader::child(k, "color");
    checkFields(color, ck, reader, messages::kColorRgba);
    for (const std::string& c : messages::kColorRgba.fields) {
      moveit_yaml::checkNumber(color, ck, c, reader);
    }
  });
}

/// The top-level fields lesplan does not use: checked, with warnings for those that would
/// change the problem.
void checkUnusedFields(const YAML::Node& root, const YamlReader& reader,
                       std::vector<std::string>& warnings) {
  moveit_yaml::checkScalar(root, "", "name", reader);
  if (YamlReader::has(root, "is_diff")) (void)reader.readBool(root["is_diff"], "is_diff");
  checkLinkValues(root, "link_padding", "padding", 0.0, reader, warnings);
  checkLinkValues(root, "link_scale", "scale", 1.0, reader, warnings);
  checkObjectColors(root, reader);
}

}  // namespace

MoveItScene MoveItScene::fromYamlString(const std::string& text, const RobotModel& robot,
                                        const std::string& source,
                                        const std::optional<Srdf::VirtualJoint>& virtualJoint) {
  const YamlReader reader(source);
  const YAML::Node root = moveit_yaml::loadMessage(text, reader, messages::kPlanningScene);
  MoveItScene out;
  checkUnusedFields(root, reader, out.warnings);
  if (YamlReader::has(root, "robot_model_name")) {
    out.robotModelName = reader.readScalar(root["robot_model_name"], "robot_model_name");
  }
  moveit_yaml::RobotStateFields state = moveit_yaml::readRobotState(
      root["robot_state"], "robot_state", reader, virtualJoint, out.warnings);
  out.jointPositions = std::move(state.jointPositions);
  out.basePose = state.basePose;
  const Frames frames(robot, root["fixed_frame_transforms"], reader, out.basePose,
                      virtualJoint ? virtualJoint->parentFrame : "world");
  out.scene = readWorld(root["world"], frames, reader);
  out.frames = frames.fixedFrames();
  out.allowedPairs = readAllowed(root["allowed_collision_matrix"], robot, reader);
  return out;
}

MoveItScene MoveItScene::fromYamlFile(const std::string& path, const RobotModel& robot,
                                      const std::optional<Srdf::VirtualJoint>& virtualJoint) {
  moveit_yaml::checkSceneFileSize(path);
  return fromYamlString(moveit_yaml::readFile(path, "MoveIt scene file"), robot, path,
                        virtualJoint);
}

void MoveItScene::addAllowedPairs(AllowedCollisionMatrix& acm, const RobotModel& robot) const {
  if (acm.numLinks() != robot.numLinks()) {
    throw Error("moveit scene: allowed-collision matrix has " + std::to_string(acm.numLinks()) +
                " links, robot '" + robot.name() + "' " + std::to_string(robot.numLinks()));
  }
  for (const auto& [a, b] : allowedPairs) {
    acm.allow(robot.linkIndex(a), robot.linkIndex(b), "moveit scene");
  }
}

}  // namespace lesplan
