#include "lesplan/robot/moveit_environment.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <regex>
#include <set>

#include "lesplan/core/goal.h"
#include "lesplan/core/nearest_name.h"
#include "lesplan/core/objective.h"
#include "lesplan/robot/allowed_collision_matrix.h"
#include "lesplan/robot/motion_plan_request.h"
#include "lesplan/robot/moveit_scene.h"
#include "lesplan/robot/package_resolver.h"
#include "lesplan/robot/pose_goal.h"
#include "lesplan/robot/robot_world.h"
#include "lesplan/robot/srdf.h"

namespace lesplan {
namespace {

namespace fs = std::filesystem;
using JointValues = std::map<std::string, double>;

/// Everything read from the files, before the problem is assembled.
struct MoveItInputs {
  RobotModel robot;
  Srdf srdf;
  std::vector<std::string> joints;
  MoveItScene scene;
  std::optional<MotionPlanRequest> request;
  /// The SRDF's warnings (Srdf::validate).
  std::vector<std::string> warnings = {};
};

std::string groupOf(const MoveItProblemSpec& spec, const std::optional<MotionPlanRequest>& req) {
  if (!spec.group.empty()) return spec.group;
  if (req && !req->groupName.empty()) return req->groupName;
  throw Error("no planning group: give `group` or a request with group_name");
}

/// The SRDF's virtual joint when it places the URDF's root link (MoveIt skips one that does not).
std::optional<Srdf::VirtualJoint> rootVirtualJoint(const Srdf& srdf, const RobotModel& robot) {
  const auto& joint = srdf.virtualJoint();
  if (joint && joint->childLink == robot.links().front().name) return joint;
  return std::nullopt;
}

MoveItInputs readInputs(const MoveItProblemSpec& spec) {
  const PackageResolver resolver(spec.packagePaths);
  const std::string urdf = resolver.resolve(spec.urdf, ".");
  const RobotModel full = RobotModel::loadUrdfFile(urdf, UrdfLoadOptions{spec.packagePaths});
  Srdf srdf = Srdf::fromFile(resolver.resolve(spec.srdf, "."));
  std::vector<std::string> warnings = srdf.validate(full);
  const std::optional<Srdf::VirtualJoint> virtualJoint = rootVirtualJoint(srdf, full);
  std::optional<MotionPlanRequest> request;
  if (!spec.request.empty()) {
    request = MotionPlanRequest::fromYamlFile(spec.request, virtualJoint);
  }
  const std::string group = groupOf(spec, request);
  std::vector<std::string> joints = srdf.groupJoints(group, full);
  RobotModel robot = full.withActiveJoints(joints);
  MoveItScene scene = spec.scene.empty()
                          ? MoveItScene{}
                          : MoveItScene::fromYamlFile(spec.scene, robot, virtualJoint);
  if (!scene.robotModelName.empty() && scene.robotModelName != full.name()) {
    // MoveIt warns the same way and uses the scene with the loaded robot.
    warnings.push_back(spec.scene + ": robot_model_name '" + scene.robotModelName +
                       "' is not the URDF's robot '" + full.name() +
                       "'; the scene is used with the URDF's robot");
  }
  return {std::move(robot), std::move(srdf),    std::move(joints),
          std::move(scene), std::move(request), std::move(warnings)};
}

/// The joints the scene's robot_state and the request's start_state give values for that the
/// problem does not plan for: movable joints to hold, and joints the URDF declares fixed (whose
/// values are ignored), sorted.
struct HeldJoints {
  JointValues held;
  std::set<std::string> ignored;
};

std::string quotedList(const std::set<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "'" : ", '") + n + "'";
  return s;
}

/// Adds the values `values` of the state `key` of file `file` to `out`: a name that is no joint
/// of the robot is an error naming it and the file, as is one of a fixed joint when `strict`.
void addStateValues(const JointValues& values, const std::string& file, const std::string& key,
                    const MoveItInputs& in, bool strict, HeldJoints& out) {
  std::map<std::string, JointType> types;
  for (const RobotLink& l : in.robot.links()) {
    if (l.parent >= 0) types[l.jointName] = l.jointType;
  }
  std::set<std::string> fixed;
  for (const auto& [name, value] : values) {
    const auto it = types.find(name);
    if (it == types.end()) {
      throw Error(file + ": " + key + ": unknown joint '" + name + "' (robot '" + in.robot.name() +
                  "' has no joint of that name)");
    }
    if (it->second == JointType::kFixed) {
      fixed.insert(name);
    } else {
      out.held[name] = value;  // the request's start state after the scene's robot state
    }
  }
  if (strict && !fixed.empty()) {
    throw Error(file + ": " + key + ": values of joints the URDF declares fixed: " +
                quotedList(fixed) + " (strict: an error, not ignored)");
  }
  out.ignored.insert(fixed.begin(), fixed.end());
}

/// The values of the joints the problem does not plan for: the scene's robot state, then the
/// request's start state on top of it (MoveIt's start state is a difference to the scene's).
HeldJoints heldJoints(const MoveItProblemSpec& spec, const MoveItInputs& in) {
  HeldJoints out;
  addStateValues(in.scene.jointPositions, spec.scene, "robot_state.joint_state", in, spec.strict,
                 out);
  if (in.request) {
    addStateValues(in.request->startJoints, spec.request, "start_state.joint_state", in,
                   spec.strict, out);
  }
  for (const std::string& j : in.joints) out.held.erase(j);
  return out;
}

State stateFromValues(const std::vector<std::string>& joints, const JointValues& values,
                      const std::string& what) {
  State x(static_cast<Eigen::Index>(joints.size()));
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const auto it = values.find(joints[i]);
    if (it == values.end()) throw Error(what + " has no value for joint '" + joints[i] + "'");
    x[static_cast<Eigen::Index>(i)] = it->second;
  }
  return x;
}

