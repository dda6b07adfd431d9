#include "lesplan/robot/motion_plan_request.h"

#include <algorithm>
#include <cmath>

#include "moveit_yaml.h"

namespace lesplan {
namespace {

using moveit_yaml::checkFields;
using moveit_yaml::emptyList;
namespace messages = moveit_yaml::messages;

/// Fails when the moveit_msgs/Constraints map `c` (at `key`) holds visibility constraints, or
/// (with `jointsToo`) any constraint at all.
void rejectUnsupported(const YAML::Node& c, const std::string& key, const YamlReader& reader,
                       bool jointsToo) {
  if (!c.IsDefined() || c.IsNull()) return;
  checkFields(c, key, reader, messages::kConstraints);
  moveit_yaml::checkScalar(c, key, "name", reader);
  std::vector<std::string> kinds = {"visibility_constraints"};
  if (jointsToo) {
    kinds.insert(kinds.begin(),
                 {"joint_constraints", "position_constraints", "orientation_constraints"});
  }
  for (const std::string& kind : kinds) {
    if (!emptyList(c[kind])) {
      reader.fail(c[kind], YamlReader::child(key, kind),
                  kind + (jointsToo ? " are not supported here (only goal constraints are)"
                                    : " are not supported (joint, position and orientation "
                                      "constraints are)"));
    }
  }
}

/// Tolerance `name` of a joint constraint: >= 0; missing is the default.
double readTolerance(const YAML::Node& jc, const std::string& key, const std::string& name,
                     const YamlReader& reader) {
  if (!YamlReader::has(jc, name)) return MotionPlanRequest::kDefaultJointTolerance;
  const std::string k = YamlReader::child(key, name);
  const double t = reader.readDouble(jc[name], k);
  if (t < 0) reader.fail(jc[name], k, "a tolerance must be >= 0, got " + jc[name].Scalar());
  return t;
}

std::vector<JointGoal> readJointGoal(const YAML::Node& c, const std::string& ck,
                                     const YamlReader& reader) {
  const std::string jk = YamlReader::child(ck, "joint_constraints");
  const YAML::Node joints = c["joint_constraints"];
  if (!joints.IsSequence()) reader.fail(joints, jk, "expected a list of joint constraints");
  std::vector<JointGoal> goal;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const std::string k = YamlReader::element(jk, i);
    const YAML::Node jc = joints[i];
    checkFields(jc, k, reader, messages::kJointConstraint);
    moveit_yaml::checkNumber(jc, k, "weight", reader);
    JointGoal g;
    g.joint =
        reader.readString(reader.require(jc, k, "joint_name"), YamlReader::child(k, "joint_name"));
    g.position =
        reader.readDouble(reader.require(jc, k, "position"), YamlReader::child(k, "position"));
    g.toleranceAbove = readTolerance(jc, k, "tolerance_above", reader);
    g.toleranceBelow = readTolerance(jc, k, "tolerance_below", reader);
    g.line = YamlReader::line(jc);
    for (const JointGoal& other : goal) {
      if (other.joint == g.joint) {
        reader.fail(
            jc, YamlReader::child(k, "joint_name"),
            "duplicate joint '" + g.joint + "' (also on line " + std::to_string(other.line) + ")");
      }
    }
    goal.push_back(std::move(g));
  }
  return goal;
}

/// The frame_id of a constraint's header (required: MoveIt rejects a constraint without one).
std::string readConstraintFrame(const YAML::Node& n, const std::string& k,
                                const YamlReader& reader) {
  const std::string hk = YamlReader::child(k, "header");
  const std::string frame = moveit_yaml::readFrameId(n["header"], hk, reader);
  if (frame.empty()) {
    reader.fail(moveit_yaml::has(n, "header") ? n["header"] : n, YamlReader::child(hk, "frame_id"),
                "a constraint needs the frame its target is given in");
  }
  return frame;
}

/// `weight` of a position or orientation constraint: finite and > 0; missing: 1.
double readWeight(const YAML::Node& n, const std::string& k, const YamlReader& reader) {
  if (!YamlReader::has(n, "weight")) return 1.0;
  const std::string wk = YamlReader::child(k, "weight");
  const double w = reader.readDouble(n["weight"], wk);
  if (!(w > 0) || !std::isfinite(w)) reader.fail(n["weight"], wk, "must be finite and > 0");
  return w;
}

/// A region of shape_msgs/SolidPrimitive: box, sphere or cylinder (cones are an error).
RegionShape primitiveRegion(const YAML::Node& node, const std::string& key,
                            const Eigen::Isometry3d& pose, const YamlReader& reader) {
  const CollisionPrimitive p = moveit_yaml::readPrimitive(node, key, reader);
  RegionShape r;
  r.size = p.size;
  r.pose = pose;
  if (p.type == CollisionPrimitive::Type::kBox) {
    r.type = RegionShape::Type::kBox;
  } else if (p.type == CollisionPrimitive::Type::kSphere) {
    r.type = RegionShape::Type::kSphere;
  } else if (p.type == CollisionPrimitive::Type::kCylinder) {
    r.type = RegionShape::Type::kCylinder;
  } else {
    reader.fail(node, key, "cone regions are not supported (box, sphere and cylinder are)");
  }
  return r;
}

/// A region of shape_msgs/Mesh: the convex hull of its vertices, as MoveIt's bodies::ConvexMesh
/// decides it.
RegionShape meshRegion(const YAML::Node& node, const std::string& key,
                       const Eigen::Isometry3d& pose, const YamlReader& reader) {
  const CollisionPrimitive mesh = moveit_yaml::readMesh(node, key, reader);
  try {
    return RegionShape::mesh(mesh.vertices, pose);
  } catch (const Error& e) {
    reader.fail(node, key, e.what());
  }
}

/// The region shapes of the list constraint_region.`name` (each read by `read`), posed by the
/// entries of `posesName` (in the header frame).
template <class Read>
std::vector<RegionShape> readRegionList(const YAML::Node& region, const std::string& rk,
                                        const std::string& name, const std::string& posesName,
                                        const YamlReader& reader, Read read) {
  const YAML::Node list = region[name];
  const std::string lk = YamlReader::child(rk, name);
  if (!emptyList(list) && !list.IsSequence()) reader.fail(list, lk, "expected a list of " + name);
  const std::size_t count = emptyList(list) ? 0 : list.size();
  const auto poses = moveit_yaml::readPoses(region, rk, posesName, count, reader);
  std::vector<RegionShape> shapes;
  for (std::size_t i = 0; i < count; ++i) {
    shapes.push_back(read(list[i], YamlReader::element(lk, i), poses[i], reader));
  }
  return shapes;
}

/// constraint_region: its primitives and meshes (MoveIt: the point lies in one of them).
std::vector<RegionShape> readRegion(const YAML::Node& n, const std::string& k,
                                    const YamlReader& reader) {
  const std::string rk = YamlReader::child(k, "constraint_region");
  const YAML::Node region = reader.require(n, k, "constraint_region");
  checkFields(region, rk, reader, messages::kBoundingVolume);
  std::vector<RegionShape> shapes =
      readRegionList(region, rk, "primitives", "primitive_poses", reader, primitiveRegion);
  for (RegionShape& m : readRegionList(region, rk, "meshes", "mesh_poses", reader, meshRegion)) {
    shapes.push_back(std::move(m));
  }
  if (shapes.empty()) {
    const YAML::Node list = region["primitives"];
    reader.fail(list.IsDefined() ? list : region, YamlReader::child(rk, "primitives"),
                "empty region");
  }
  return shapes;
}

/// A position or orientation constraint's key, line, frame (header.frame_id) and link_name,
/// the fields both kinds share.
template <class Constraint>
Constraint constraintTarget(const YAML::Node& n, const std::string& k, const YamlReader& reader) {
  Constraint c;
  c.key = k;
  c.line = YamlReader::line(n);
  c.frame = readConstraintFrame(n, k, reader);
  c.goal.link =
      reader.readString(reader.require(n, k, "link_name"), YamlReader::child(k, "link_name"));
  return c;
}

RequestPositionConstraint readPositionConstraint(const YAML::Node& n, const std::string& k,
                                                 const YamlReader& reader) {
  checkFields(n, k, reader, messages::kPositionConstraint);
  auto c = constraintTarget<RequestPositionConstraint>(n, k, reader);
  if (YamlReader::has(n, "target_point_offset")) {
    c.goal.offset = moveit_yaml::readPoint(n["target_point_offset"],
                                           YamlReader::child(k, "target_point_offset"), reader);
  }
  c.goal.region = readRegion(n, k, reader);
  c.goal.weight = readWeight(n, k, reader);
  return c;
}

RequestOrientationConstraint readOrientationConstraint(const YAML::Node& n, const std::string& k,
                                                       const YamlReader& reader) {
  checkFields(n, k, reader, messages::kOrientationConstraint);
  auto c = constraintTarget<RequestOrientationConstraint>(n, k, reader);
  c.goal.orientation = moveit_yaml::readQuaternion(reader.require(n, k, "orientation"),
                                                   YamlReader::child(k, "orientation"), reader);
  const char* axes[] = {"absolute_x_axis_tolerance", "absolute_y_axis_tolerance",
                        "absolute_z_axis_tolerance"};
  for (int i = 0; i < 3; ++i) {
    const std::string tk = YamlReader::child(k, axes[i]);
    const YAML::Node t = reader.require(n, k, axes[i]);
    c.goal.tolerance[i] = reader.readDouble(t, tk);
    if (!(c.goal.tolerance[i] >= 0) || !std::isfinite(c.goal.tolerance[i])) {
      reader.fail(t, tk, "a tolerance must be finite and >= 0");
    }
  }
  if (YamlReader::has(n, "parameterization")) {
    const std::string pk = YamlReader::child(k, "parameterization");
    const auto p = reader.readInt(n["parameterization"], pk);
    if (p != 0 && p != 1) {
      reader.fail(n["parameterization"], pk,
                  "unknown parameterization " + n["parameterization"].Scalar() +
                      " (known: 0 XYZ Euler angles, 1 rotation vector)");
    }
    c.goal.parameterization = p == 0 ? OrientationParameterization::kXyzEulerAngles
                                     : OrientationParameterization::kRotationVector;
  }
  c.goal.weight = readWeight(n, k, reader);
  return c;
}

/// The constraints of kind `kind` (a list) of the constraint set `c`, each read by `read`.
template <class Read>
auto readList(const YAML::Node& c, const std::string& ck, const std::string& kind,
              const YamlReader& reader, Read read) {
  std::vector<decltype(read(c, ck, reader))> out;
  const YAML::Node list = c[kind];
  if (emptyList(list)) return out;
  const std::string k = YamlReader::child(ck, kind);
  if (!list.IsSequence()) reader.fail(list, k, "expected a list of constraints");
  for (std::size_t i = 0; i < list.size(); ++i) {
    out.push_back(read(list[i], YamlReader::element(k, i), reader));
  }
  return out;
}

void readGoal(const YAML::Node& root, const YamlReader& reader, MotionPlanRequest& r) {
  const std::string key = "goal_constraints";
  const YAML::Node list = root[key];
  if (emptyList(list)) reader.fail(list.IsDefined() ? list : root, key, "empty goal");
  if (!list.IsSequence()) reader.fail(list, key, "expected a list of constraint sets");
  if (list.size() > 1) {
    reader.fail(list[1], YamlReader::element(key, 1),
                "only one goal constraint set is supported, got " + std::to_string(list.size()));
  }
  const std::string ck = YamlReader::element(key, 0);
  const YAML::Node c = list[0];
  rejectUnsupported(c, ck, reader, false);
  const bool joints = !emptyList(c["joint_constraints"]);
  for (const char* kind : {"position_constraints", "orientation_constraints"}) {
    if (joints && !emptyList(c[kind])) {
      reader.fail(c[kind], YamlReader::child(ck, kind),
                  std::string(kind) +
                      " together with joint_constraints are not supported (a goal is joint "
                      "constraints or position and orientation constraints)");
    }
  }
  r.positionGoal = readList(c, ck, "position_constraints", reader, readPositionConstraint);
  r.orientationGoal = readList(c, ck, "orientation_constraints", reader, readOrientationConstraint);
  if (joints) {
    r.goal = readJointGoal(c, ck, reader);
  } else if (!r.hasPoseGoal()) {
    const std::string jk = YamlReader::child(ck, "joint_constraints");
    reader.fail(c["joint_constraints"].IsDefined() ? c["joint_constraints"] : c, jk, "empty goal");
  }
}

/// allowed_planning_time, num_planning_attempts and planner_id (kept for reporting).
void readPlanningLimits(const YAML::Node& root, const YamlReader& reader, MotionPlanRequest& r) {
  if (YamlReader::has(root, "allowed_planning_time")) {
    const double t = reader.readDouble(root["allowed_planning_time"], "allowed_planning_time");
    if (!(t > 0)) {
      reader.fail(root["allowed_planning_time"], "allowed_planning_time", "must be > 0");
    }
    r.allowedPlanningTime = t;
  }
  if (YamlReader::has(root, "num_planning_attempts")) {
    const auto n = reader.readInt(root["num_planning_attempts"], "num_planning_attempts");
    if (n < 0 || n > 1000000) {
      reader.fail(root["num_planning_attempts"], "num_planning_attempts", "out of range");
    }
    r.numPlanningAttempts = static_cast<int>(n);
  }
  if (YamlReader::has(root, "planner_id")) {
    r.plannerId = reader.readScalar(root["planner_id"], "planner_id");
  }
}

/// moveit_msgs/WorkspaceParameters {header, min_corner, max_corner}: checked, not used (the
/// bounds of floating and planar joints, which a joint-space problem of an arm does not have).
void checkWorkspace(const YAML::Node& root, const YamlReader& reader) {
  const std::string key = "workspace_parameters";
  const YAML::Node w = root[key];
  if (!w.IsDefined() || w.IsNull()) return;
  checkFields(w, key, reader, messages::kWorkspaceParameters);
  (void)moveit_yaml::readFrameId(w["header"], YamlReader::child(key, "header"), reader);
  for (const char* corner : {"min_corner", "max_corner"}) {
    if (YamlReader::has(w, corner)) {
      (void)moveit_yaml::readPoint(w[corner], YamlReader::child(key, corner), reader);
    }
  }
}

/// The top-level fields lesplan does not use: numbers must be numbers and names scalars;
/// reference_trajectories (hints for some planners) give a warning when non-empty.
void checkUnusedRequestFields(const YAML::Node& root, const YamlReader& reader,
                              std::vector<std::string>& warnings) {
  checkWorkspace(root, reader);
  moveit_yaml::checkNumber(root, "", "max_cartesian_speed", reader);
  for (const char* name :
       {"pipeline_id", "cartesian_speed_end_effector_link", "cartesian_speed_limited_link"}) {
    moveit_yaml::checkScalar(root, "", name, reader);
  }
  const YAML::Node references = root["reference_trajectories"];
  if (!emptyList(references)) {
    if (!references.IsSequence()) {
      reader.fail(references, "reference_trajectories", "expected a list");
    }
    warnings.push_back(reader.message(references, "reference_trajectories",
                                      "ignored: " + std::to_string(references.size()) +
                                          " reference trajectories (lesplan plans without them)"));
  }
}

/// max_velocity_scaling_factor or max_acceleration_scaling_factor: in [0, 1]; 0 (MoveIt's "not
/// set", which its time parameterisations read as 1.0) and a missing key give nullopt.
std::optional<double> readScaling(const YAML::Node& root, const char* key,
                                  const YamlReader& reader) {
  if (!YamlReader::has(root, key)) return std::nullopt;
  const double f = reader.readDouble(root[key], key);
  if (!(f >= 0 && f <= 1)) {
    reader.fail(root[key], key,
                "a scaling factor must be in [0, 1] (0: 1.0), got " + root[key].Scalar());
  }
  if (f == 0) return std::nullopt;
  return f;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

MotionPlanRequest MotionPlanRequest::fromYamlString(
    const std::string& text, const std::string& source,
    const std::optional<Srdf::VirtualJoint>& virtualJoint) {
  const YamlReader reader(source);
  const YAML::Node root = moveit_yaml::loadMessage(text, reader, messages::kMotionPlanRequest);
  MotionPlanRequest r;
  r.source = source;
  r.groupName = reader.readString(reader.require(root, "", "group_name"), "group_name");
  readPlanningLimits(root, reader, r);
  moveit_yaml::RobotStateFields start = moveit_yaml::readRobotState(
      root["start_state"], "start_state", reader, virtualJoint, r.warnings);
  r.startJoints = std::move(start.jointPositions);
  r.startBasePose = start.basePose;
  readGoal(root, reader, r);
  rejectUnsupported(root["path_constraints"], "path_constraints", reader, true);
  const YAML::Node trajectory = root["trajectory_constraints"];
  if (trajectory.IsDefined() && !trajectory.IsNull()) {
    checkFields(trajectory, "trajectory_constraints", reader, messages::kTrajectoryConstraints);
    if (!emptyList(trajectory["constraints"])) {
      reader.fail(trajectory["constraints"], "trajectory_constraints.constraints",
                  "trajectory_constraints are not supported");
    }
  }
  checkUnusedRequestFields(root, reader, r.warnings);
  r.maxVelocityScaling = readScaling(root, "max_velocity_scaling_factor", reader);
  r.maxAccelerationScaling = readScaling(root, "max_acceleration_scaling_factor", reader);
  return r;
}

MotionPlanRequest MotionPlanRequest::fromYamlFile(
    const std::string& path, const std::optional<Srdf::VirtualJoint>& virtualJoint) {
  return fromYamlString(moveit_yaml::readFile(path, "motion plan request file"), path,
                        virtualJoint);
}

void MotionPlanRequest::checkGoalJoints(const std::vector<std::string>& groupJoints) const {
  const YamlReader reader(source);
  for (std::size_t i = 0; i < goal.size(); ++i) {
    if (!contains(groupJoints, goal[i].joint)) {
      reader.failAt(goal[i].line,
                    "goal_constraints[0].joint_constraints[" + std::to_string(i) + "]",
                    "joint '" + goal[i].joint + "' is not a joint of group '" + groupName + "'");
    }
  }
}

void MotionPlanRequest::checkStartJoints(const std::vector<std::string>& knownJoints) const {
  const YamlReader reader(source);
  for (const auto& [joint, position] : startJoints) {
    if (!contains(knownJoints, joint)) {
      reader.failAt(0, "start_state.joint_state.name", "unknown joint '" + joint + "'");
    }
  }
}

State MotionPlanRequest::goalState(const std::vector<std::string>& groupJoints) const {
  checkGoalJoints(groupJoints);
  const YamlReader reader(source);
  State q(static_cast<Eigen::Index>(groupJoints.size()));
  for (std::size_t j = 0; j < groupJoints.size(); ++j) {
    const auto it = std::find_if(goal.begin(), goal.end(),
                                 [&](const JointGoal& g) { return g.joint == groupJoints[j]; });
    if (it == goal.end()) {
      reader.failAt(
          0, "goal_constraints[0].joint_constraints",
          "no constraint for joint '" + groupJoints[j] + "' of group '" + groupName + "'");
    }
    q[static_cast<Eigen::Index>(j)] = it->position;
  }
  return q;
}

State MotionPlanRequest::startState(const std::vector<std::string>& groupJoints) const {
  const YamlReader reader(source);
  State q(static_cast<Eigen::Index>(groupJoints.size()));
  for (std::size_t j = 0; j < groupJoints.size(); ++j) {
    const auto it = startJoints.find(groupJoints[j]);
    if (it == startJoints.end()) {
      reader.failAt(0, "start_state.joint_state",
                    "no position for joint '" + groupJoints[j] + "' of group '" + groupName + "'");
    }
    q[static_cast<Eigen::Index>(j)] = it->second;
  }
  return q;
}

}  // namespace lesplan
