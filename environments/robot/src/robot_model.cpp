#include "lesplan/robot/robot_model.h"

#include <console_bridge/console.h>
#include <tinyxml2.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>

#include "lesplan/core/text_file.h"
#include "lesplan/robot/mesh_file.h"
#include "lesplan/robot/package_resolver.h"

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

/// `v` as the shortest of %g-style text ("1e+300", "0.5").
std::string formatNumber(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

/// Throws "<what>: <field> = <value> ..." unless every coefficient of `m` is finite and of
/// magnitude <= kMaxGeometryMagnitude.
template <class M>
void requireBounded(const M& m, const std::string& what, const std::string& field) {
  for (Eigen::Index i = 0; i < m.size(); ++i) {
    const double v = m.data()[i];
    if (!std::isfinite(v))
      throw Error(what + ": " + field + " is not finite (" + std::to_string(v) + ")");
    if (std::abs(v) > kMaxGeometryMagnitude) {
      std::ostringstream s;
      s << what << ": " << field << " has " << v << ", larger in magnitude than "
        << kMaxGeometryMagnitude << " m";
      throw Error(s.str());
    }
  }
}

/// Shape and origin of the primitive `prim` from a URDF box, sphere or cylinder.
void readBasicShape(const urdf::Geometry& g, const std::string& link, CollisionPrimitive& prim) {
  switch (g.type) {
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(g);
      prim.type = CollisionPrimitive::Type::kSphere;
      prim.size = Eigen::Vector3d(s.radius, 0, 0);
      if (!(s.radius > 0)) throw Error("link '" + link + "': sphere radius must be > 0");
      break;
    }
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g);
      prim.type = CollisionPrimitive::Type::kBox;
      prim.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      if (!(prim.size.minCoeff() > 0)) throw Error("link '" + link + "': box sizes must be > 0");
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& y = static_cast<const urdf::Cylinder&>(g);
      prim.type = CollisionPrimitive::Type::kCylinder;
      prim.size = Eigen::Vector3d(y.radius, y.length, 0);
      if (!(y.radius > 0 && y.length > 0)) {
        throw Error("link '" + link + "': cylinder radius and length must be > 0");
      }
      break;
    }
    default:
      throw Error("link '" + link + "': unsupported collision geometry type");
  }
}

/// Appends the collision volumes of `c` to `out`: one primitive for a box, sphere or cylinder,
/// one convex mesh per part of a mesh (its URI resolved by `resolver` against `baseDir`).
void appendPrimitives(const urdf::Collision& c, const std::string& baseDir,
                      const PackageResolver& resolver, const std::string& link,
                      std::vector<CollisionPrimitive>& out) {
  if (!c.geometry) throw Error("link '" + link + "': collision without geometry");
  CollisionPrimitive prim;
  prim.origin = toIsometry(c.origin);
  if (c.geometry->type != urdf::Geometry::MESH) {
    readBasicShape(*c.geometry, link, prim);
    out.push_back(std::move(prim));
    return;
  }
  const auto& m = static_cast<const urdf::Mesh&>(*c.geometry);
  prim.type = CollisionPrimitive::Type::kConvexMesh;
  try {
    const std::string path = resolver.resolve(m.filename, baseDir);
    for (auto& part : readMeshParts(path, Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z))) {
      prim.vertices = std::move(part);
      out.push_back(prim);
    }
  } catch (const Error& e) {
    throw Error("link '" + link + "', mesh '" + m.filename + "': " + e.what());
  }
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

/// Collects what urdfdom logs through console_bridge while it parses, as one line ("; "
/// between messages), instead of printing it.
class UrdfLogCapture final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_WARN) return;
    std::string line = text;
    for (char& c : line) {
      if (c == '\n' || c == '\r') c = ' ';
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      errors_ += (errors_.empty() ? "" : "; ") + line;
    }
  }
  [[nodiscard]] const std::string& errors() const { return errors_; }

 private:
  std::string errors_;
};

/// Parses the URDF text. urdfdom reports problems by logging them (and, for some, by dropping
/// the element: a `<box size="5 nan 5"/>` loses its collision element): any error it logs is an
/// Error carrying the log, so nothing is dropped silently. console_bridge's handler is global,
/// so parses are serialised.
/// Clears every link's child lists: urdfdom links own their children by shared_ptr, so a model
/// whose joints form a cycle (a link with two parents) would never be freed.
void breakLinkCycles(urdf::ModelInterface& model) {
  for (auto& [name, link] : model.links_) {
    if (!link) continue;
    link->child_links.clear();
    link->child_joints.clear();
  }
}