/// A state given in the environment file: a list of the group's joint values or a named state.
State chosenState(const MoveItStateChoice& choice, const MoveItInputs& in, const std::string& group,
                  const std::string& what) {
  if (!choice.named.empty()) {
    JointValues values;
    for (const auto& [name, value] : in.srdf.namedState(choice.named, group, in.robot)) {
      values[name] = value;
    }
    return stateFromValues(in.joints, values, what + " (named state '" + choice.named + "')");
  }
  if (choice.values.size() != in.joints.size()) {
    throw Error(what + " has " + std::to_string(choice.values.size()) + " values, the group '" +
                group + "' " + std::to_string(in.joints.size()) + " joints");
  }
  return Eigen::Map<const State>(choice.values.data(),
                                 static_cast<Eigen::Index>(choice.values.size()));
}

State startState(const MoveItProblemSpec& spec, const MoveItInputs& in, const std::string& group) {
  if (spec.start.given()) return chosenState(spec.start, in, group, "start");
  if (!in.request) {
    const bool sceneGivesAll =
        !in.scene.jointPositions.empty() &&
        std::all_of(in.joints.begin(), in.joints.end(),
                    [&](const std::string& j) { return in.scene.jointPositions.count(j) > 0; });
    if (!sceneGivesAll) {
      throw Error(
          "no start state: give `start`, a request, or a scene whose robot_state gives the "
          "group's joints");
    }
    return stateFromValues(in.joints, in.scene.jointPositions, "the scene's robot_state");
  }
  JointValues values = in.scene.jointPositions;
  for (const auto& [name, value] : in.request->startJoints) values[name] = value;
  return stateFromValues(in.joints, values, "the request's start_state");
}

/// The goal of goal_constraints[0]: the largest ball inside the joint-tolerance box when every
/// planned joint is constrained, otherwise the box, unconstrained joints spanning their limits.
std::unique_ptr<Goal> requestGoal(const MotionPlanRequest& request, const MoveItInputs& in) {
  request.checkGoalJoints(in.joints);
  State lower = in.robot.lower(), upper = in.robot.upper();
  std::vector<bool> constrained(in.joints.size(), false);
  for (const auto& c : request.goal) {
    const auto at = std::find(in.joints.begin(), in.joints.end(), c.joint) - in.joints.begin();
    lower[at] = c.position - c.toleranceBelow;
    upper[at] = c.position + c.toleranceAbove;
    constrained[static_cast<std::size_t>(at)] = true;
  }
  if (std::all_of(constrained.begin(), constrained.end(), [](bool b) { return b; })) {
    const State centre = 0.5 * (lower + upper);
    return std::make_unique<GoalState>(centre, 0.5 * (upper - lower).minCoeff());
  }
  return std::make_unique<GoalBox>(lower, upper);
}

