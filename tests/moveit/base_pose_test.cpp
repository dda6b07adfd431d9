// The base pose of MoveIt's virtual joint (robot_state.multi_dof_joint_state): the same scene two
// ways (the base moved by T among the obstacles, and the base at the identity among the
// obstacles moved by T^-1) gives the same `spheres` and `bullet` answers on random states; a
// hand-checked box; a pose goal in 'world' reached with the base moved; the request's start state
// overriding the scene's.
#include <gtest/gtest.h>

#include <filesystem>
#include <iomanip>
#include <regex>
#include <sstream>

#include "lesplan/lesplan.h"
#include "lesplan/robot/moveit_environment.h"
#include "lesplan/robot/pose_goal.h"
#include "lesplan/robot/robot_world.h"
#include "test_util.h"

namespace lesplan {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;
using testing::writeFile;

const std::string kData = LESPLAN_MOVEIT_DATA;
const std::string kRobot = LESPLAN_ROBOT_DATA_DIR;

std::string number(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

/// A geometry_msgs/Transform (or Pose, with `position`/`orientation`) as a YAML flow map.
std::string transformYaml(const Eigen::Isometry3d& t, bool asPose = false) {
  const Eigen::Quaterniond q(t.linear());
  const Eigen::Vector3d p = t.translation();
  return std::string("{") + (asPose ? "position" : "translation") + ": [" + number(p.x()) + ", " +
         number(p.y()) + ", " + number(p.z()) + "], " + (asPose ? "orientation" : "rotation") +
         ": [" + number(q.x()) + ", " + number(q.y()) + ", " + number(q.z()) + ", " +
         number(q.w()) + "]}";
}

/// robot_state (or start_state) with the arm's joints and the virtual joint at `base`.
std::string stateYaml(const std::string& key, const std::optional<Eigen::Isometry3d>& base) {
  std::string s = key +
                  ":\n  joint_state:\n    name: [panda_joint1, panda_joint2, panda_joint3, "
                  "panda_joint4, panda_joint5, panda_joint6, panda_joint7]\n"
                  "    position: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]\n";
  if (base) {
    s += "  multi_dof_joint_state:\n    header: {frame_id: world}\n"
         "    joint_names: [virtual_joint]\n    transforms: [" +
         transformYaml(*base) + "]\n";
  }
  return s;
}

/// Boxes, spheres and (with `cylinders`) cylinders around the Panda's workspace, posed in `frame`.
std::string objectsYaml(const std::string& frame, bool cylinders = true) {
  std::string s = "world:\n  collision_objects:\n";
  const char* shapes[] = {"{type: box, dimensions: [0.3, 0.2, 0.4]}",
                          "{type: sphere, dimensions: [0.15]}",
                          "{type: cylinder, dimensions: [0.5, 0.08]}"};
  int k = 0;
  for (double x : {-0.5, 0.0, 0.5}) {
    for (double y : {-0.45, 0.45}) {
      for (double z : {0.2, 0.7}) {
        s += "    - {id: o" + std::to_string(k) + ", header: {frame_id: " + frame +
             "}, primitives: [" + shapes[k % (cylinders ? 3 : 2)] +
             "], primitive_poses: [{position: [" + number(x) + ", " + number(y) + ", " + number(z) +
             "], orientation: [0, 0, 0.2, 0.98]}]}\n";
        ++k;
      }
    }
  }
  return s;
}

class BasePose : public ::testing::Test {
 protected:
  BasePose() {
    const std::string srdf = testing::readTextFile(kData + "/panda.srdf");
    writeFile(srdf_, std::regex_replace(srdf, std::regex("type=\"fixed\""), "type=\"floating\""));
  }
  fs::path file(const std::string& name, const std::string& text) {
    const fs::path p = dir_.path() / name;
    writeFile(p, text);
    return p;
  }
  MoveItProblemSpec spec(const fs::path& scene, const fs::path& request) const {
    MoveItProblemSpec s;
    s.urdf = kRobot + "/panda.urdf";
    s.srdf = srdf_.string();
    s.group = "panda_arm";
    s.scene = scene.empty() ? "" : scene.string();
    s.request = request.empty() ? "" : request.string();
    s.start.values = {0, -0.785, 0, -2.356, 0, 1.571, 0.785};
    if (request.empty()) s.goal.values = {0.5, -0.785, 0, -2.356, 0, 1.571, 0.785};
    return s;
  }
  std::unique_ptr<Environment> scene(const std::string& name, const std::string& text) {
    return makeMoveItEnvironment(spec(file(name, text), {}));
  }
  TempDir dir_{"base_pose"};
  fs::path srdf_ = dir_.path() / "panda_floating.srdf";
};

/// T: a translation and a rotation about a tilted axis.
Eigen::Isometry3d someBase() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() << 0.25, -0.15, 0.1;
  t.linear() = Eigen::AngleAxisd(0.8, Eigen::Vector3d(0.2, 0.3, 1).normalized()).toRotationMatrix();
  return t;
}

// Bullet's narrowphase (GJK/EPA in single precision) may decide a state near contact either way
// when the same contact is computed in another frame: a state the two ways disagree on must be in
// collision for both with 1 mm of padding, and such states are rare. Its self-collision answers on
// the Panda's mesh hulls (panda_link5 against panda_link7 or the hand, touching over a range of
// states) depend on the frame the pair is posed in, by more than rounding, as do its answers for
// hulls against a cylinder (btCylinderShape through GJK, off by more than 1 mm): for Bullet the two
// ways compare the robot against boxes and spheres, every link pair allowed. The spheres kernel
// agrees exactly, cylinders and self-collision included.
TEST_F(BasePose, MovedBaseEqualsObstaclesMovedTheOtherWay) {
  const Eigen::Isometry3d t = someBase();
  for (const std::string backend : {"spheres", "bullet"}) {
    const bool bullet = backend == "bullet";
    std::string moved = stateYaml("robot_state", t) + objectsYaml("world", !bullet);
    // The obstacles in a frame at T^-1: the base stays at the identity.
    std::string still = stateYaml("robot_state", std::nullopt) +
                        "fixed_frame_transforms:\n  - {child_frame_id: shifted, header: "
                        "{frame_id: world}, transform: " +
                        transformYaml(t.inverse()) + "}\n" + objectsYaml("shifted", !bullet);
    if (bullet) {
      const std::string everyPair =
          "allowed_collision_matrix:\n  default_entry_names: [panda_link0, panda_link1, "
          "panda_link2, panda_link3, panda_link4, panda_link5, panda_link6, panda_link7, "
          "panda_hand, panda_leftfinger, panda_rightfinger]\n  default_entry_values: [true, true, "
          "true, true, true, true, true, true, true, true, true]\n";
      moved += everyPair;
      still += everyPair;
    }
    const auto a = scene("moved.yaml", moved);
    const auto b = scene("still.yaml", still);
    MoveItProblemSpec padded = spec(file("moved.yaml", moved), {});
    padded.padding = 1e-3;
    const auto aPadded = makeMoveItEnvironment(padded);
    padded.scene = file("still.yaml", still).string();
    const auto bPadded = makeMoveItEnvironment(padded);
    const RobotModel& robot = dynamic_cast<const RobotWorld&>(*a->geometry).robot();
    EXPECT_TRUE(robot.basePose().isApprox(t, 1e-12));
    auto ca = builtinRegistries().collision.create(backend, {}, *a);
    auto cb = builtinRegistries().collision.create(backend, {}, *b);
    auto pa = builtinRegistries().collision.create(backend, {}, *aPadded);
    auto pb = builtinRegistries().collision.create(backend, {}, *bPadded);
    Rng rng(7);
    State q(robot.dof());
    int valid = 0, disagreements = 0;
    const int n = 3000;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < robot.dof(); ++j) {
        q[j] = robot.lower()[j] + rng.uniform01() * (robot.upper()[j] - robot.lower()[j]);
      }
      const bool va = ca->isValid(q);
      valid += va;
      if (va == cb->isValid(q)) continue;
      ++disagreements;
      EXPECT_FALSE(pa->isValid(q)) << backend << ": state " << i << " is not near contact";
      EXPECT_FALSE(pb->isValid(q)) << backend << ": state " << i << " is not near contact";
    }
    EXPECT_LE(disagreements, backend == "spheres" ? 0 : n / 200) << backend;
    EXPECT_GT(valid, n / 20) << backend;  // both outcomes are common: the scene matters
    EXPECT_LT(valid, n - n / 20) << backend;
  }
}