/// Breaks a parsed model's link cycles when it goes out of scope, however the scope is left.
class LinkCycleBreaker {
 public:
  explicit LinkCycleBreaker(urdf::ModelInterface& model) : model_(model) {}
  LinkCycleBreaker(const LinkCycleBreaker&) = delete;
  LinkCycleBreaker& operator=(const LinkCycleBreaker&) = delete;
  ~LinkCycleBreaker() { breakLinkCycles(model_); }

 private:
  urdf::ModelInterface& model_;
};

/// Throws Error when the XML nests elements deeper than tinyxml2's limit
/// (TINYXML2_MAX_ELEMENT_DEPTH, 100; a URDF needs about 5): urdfdom's parser recurses once per
/// level and would overflow the stack on input nested tens of thousands deep. tinyxml2 stops at
/// its limit without recursing further. Other XML errors are left to urdfdom, which names them.
void requireShallowXml(const std::string& xml) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) == tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED) {
    throw Error("malformed URDF: elements nested more than " +
                std::to_string(TINYXML2_MAX_ELEMENT_DEPTH) + " deep (line " +
                std::to_string(doc.ErrorLineNum()) + ")");
  }
}

urdf::ModelInterfaceSharedPtr parseUrdf(const std::string& xml) {
  requireShallowXml(xml);
  static std::mutex mutex;
  const std::lock_guard<std::mutex> lock(mutex);
  UrdfLogCapture capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr model;
  std::string thrown;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    thrown = e.what();
  }
  console_bridge::restorePreviousOutputHandler();
  std::string log = capture.errors();
  if (!thrown.empty()) log = thrown + (log.empty() ? "" : "; " + log);
  if (!log.empty()) {
    if (model) breakLinkCycles(*model);
    throw Error("malformed URDF: " + log);
  }
  if (!model || !model->getRoot()) {
    if (model) breakLinkCycles(*model);
    throw Error("malformed URDF: urdfdom found no robot in it");
  }
  return model;
}

/// Throws unless the joints of `model` form a tree: every link is the child of at most one
/// joint, and every link is reached from the root (a link off the root's tree lies on a joint
/// cycle, as every link but the root has a parent).
void checkTree(const urdf::ModelInterface& model) {
  std::map<std::string, const urdf::Joint*> parentJoint;
  for (const auto& [name, joint] : model.joints_) {
    const auto [it, added] = parentJoint.emplace(joint->child_link_name, joint.get());
    if (!added) {
      const urdf::Joint& first = *it->second;
      throw Error("link '" + joint->child_link_name + "' has two parents: '" +
                  first.parent_link_name + "' (joint '" + first.name + "') and '" +
                  joint->parent_link_name + "' (joint '" + joint->name + "')");
    }
  }
  std::set<std::string> reached;
  std::vector<const urdf::Link*> stack{model.getRoot().get()};
  while (!stack.empty()) {
    const urdf::Link* link = stack.back();
    stack.pop_back();
    if (!reached.insert(link->name).second)
      throw Error("joint cycle through link '" + link->name + "'");
    for (const auto& child : link->child_links) stack.push_back(child.get());
  }
  for (const auto& [name, link] : model.links_) {
    if (reached.count(name)) continue;
    // Follow the parents from `name` until a link repeats: that loop is the cycle.
    std::vector<std::string> chain{name};
    std::set<std::string> onChain{name};
    for (;;) {
      const std::string& parent = parentJoint.at(chain.back())->parent_link_name;
      chain.push_back(parent);
      if (!onChain.insert(parent).second) break;
    }
    std::string cycle;
    for (auto it = std::find(chain.begin(), chain.end(), chain.back()); it != chain.end(); ++it) {
      cycle += (cycle.empty() ? "" : " -> ") + *it;
    }
    throw Error("joint cycle: " + cycle + " (the links of a URDF must form a tree with root '" +
                model.getRoot()->name + "')");
  }
}

/// `name` with each control character as \xNN, so that a message naming it stays one line.
std::string printableName(const std::string& name) {
  std::string out;
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u != 0x7f) {
      out += c;
      continue;
    }
    char buf[8];
    std::snprintf(buf, sizeof buf, "\\x%02x", u);
    out += buf;
  }
  return out;
}