/// The base pose planned with: the request's start state's, else the scene's robot state's (MoveIt
/// applies the start state on top of the scene's state); nullopt when neither gives one.
std::optional<Eigen::Isometry3d> plannedBasePose(const MoveItInputs& in) {
  if (in.request && in.request->startBasePose) return in.request->startBasePose;
  return in.scene.basePose;
}

/// The frames a constraint header may name, posed in the world frame: the scene's fixed frames
/// (its links moved from the scene's base pose to `robot`'s, the one planned with), or without a
/// scene 'world' and the links fixed to the root.
std::map<std::string, Eigen::Isometry3d> constraintFrames(const MoveItInputs& in,
                                                          const RobotModel& robot) {
  const auto& links = robot.links();
  if (!in.scene.frames.empty()) {
    std::map<std::string, Eigen::Isometry3d> frames = in.scene.frames;
    const Eigen::Isometry3d moved =
        robot.basePose() * in.scene.basePose.value_or(Eigen::Isometry3d::Identity()).inverse();
    for (const RobotLink& l : links) {
      if (const auto it = frames.find(l.name); it != frames.end()) it->second = moved * it->second;
    }
    return frames;
  }
  std::map<std::string, Eigen::Isometry3d> frames{{"world", Eigen::Isometry3d::Identity()}};
  if (const auto& joint = in.srdf.virtualJoint()) {
    frames[joint->parentFrame] = Eigen::Isometry3d::Identity();
  }
  std::vector<bool> fixed(links.size(), true);
  std::vector<Eigen::Isometry3d> poses(links.size(), robot.basePose());
  for (std::size_t i = 0; i < links.size(); ++i) {
    const RobotLink& l = links[i];
    if (l.parent >= 0) {
      const auto p = static_cast<std::size_t>(l.parent);
      fixed[i] = fixed[p] && l.jointType == JointType::kFixed;
      poses[i] = poses[p] * l.jointOrigin;
    }
    if (fixed[i]) frames[l.name] = poses[i];
  }
  return frames;
}

template <class Map>
std::vector<std::string> keysOf(const Map& m) {
  std::vector<std::string> out;
  for (const auto& [k, v] : m) out.push_back(k);
  return out;
}

std::string didYouMean(const std::string& name, const std::vector<std::string>& known) {
  const auto near = nearestName(name, known, typoDistance(name));
  return near ? "; did you mean '" + *near + "'?" : "";
}

/// The pose in the root frame of the frame a constraint names; throws naming it.
template <class Constraint>
Eigen::Isometry3d constraintFrame(const Constraint& c, const MotionPlanRequest& request,
                                  const std::map<std::string, Eigen::Isometry3d>& frames,
                                  const RobotModel& robot) {
  std::vector<std::string> links;
  for (const RobotLink& l : robot.links()) links.push_back(l.name);
  if (std::find(links.begin(), links.end(), c.goal.link) == links.end()) {
    throw Error(request.source + ":" + std::to_string(c.line) + ": " + c.key +
                ".link_name: unknown link '" + c.goal.link + "' of robot '" + robot.name() + "'" +
                didYouMean(c.goal.link, links));
  }
  const auto it = frames.find(c.frame);
  if (it != frames.end()) return it->second;
  std::string known;
  for (const auto& [name, pose] : frames) known += (known.empty() ? "" : ", ") + name;
  throw Error(request.source + ":" + std::to_string(c.line) + ": " + c.key +
              ".header.frame_id: unknown frame '" + c.frame +
              "': not a frame fixed to the robot's root" + didYouMean(c.frame, keysOf(frames)) +
              " (known: " + known + ")");
}

/// The pose goal of goal_constraints[0]'s position and orientation constraints, their regions
/// and orientations posed in the root frame.
std::unique_ptr<Goal> requestPoseGoal(const MotionPlanRequest& request, const MoveItInputs& in,
                                      const RobotModel& robot) {
  const auto frames = constraintFrames(in, robot);
  std::vector<PositionGoal> positions;
  for (const RequestPositionConstraint& c : request.positionGoal) {
    const Eigen::Isometry3d f = constraintFrame(c, request, frames, robot);
    PositionGoal g = c.goal;
    for (RegionShape& s : g.region) s.pose = f * s.pose;
    positions.push_back(std::move(g));
  }
  std::vector<OrientationGoal> orientations;
  for (const RequestOrientationConstraint& c : request.orientationGoal) {
    const Eigen::Isometry3d f = constraintFrame(c, request, frames, robot);
    OrientationGoal g = c.goal;
    g.orientation = Eigen::Quaterniond(f.linear()) * g.orientation;
    orientations.push_back(std::move(g));
  }
  try {
    return std::make_unique<PoseGoal>(robot, std::move(positions), std::move(orientations));
  } catch (const Error& e) {
    throw Error(request.source + ": goal_constraints[0]: " + e.what());
  }
}