// By hand: a box around the Panda's first links collides at the start; with the base moved 1 m
// along x the box is behind the robot, clear of every link, and a box at (1, 0, 0.3) collides.
TEST_F(BasePose, BoxClearOnceTheBaseMovesOneMetre) {
  Eigen::Isometry3d x1 = Eigen::Isometry3d::Identity();
  x1.translation().x() = 1.0;
  const std::string box =
      "world:\n  collision_objects:\n    - {id: b, header: {frame_id: world}, primitives: "
      "[{type: box, dimensions: [0.1, 0.1, 0.1]}], primitive_poses: [{position: [X, 0, 0.3]}]}\n";
  auto at = [&](const std::string& x) { return std::regex_replace(box, std::regex("X"), x); };
  const State start = (State(7) << 0, -0.785, 0, -2.356, 0, 1.571, 0.785).finished();
  const auto here = scene("here.yaml", stateYaml("robot_state", std::nullopt) + at("0"));
  const auto away = scene("away.yaml", stateYaml("robot_state", x1) + at("0"));
  const auto followed = scene("followed.yaml", stateYaml("robot_state", x1) + at("1"));
  for (const std::string backend : {"spheres", "bullet"}) {
    const Environment* envs[] = {here.get(), away.get(), followed.get()};
    const bool expected[] = {false, true, false};
    for (int k = 0; k < 3; ++k) {
      auto c = builtinRegistries().collision.create(backend, {}, *envs[k]);
      EXPECT_EQ(c->isValid(start), expected[k]) << backend << " case " << k;
    }
  }
}