/// Throws for a link or joint name holding a control character (a newline, a tab, ...): names
/// become CSV columns, YAML scalars and one-line messages, and no robot needs them.
void checkNames(const urdf::ModelInterface& model) {
  const auto check = [](const std::string& kind, const std::string& name) {
    for (const char c : name) {
      const auto u = static_cast<unsigned char>(c);
      if (u < 0x20 || u == 0x7f) {
        throw Error(kind + " name '" + printableName(name) + "' holds a control character");
      }
    }
  };
  for (const auto& [name, link] : model.links_) check("link", name);
  for (const auto& [name, joint] : model.joints_) check("joint", name);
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

/// Throws unless the parent joint of `l` can be a state variable: not fixed, continuous or
/// mimic, and with limits lower < upper.
void requireActiveJoint(const RobotLink& l) {
  const std::string& name = l.jointName;
  if (l.jointType == JointType::kFixed) throw Error("active joint '" + name + "' is a fixed joint");
  if (l.continuous) {
    throw Error("active joint '" + name +
                "' is continuous: it has no limits for the state-space bounds");
  }
  if (l.mimic) throw Error("active joint '" + name + "' is a mimic joint");
  if (!l.hasLimits || !(l.lower < l.upper)) {
    throw Error("active joint '" + name + "' has no limits with lower < upper");
  }
}

/// The joint fields of `out` from the link's parent joint `j`: name, type, origin, unit axis,
/// limits and whether it is continuous or a mimic joint.
void readParentJoint(const urdf::Joint& j, RobotLink& out) {
  out.jointName = j.name;
  out.jointType = toJointType(j);
  out.jointOrigin = toIsometry(j.parent_to_joint_origin_transform);
  if (out.jointType == JointType::kFixed) return;
  Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
  if (!(axis.norm() > 1e-12)) throw Error("joint '" + j.name + "': zero axis");
  out.axis = axis.normalized();
  out.continuous = j.type == urdf::Joint::CONTINUOUS;
  out.mimic = static_cast<bool>(j.mimic);
  if (j.limits) {
    out.hasLimits = true;
    out.lower = j.limits->lower;
    out.upper = j.limits->upper;
    out.maxVelocity = j.limits->velocity;
  }
}

/// Throws unless the joint's origin, axis and limits are finite (and the origin bounded).
void requireFiniteJoint(const urdf::Joint& j) {
  const std::string what = "joint '" + j.name + "'";
  const urdf::Pose& o = j.parent_to_joint_origin_transform;
  requireBounded(Eigen::Vector3d(o.position.x, o.position.y, o.position.z), what, "origin xyz");
  requireBounded(Eigen::Vector4d(o.rotation.x, o.rotation.y, o.rotation.z, o.rotation.w), what,
                 "origin rotation");
  requireBounded(Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z), what, "axis");
  if (j.limits && !(std::isfinite(j.limits->lower) && std::isfinite(j.limits->upper))) {
    throw Error(what + ": limits are not finite");
  }
  if (j.limits && !(std::isfinite(j.limits->velocity) && j.limits->velocity >= 0)) {
    throw Error(what + ": velocity limit " + formatNumber(j.limits->velocity) +
                " is not a finite number >= 0");
  }
  const bool bounded = j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::PRISMATIC;
  if (!j.limits || !bounded) return;
  const double lower = j.limits->lower, upper = j.limits->upper;
  if (!(std::abs(lower) <= kMaxJointLimit && std::abs(upper) <= kMaxJointLimit)) {
    throw Error(what + ": limits [" + formatNumber(lower) + ", " + formatNumber(upper) +
                "] exceed +-" + formatNumber(kMaxJointLimit) +
                " (the planner's step size and distances would overflow)");
  }
  if (lower > upper) {
    throw Error(what + ": lower limit " + formatNumber(lower) + " > upper limit " +
                formatNumber(upper));
  }
}

/// The link `link` with parent index `parent` (-1 for the root): its joint and collision volumes
/// (mesh URIs resolved by `resolver` against `baseDir`). Visual geometry is not read.
RobotLink toRobotLink(const urdf::Link& link, int parent, const std::string& baseDir,
                      const PackageResolver& resolver) {
  RobotLink out;
  out.name = link.name;
  out.parent = parent;
  if (link.parent_joint) {
    requireFiniteJoint(*link.parent_joint);
    readParentJoint(*link.parent_joint, out);
  }
  for (const auto& c : link.collision_array) {
    if (c) appendPrimitives(*c, baseDir, resolver, out.name, out.collisions);
  }
  for (const CollisionPrimitive& p : out.collisions) {
    requireValidGeometry(p, "link '" + out.name + "' collision");
  }
  return out;
}

/// The text of the URDF file at `path`.
std::string readUrdfText(const std::string& path) { return readTextFile(path, "URDF file"); }

/// The directory of the file at `path` ("." for a bare file name).
std::string directoryOf(const std::string& path) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return dir.empty() ? "." : dir;
}

}  // namespace

void requireValidGeometry(const CollisionPrimitive& p, const std::string& what) {
  requireBounded(p.size, what, "size");
  requireBounded(p.origin.translation(), what, "position");
  requireBounded(p.origin.linear(), what, "rotation");
  for (const Eigen::Vector3d& v : p.vertices) requireBounded(v, what, "a mesh vertex");
}

RobotModel RobotModel::loadUrdfFile(const std::string& path, const UrdfLoadOptions& options) {
  const std::string xml = readUrdfText(path);
  try {
    return loadUrdfString(xml, directoryOf(path), options);
  } catch (const Error& e) {
    throw Error("URDF '" + path + "': " + e.what());
  }
}