/// The goal of MoveItProblemSpec::goalPose: a sphere and XYZ Euler tolerances in the root frame.
std::unique_ptr<Goal> targetPoseGoal(const MoveItPoseTarget& t, const RobotModel& robot) {
  std::vector<std::string> links;
  for (const RobotLink& l : robot.links()) links.push_back(l.name);
  if (std::find(links.begin(), links.end(), t.link) == links.end()) {
    throw Error("goal pose: unknown link '" + t.link + "' of robot '" + robot.name() + "'" +
                didYouMean(t.link, links));
  }
  PositionGoal p;
  p.link = t.link;
  RegionShape sphere;
  sphere.type = RegionShape::Type::kSphere;
  sphere.size = {t.positionTolerance, 0, 0};
  sphere.pose.translation() = t.position;
  p.region = {sphere};
  OrientationGoal o;
  o.link = t.link;
  o.orientation = t.orientation.normalized();
  o.tolerance.setConstant(t.orientationTolerance);
  try {
    return std::make_unique<PoseGoal>(robot, std::vector<PositionGoal>{p},
                                      std::vector<OrientationGoal>{o});
  } catch (const Error& e) {
    throw Error(std::string("goal pose: ") + e.what());
  }
}

std::unique_ptr<Goal> goalOf(const MoveItProblemSpec& spec, const MoveItInputs& in,
                             const std::string& group, const RobotModel& robot) {
  if (spec.goalPose) {
    if (spec.goal.given()) throw Error("a goal pose and `goal` both give the goal: give one");
    return targetPoseGoal(*spec.goalPose, robot);
  }
  if (spec.goal.given()) {
    return std::make_unique<GoalState>(chosenState(spec.goal, in, group, "goal"), 0.0);
  }
  if (!in.request) throw Error("no goal: give `goal` or a request");
  if (in.request->hasPoseGoal()) return requestPoseGoal(*in.request, in, robot);
  return requestGoal(*in.request, in);
}

AllowedCollisionMatrix allowedCollisions(const MoveItInputs& in, const RobotModel& robot) {
  AllowedCollisionMatrix acm = adjacentLinkPairs(robot);
  in.srdf.addDisabledCollisions(acm, robot);
  in.scene.addAllowedPairs(acm, robot);
  return acm;
}

/// OMPL's default range: 0.2 times the space's maximum extent (the joint-limit box's diagonal).
double defaultEta(const RobotModel& robot) { return 0.2 * (robot.upper() - robot.lower()).norm(); }

std::string displayName(const MoveItProblemSpec& spec) {
  if (!spec.name.empty()) return spec.name;
  if (!spec.request.empty()) return fs::path(spec.request).stem().string();
  return fs::path(spec.urdf).stem().string();
}

}  // namespace

