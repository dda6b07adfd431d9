#include "lesplan/robot/robot_model.h"

#include <urdf_parser/urdf_parser.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

#include "lesplan/robot/mesh_file.h"

namespace lesplan {
namespace {

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  double x = 0, y = 0, z = 0, w = 1;
  pose.rotation.getQuaternion(x, y, z, w);
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
  t.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return t;
}

std::string resolveMeshPath(const std::string& filename, const std::string& baseDir,
                            const std::string& link) {
  std::string f = filename;
  if (f.rfind("package://", 0) == 0) {
    throw Error("mesh '" + f + "' of link '" + link +
                "': package:// URIs are not supported (use a path relative to the URDF)");
  }
  if (f.rfind("file://", 0) == 0) f = f.substr(7);
  std::filesystem::path p(f);
  if (p.is_relative()) p = std::filesystem::path(baseDir) / p;
  return p.lexically_normal().string();
}

CollisionPrimitive toPrimitive(const urdf::Collision& c, const std::string& baseDir,
                               const std::string& link) {
  CollisionPrimitive prim;
  prim.origin = toIsometry(c.origin);
  if (!c.geometry) throw Error("link '" + link + "': collision without geometry");
  switch (c.geometry->type) {
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(*c.geometry);
      prim.type = CollisionPrimitive::Type::kSphere;
      prim.size = Eigen::Vector3d(s.radius, 0, 0);
      if (!(s.radius > 0)) throw Error("link '" + link + "': sphere radius must be > 0");
      break;
    }
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*c.geometry);
      prim.type = CollisionPrimitive::Type::kBox;
      prim.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      if (!(prim.size.minCoeff() > 0)) throw Error("link '" + link + "': box sizes must be > 0");
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& y = static_cast<const urdf::Cylinder&>(*c.geometry);
      prim.type = CollisionPrimitive::Type::kCylinder;
      prim.size = Eigen::Vector3d(y.radius, y.length, 0);
      if (!(y.radius > 0 && y.length > 0)) {
        throw Error("link '" + link + "': cylinder radius and length must be > 0");
      }
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(*c.geometry);
      prim.type = CollisionPrimitive::Type::kConvexMesh;
      const std::string path = resolveMeshPath(m.filename, baseDir, link);
      try {
        prim.vertices = readMeshVertices(path);
      } catch (const Error& e) {
        throw Error("link '" + link + "': " + e.what());
      }
      const Eigen::Vector3d scale(m.scale.x, m.scale.y, m.scale.z);
      for (auto& v : prim.vertices) v = v.cwiseProduct(scale);
      break;
    }
    default:
      throw Error("link '" + link + "': unsupported collision geometry type");
  }
  return prim;
}

JointType toJointType(const urdf::Joint& j) {
  switch (j.type) {
    case urdf::Joint::FIXED:
      return JointType::kFixed;
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      return JointType::kRevolute;
    case urdf::Joint::PRISMATIC:
      return JointType::kPrismatic;
    default:
      throw Error("joint '" + j.name + "': unsupported joint type (floating, planar or unknown)");
  }
}

urdf::ModelInterfaceSharedPtr parseUrdf(const std::string& xml) {
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    throw Error(std::string("malformed URDF: ") + e.what());
  }
  if (!model || !model->getRoot()) {
    throw Error("malformed URDF (urdfdom could not parse it; see its log above)");
  }
  return model;
}

/// Active joint name -> its index in the state; throws for a name listed twice.
std::map<std::string, int> variableIndices(const std::vector<std::string>& activeJoints) {
  std::map<std::string, int> variableOf;
  for (std::size_t i = 0; i < activeJoints.size(); ++i) {
    if (!variableOf.emplace(activeJoints[i], static_cast<int>(i)).second) {
      throw Error("active joint '" + activeJoints[i] + "' is listed twice");
    }
  }
  return variableOf;
}

/// Throws unless the joint can be a state variable: not fixed, continuous or mimic, and with
/// limits lower < upper.
void requireActiveJoint(const urdf::Joint& j, JointType type) {
  if (type == JointType::kFixed) throw Error("active joint '" + j.name + "' is a fixed joint");
  if (j.type == urdf::Joint::CONTINUOUS) {
    throw Error("active joint '" + j.name +
                "' is continuous: it has no limits for the state-space bounds");
  }
  if (j.mimic) throw Error("active joint '" + j.name + "' is a mimic joint");
  if (!j.limits || !(j.limits->lower < j.limits->upper)) {
    throw Error("active joint '" + j.name + "' has no limits with lower < upper");
  }
}