/// A request for the Panda's panda_link8 at `target` (a 1 mm sphere and 1e-3 rad per axis) in
/// `frame`, with the start state's virtual joint at `base` when given.
std::string poseRequest(const Eigen::Isometry3d& target, const std::string& frame,
                        const std::optional<Eigen::Isometry3d>& base) {
  const Eigen::Quaterniond q(target.linear());
  const Eigen::Vector3d p = target.translation();
  return "group_name: panda_arm\n" + stateYaml("start_state", base) +
         "goal_constraints:\n  - position_constraints:\n      - header: {frame_id: " + frame +
         "}\n        link_name: panda_link8\n        constraint_region:\n"
         "          primitives: [{type: sphere, dimensions: [0.001]}]\n"
         "          primitive_poses: [{position: [" +
         number(p.x()) + ", " + number(p.y()) + ", " + number(p.z()) +
         "]}]\n    orientation_constraints:\n      - header: {frame_id: " + frame +
         "}\n        link_name: panda_link8\n        orientation: [" + number(q.x()) + ", " +
         number(q.y()) + ", " + number(q.z()) + ", " + number(q.w()) +
         "]\n        absolute_x_axis_tolerance: 0.001\n        absolute_y_axis_tolerance: 0.001\n"
         "        absolute_z_axis_tolerance: 0.001\n";
}

void expectReached(const Environment& env, const Eigen::Isometry3d& target, const std::string& w) {
  const RobotModel& robot = dynamic_cast<const RobotWorld&>(*env.geometry).robot();
  const auto* goal = dynamic_cast<const PoseGoal*>(env.problem.goal.get());
  ASSERT_NE(goal, nullptr) << w;
  const State q = goal->representative();
  ASSERT_TRUE(goal->satisfies(q)) << w;
  const Eigen::Isometry3d reached = robot.linkPose(q, "panda_link8");
  EXPECT_LT((reached.translation() - target.translation()).norm(), 1.01e-3) << w;
  EXPECT_LT(Eigen::AngleAxisd(reached.linear().transpose() * target.linear()).angle(), 2e-3) << w;
}