std::unique_ptr<Environment> makeMoveItEnvironment(const MoveItProblemSpec& spec) {
  MoveItInputs in = readInputs(spec);
  const std::string group = groupOf(spec, in.request);
  const State start = startState(spec, in, group);
  const HeldJoints held = heldJoints(spec, in);
  std::vector<std::string> warnings = in.warnings;
  warnings.insert(warnings.end(), in.scene.warnings.begin(), in.scene.warnings.end());
  if (in.request) {
    warnings.insert(warnings.end(), in.request->warnings.begin(), in.request->warnings.end());
  }
  RobotModel robot = in.robot.withHeldPositions(held.held);
  if (const auto base = plannedBasePose(in)) robot = robot.withBasePose(*base);
  std::unique_ptr<Goal> goal = goalOf(spec, in, group, robot);
  if (const auto* pose = dynamic_cast<const PoseGoal*>(goal.get());
      pose && spec.poseGoalMode == PoseGoalMode::kNearestIk) {
    goal = std::make_unique<NearestIkGoal>(*pose, start, spec.nearestIkSolutions, 1);
  }
  AllowedCollisionMatrix acm = allowedCollisions(in, robot);
  const double eta = spec.eta.value_or(defaultEta(robot));
  const double resolution = spec.resolution.value_or(0.01);
  if (!(eta > 0) || !std::isfinite(eta)) throw Error("eta must be positive and finite");
  if (!(resolution > 0) || !std::isfinite(resolution)) {
    throw Error("resolution must be positive and finite");
  }
  RealVectorSpace space(robot.lower(), robot.upper());
  const int d = space.dimension();
  auto world = std::make_unique<RobotWorld>(std::move(robot), std::move(in.scene.scene),
                                            spec.padding, resolution, std::move(acm));
  TrajectorySettings trajectory;
  trajectory.planningFrame = in.srdf.virtualJointParentFrame();
  if (in.request) {
    trajectory.velocityScaling = in.request->maxVelocityScaling;
    trajectory.accelerationScaling = in.request->maxAccelerationScaling;
    trajectory.scalingSource = spec.request;
  }
  world->setTrajectorySettings(std::move(trajectory));
  auto env = std::make_unique<Environment>(Environment{
      displayName(spec),
      Problem{std::move(space), start, std::move(goal), std::make_unique<PathLengthObjective>(d)},
      eta, spec.collision, std::move(world)});
  env->ignoredJoints.assign(held.ignored.begin(), held.ignored.end());
  env->warnings = std::move(warnings);
  env->problem.validate();
  return env;
}

std::vector<MoveItProblemFiles> listProblemSet(const std::string& directory,
                                               std::size_t maxProblems) {
  if (!fs::is_directory(directory)) {
    throw Error("problem set '" + directory + "' is not a directory");
  }
  static const std::regex pattern("(scene|request)([0-9]+)\\.yaml");
  std::map<unsigned long long, MoveItProblemFiles> byId;  // by number: 9 before 10
  for (const fs::directory_entry& e : fs::directory_iterator(directory)) {
    std::smatch m;
    const std::string file = e.path().filename().string();
    if (!e.is_regular_file() || !std::regex_match(file, m, pattern)) continue;
    MoveItProblemFiles& p = byId[std::stoull(m[2].str())];
    p.id = m[2].str();
    (m[1].str() == "scene" ? p.scene : p.request) = e.path().string();
  }
  std::vector<MoveItProblemFiles> out;
  for (auto& [number, p] : byId) {
    const std::string& id = p.id;
    if (p.scene.empty() || p.request.empty()) {
      throw Error("problem set '" + directory + "': " +
                  (p.scene.empty() ? "request" + id + ".yaml has no scene" + id + ".yaml"
                                   : "scene" + id + ".yaml has no request" + id + ".yaml"));
    }
    out.push_back(std::move(p));
    if (maxProblems > 0 && out.size() == maxProblems) break;
  }
  if (out.empty()) {
    throw Error("problem set '" + directory + "' holds no sceneNNNN.yaml/requestNNNN.yaml pair");
  }
  return out;
}

MoveItPoseTarget makePoseTarget(std::string link, const std::array<double, 7>& pose,
                                std::optional<double> positionTolerance,
                                std::optional<double> orientationTolerance, const std::string& what,
                                const std::array<std::string, 2>& toleranceNames) {
  for (const double x : pose) {
    if (!std::isfinite(x)) throw Error(what + ": the pose's values must be finite");
  }
  MoveItPoseTarget t;
  t.link = std::move(link);
  t.position = Eigen::Vector3d(pose[0], pose[1], pose[2]);
  t.orientation = Eigen::Quaterniond(pose[6], pose[3], pose[4], pose[5]);
  if (!(t.orientation.norm() > 1e-9)) throw Error(what + ": the quaternion is zero");
  t.orientation.normalize();
  const auto tolerance = [](const std::optional<double>& given, double fallback,
                            const std::string& name) {
    if (!given) return fallback;
    if (!(*given > 0) || !std::isfinite(*given)) throw Error(name + " must be finite and > 0");
    return *given;
  };
  t.positionTolerance = tolerance(positionTolerance, t.positionTolerance, toleranceNames[0]);
  t.orientationTolerance =
      tolerance(orientationTolerance, t.orientationTolerance, toleranceNames[1]);
  return t;
}

}  // namespace lesplan