/// The joint fields of `out` from the link's parent joint `j`: name, type, origin, unit axis
/// and, for an active joint (in `variableOf`), its state index.
void readParentJoint(const urdf::Joint& j, const std::map<std::string, int>& variableOf,
                     RobotLink& out) {
  out.jointName = j.name;
  out.jointType = toJointType(j);
  out.jointOrigin = toIsometry(j.parent_to_joint_origin_transform);
  if (out.jointType != JointType::kFixed) {
    Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
    if (!(axis.norm() > 1e-12)) throw Error("joint '" + j.name + "': zero axis");
    out.axis = axis.normalized();
  }
  const auto it = variableOf.find(j.name);
  if (it == variableOf.end()) return;
  requireActiveJoint(j, out.jointType);
  out.variable = it->second;
}

/// The link `link` with parent index `parent` (-1 for the root): its joint and collision volumes
/// (mesh paths relative to `baseDir`).
RobotLink toRobotLink(const urdf::Link& link, int parent,
                      const std::map<std::string, int>& variableOf, const std::string& baseDir) {
  RobotLink out;
  out.name = link.name;
  out.parent = parent;
  if (link.parent_joint) readParentJoint(*link.parent_joint, variableOf, out);
  for (const auto& c : link.collision_array) {
    if (c) out.collisions.push_back(toPrimitive(*c, baseDir, out.name));
  }
  return out;
}

}  // namespace

RobotModel RobotModel::fromUrdfFile(const std::string& path,
                                    const std::vector<std::string>& activeJoints) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read URDF file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string baseDir = std::filesystem::path(path).parent_path().string();
  try {
    return fromUrdfString(ss.str(), activeJoints, baseDir.empty() ? "." : baseDir);
  } catch (const Error& e) {
    throw Error("URDF '" + path + "': " + e.what());
  }
}

RobotModel RobotModel::fromUrdfString(const std::string& xml,
                                      const std::vector<std::string>& activeJoints,
                                      const std::string& baseDir) {
  const urdf::ModelInterfaceSharedPtr model = parseUrdf(xml);
  if (activeJoints.empty()) throw Error("robot '" + model->getName() + "': no active joints");
  RobotModel robot;
  robot.name_ = model->getName();
  const std::map<std::string, int> variableOf = variableIndices(activeJoints);
  robot.jointNames_ = activeJoints;
  robot.lower_ = State::Zero(static_cast<Eigen::Index>(activeJoints.size()));
  robot.upper_ = robot.lower_;
  std::set<std::string> seen;

  // Depth-first from the root: parents come before their children.
  struct Item {
    urdf::LinkConstSharedPtr link;
    int parent;
  };
  std::vector<Item> stack{{model->getRoot(), -1}};
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    RobotLink out = toRobotLink(*item.link, item.parent, variableOf, baseDir);
    if (out.variable >= 0) {
      robot.lower_[out.variable] = item.link->parent_joint->limits->lower;
      robot.upper_[out.variable] = item.link->parent_joint->limits->upper;
      seen.insert(out.jointName);
    }
    const int index = static_cast<int>(robot.links_.size());
    robot.links_.push_back(std::move(out));
    const auto& children = item.link->child_links;
    for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back({*it, index});
  }
  for (const auto& name : activeJoints) {
    if (!seen.count(name)) {
      throw Error("unknown joint '" + name + "' in robot '" + robot.name_ + "'");
    }
  }
  return robot;
}

int RobotModel::linkIndex(const std::string& name) const {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == name) return static_cast<int>(i);
  }
  throw Error("robot '" + name_ + "' has no link '" + name + "'");
}

void RobotModel::forwardKinematics(ConstStateRef q, std::span<Eigen::Isometry3d> poses) const {
  if (q.size() != dof()) {
    throw Error("forward kinematics: configuration has " + std::to_string(q.size()) +
                " values, robot '" + name_ + "' has " + std::to_string(dof()) + " joints");
  }
  if (poses.size() != links_.size()) {
    throw Error("forward kinematics: pose buffer has the wrong size");
  }
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const RobotLink& l = links_[i];
    if (l.parent < 0) {
      poses[i] = l.jointOrigin;
      continue;
    }
    Eigen::Isometry3d t = poses[static_cast<std::size_t>(l.parent)] * l.jointOrigin;
    if (l.variable >= 0) {
      const double v = q[l.variable];
      if (l.jointType == JointType::kRevolute) {
        t.linear() *= Eigen::AngleAxisd(v, l.axis).toRotationMatrix();
      } else {
        t.translation() += t.linear() * (l.axis * v);
      }
    }
    poses[i] = t;
  }
}

Eigen::Isometry3d RobotModel::linkPose(ConstStateRef q, const std::string& link) const {
  std::vector<Eigen::Isometry3d> poses(links_.size());
  forwardKinematics(q, poses);
  return poses[static_cast<std::size_t>(linkIndex(link))];
}

}  // namespace lesplan