RobotModel RobotModel::loadUrdfString(const std::string& xml, const std::string& baseDir,
                                      const UrdfLoadOptions& options) {
  const urdf::ModelInterfaceSharedPtr model = parseUrdf(xml);
  const LinkCycleBreaker breaker(*model);
  checkTree(*model);
  checkNames(*model);
  const PackageResolver resolver(options.packagePaths);
  RobotModel robot;
  robot.name_ = model->getName();
  // Depth-first from the root: parents come before their children.
  struct Item {
    urdf::LinkConstSharedPtr link;
    int parent;
  };
  std::vector<Item> stack{{model->getRoot(), -1}};
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    const int index = static_cast<int>(robot.links_.size());
    robot.links_.push_back(toRobotLink(*item.link, item.parent, baseDir, resolver));
    const auto& children = item.link->child_links;
    for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back({*it, index});
  }
  return robot;
}

RobotModel RobotModel::fromUrdfFile(const std::string& path,
                                    const std::vector<std::string>& activeJoints,
                                    const UrdfLoadOptions& options) {
  const RobotModel model = loadUrdfFile(path, options);
  try {
    return model.withActiveJoints(activeJoints);
  } catch (const Error& e) {
    throw Error("URDF '" + path + "': " + e.what());
  }
}

RobotModel RobotModel::fromUrdfString(const std::string& xml,
                                      const std::vector<std::string>& activeJoints,
                                      const std::string& baseDir, const UrdfLoadOptions& options) {
  return loadUrdfString(xml, baseDir, options).withActiveJoints(activeJoints);
}

RobotModel RobotModel::withActiveJoints(const std::vector<std::string>& joints) const {
  if (joints.empty()) throw Error("robot '" + name_ + "': no active joints");
  const std::map<std::string, int> variableOf = variableIndices(joints);
  RobotModel robot = *this;
  robot.jointNames_ = joints;
  robot.lower_ = State::Zero(static_cast<Eigen::Index>(joints.size()));
  robot.upper_ = robot.lower_;
  robot.maxVelocity_ = robot.lower_;
  std::set<std::string> seen;
  for (RobotLink& l : robot.links_) {
    l.variable = -1;
    const auto it = l.parent >= 0 ? variableOf.find(l.jointName) : variableOf.end();
    if (it == variableOf.end()) continue;
    requireActiveJoint(l);
    l.variable = it->second;
    robot.lower_[l.variable] = l.lower;
    robot.upper_[l.variable] = l.upper;
    robot.maxVelocity_[l.variable] = l.maxVelocity;
    seen.insert(l.jointName);
  }
  for (const auto& name : joints) {
    if (!seen.count(name)) {
      throw Error("unknown joint '" + name + "' in robot '" + robot.name_ + "'");
    }
  }
  return robot;
}

RobotModel RobotModel::withHeldPositions(const std::map<std::string, double>& positions) const {
  RobotModel robot = *this;
  std::set<std::string> unknown;
  for (const auto& [name, value] : positions) unknown.insert(name);
  for (RobotLink& l : robot.links_) {
    if (l.parent < 0 || l.jointType == JointType::kFixed) continue;
    const auto it = positions.find(l.jointName);
    if (it == positions.end()) continue;
    unknown.erase(l.jointName);
    if (!std::isfinite(it->second)) {
      throw Error("robot '" + name_ + "': held position of joint '" + l.jointName +
                  "' is not finite");
    }
    if (l.variable < 0) l.heldPosition = it->second;
  }
  if (!unknown.empty()) {
    std::string names;
    for (const auto& n : unknown) names += (names.empty() ? "'" : ", '") + n + "'";
    throw Error("robot '" + name_ + "': cannot hold " + names + ": not movable joints");
  }
  return robot;
}

RobotModel RobotModel::withBasePose(const Eigen::Isometry3d& pose) const {
  const Eigen::Matrix3d r = pose.linear();
  if (!pose.matrix().allFinite() ||
      pose.translation().cwiseAbs().maxCoeff() > kMaxGeometryMagnitude) {
    throw Error("robot '" + name_ + "': base pose is not finite or beyond +-1e4 m");
  }
  if (!(r.transpose() * r).isApprox(Eigen::Matrix3d::Identity(), 1e-9) ||
      std::abs(r.determinant() - 1.0) > 1e-9) {
    throw Error("robot '" + name_ + "': base pose's rotation is not a rotation matrix");
  }
  RobotModel robot = *this;
  robot.links_.front().jointOrigin = pose;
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
    // An inactive joint held at 0 is skipped, so models without held positions compute exactly
    // what they always did.
    if (l.variable >= 0 || l.heldPosition != 0.0) {
      const double v = l.variable >= 0 ? q[l.variable] : l.heldPosition;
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