// A pose goal in 'world' with the base moved (by the request's start state): the IK solution's
// world-frame pose is the target; the target reached by the base at the identity is another.
// A goal in the root link's frame moves with the base, whichever file gives it.
TEST_F(BasePose, PoseGoalInWorldIsReachedWithTheBaseMoved) {
  const Eigen::Isometry3d t = someBase();
  const RobotModel arm = RobotModel::fromUrdfFile(
      kRobot + "/panda.urdf", {"panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4",
                               "panda_joint5", "panda_joint6", "panda_joint7"});
  const State q0 = (State(7) << 0.3, 0.2, -0.1, -1.9, 0.1, 2.0, 0.5).finished();
  const Eigen::Isometry3d inRoot = arm.linkPose(q0, "panda_link8");
  const Eigen::Isometry3d inWorld = t * inRoot;
  MoveItProblemSpec s = spec({}, file("world.yaml", poseRequest(inWorld, "world", t)));
  s.goal = {};
  const auto env = makeMoveItEnvironment(s);
  expectReached(*env, inWorld, "world frame, base from the request");
  const State q = env->problem.goal->representative();
  EXPECT_GT((arm.linkPose(q, "panda_link8").translation() - inWorld.translation()).norm(), 0.1);

  // The root link's frame: the scene's base pose, and the request's overriding it.
  const fs::path sceneFile = file("scene.yaml", stateYaml("robot_state", t));
  MoveItProblemSpec r =
      spec(sceneFile, file("root.yaml", poseRequest(inRoot, "panda_link0", std::nullopt)));
  r.goal = {};
  expectReached(*makeMoveItEnvironment(r), inWorld, "root frame, base from the scene");
  Eigen::Isometry3d other = Eigen::Isometry3d::Identity();
  other.translation() << -0.4, 0.3, 0.0;
  MoveItProblemSpec o =
      spec(sceneFile, file("override.yaml", poseRequest(inRoot, "panda_link0", other)));
  o.goal = {};
  const auto overridden = makeMoveItEnvironment(o);
  expectReached(*overridden, other * inRoot, "root frame, base from the request");
  EXPECT_TRUE(dynamic_cast<const RobotWorld&>(*overridden->geometry)
                  .robot()
                  .basePose()
                  .isApprox(other, 1e-12));
}

// The planned base pose: the request's start state over the scene's robot state, and the
// trajectory's frame the virtual joint's parent frame.
TEST_F(BasePose, RequestStartStateOverridesTheScene) {
  const Eigen::Isometry3d t = someBase();
  Eigen::Isometry3d u = Eigen::Isometry3d::Identity();
  u.translation() << 0, 2, 0;
  const fs::path sceneFile = file("s.yaml", stateYaml("robot_state", t));
  const std::string goal =
      "goal_constraints:\n  - joint_constraints:\n"
      "      - {joint_name: panda_joint1, position: 0.5}\n"
      "      - {joint_name: panda_joint2, position: -0.785}\n"
      "      - {joint_name: panda_joint3, position: 0}\n"
      "      - {joint_name: panda_joint4, position: -2.356}\n"
      "      - {joint_name: panda_joint5, position: 0}\n"
      "      - {joint_name: panda_joint6, position: 1.571}\n"
      "      - {joint_name: panda_joint7, position: 0.785}\n";
  auto base = [&](const std::optional<Eigen::Isometry3d>& start) {
    MoveItProblemSpec s =
        spec(sceneFile,
             file("r.yaml", "group_name: panda_arm\n" + stateYaml("start_state", start) + goal));
    s.goal = {};
    const auto env = makeMoveItEnvironment(s);
    const auto& world = dynamic_cast<const RobotWorld&>(*env->geometry);
    EXPECT_EQ(world.trajectorySettings().planningFrame, "world");
    return world.robot().basePose();
  };
  EXPECT_TRUE(base(std::nullopt).isApprox(t, 1e-12));
  EXPECT_TRUE(base(u).isApprox(u, 1e-12));
}

}  // namespace
}  // namespace lesplan
