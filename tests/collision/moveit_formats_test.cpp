// The MoveIt formats: SRDF groups, states and collision exemptions of the Panda; planning scenes
// and motion-plan requests as MotionBenchMaker writes them (tests/data/moveit); their errors; the
// agreement of MoveIt and lesplan scene files; and the cone primitive in the Bullet backend.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <regex>
#include <sstream>

#include "lesplan/collision/bullet_collision_checker.h"
#include "lesplan/robot/motion_plan_request.h"
#include "lesplan/robot/moveit_scene.h"
#include "lesplan/robot/register_robot_environments.h"
#include "lesplan/robot/robot_world.h"
#include "lesplan/robot/srdf.h"
#include "test_util.h"

namespace lesplan {
namespace {

using testing::errorOf;

constexpr double kTol = 1e-12;
const double kS = std::sqrt(0.5);  // cos(pi/4) = sin(pi/4)

std::string dataFile(const std::string& name) {
  return std::string(LESPLAN_MOVEIT_TEST_DATA_DIR) + "/" + name;
}

const std::vector<std::string> kArm = {"panda_joint1", "panda_joint2", "panda_joint3",
                                       "panda_joint4", "panda_joint5", "panda_joint6",
                                       "panda_joint7"};

const RobotModel& panda() {
  static const RobotModel robot =
      RobotModel::fromUrdfFile(robotDataDirectory() + "/panda.urdf", kArm);
  return robot;
}

Eigen::Isometry3d pose(const Eigen::Vector3d& t, const Eigen::Quaterniond& q) {
  Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
  p.translation() = t;
  p.linear() = q.toRotationMatrix();
  return p;
}

/// Quaternion (w, x, y, z) of the URDF rpy rotation Rz(yaw) Ry(pitch) Rx(roll), written out.
Eigen::Quaterniond fromRpy(double r, double p, double y) {
  const double cr = std::cos(r / 2), sr = std::sin(r / 2);
  const double cp = std::cos(p / 2), sp = std::sin(p / 2);
  const double cy = std::cos(y / 2), sy = std::sin(y / 2);
  return {cr * cp * cy + sr * sp * sy, sr * cp * cy - cr * sp * sy, cr * sp * cy + sr * cp * sy,
          cr * cp * sy - sr * sp * cy};
}

void expectPose(const Eigen::Isometry3d& actual, const Eigen::Isometry3d& expected,
                const std::string& what) {
  EXPECT_LT((actual.translation() - expected.translation()).norm(), kTol) << what;
  EXPECT_LT((actual.linear() - expected.linear()).norm(), 1e-12) << what;
}

const Obstacle& obstacle(const Scene& s, const std::string& name) {
  for (const Obstacle& o : s.obstacles) {
    if (o.name == name) return o;
  }
  throw Error("no obstacle " + name);
}

// ---------------------------------------------------------------- SRDF

TEST(Srdf, ReadsGroupsStatesAndDisabledCollisions) {
  const Srdf srdf = Srdf::fromFile(dataFile("panda.srdf"));
  EXPECT_EQ(srdf.robotName(), "panda");
  ASSERT_EQ(srdf.groups().size(), 4u);
  const Srdf::Group& arm = srdf.group("panda_arm");
  ASSERT_EQ(arm.chains.size(), 1u);
  EXPECT_EQ(arm.chains[0].first, "panda_link0");
  EXPECT_EQ(arm.chains[0].second, "panda_link8");
  EXPECT_EQ(srdf.group("hand").links.size(), 3u);
  EXPECT_EQ(srdf.group("hand").joints, std::vector<std::string>{"panda_finger_joint1"});
  EXPECT_EQ(srdf.group("panda_arm_hand").subgroups,
            (std::vector<std::string>{"panda_arm", "hand"}));
  EXPECT_EQ(srdf.groupStates().size(), 3u);
  ASSERT_EQ(srdf.disabledCollisions().size(), 7u);
  EXPECT_EQ(srdf.disabledCollisions()[2].link1, "panda_link0");
  EXPECT_EQ(srdf.disabledCollisions()[2].link2, "panda_link3");
  EXPECT_EQ(srdf.disabledCollisions()[2].reason, "Never");
  EXPECT_TRUE(srdf.validate(panda()).empty());
}

TEST(Srdf, GroupJointsInTreeOrder) {
  const Srdf srdf = Srdf::fromFile(dataFile("panda.srdf"));
  EXPECT_EQ(srdf.groupJoints("panda_arm", panda()), kArm);
  EXPECT_EQ(srdf.groupJoints("panda_arm_hand", panda()), kArm);  // the fingers are fixed
  EXPECT_TRUE(srdf.groupJoints("hand", panda()).empty());
  // Listed as joint7, link5 (its parent joint5), joint6: reported in tree order.
  EXPECT_EQ(srdf.groupJoints("wrist", panda()),
            (std::vector<std::string>{"panda_joint5", "panda_joint6", "panda_joint7"}));
  EXPECT_NE(errorOf([&] { (void)srdf.groupJoints("legs", panda()); }).find("unknown group 'legs'"),
            std::string::npos);
}

TEST(Srdf, NamedStates) {
  const Srdf srdf = Srdf::fromFile(dataFile("panda.srdf"));
  const std::map<std::string, double> ready = srdf.namedState("ready", "panda_arm", panda());
  ASSERT_EQ(ready.size(), 7u);
  EXPECT_DOUBLE_EQ(ready.at("panda_joint2"), -0.785);
  EXPECT_DOUBLE_EQ(ready.at("panda_joint4"), -2.356);
  EXPECT_DOUBLE_EQ(ready.at("panda_joint7"), 0.785);
  EXPECT_EQ(srdf.namedState("ready", "wrist", panda()).size(), 2u);
  EXPECT_EQ(srdf.namedState("extended", "", panda()).at("panda_joint4"), -0.1);
  EXPECT_NE(errorOf([&] { (void)srdf.namedState("ready", "", panda()); }).find("several groups"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              (void)srdf.namedState("sleep", "", panda());
            }).find("unknown group_state 'sleep'"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              (void)srdf.namedState("extended", "hand", panda());
            }).find("not a state of group 'hand'"),
            std::string::npos);
}

TEST(Srdf, DisabledCollisionsWithLowerCasedReasons) {
  const Srdf srdf = Srdf::fromFile(dataFile("panda.srdf"));
  AllowedCollisionMatrix acm(panda().numLinks());
  srdf.addDisabledCollisions(acm, panda());
  const auto link = [](const char* n) { return panda().linkIndex(n); };
  EXPECT_TRUE(acm.allowed(link("panda_link0"), link("panda_link3")));
  EXPECT_TRUE(acm.allowed(link("panda_rightfinger"), link("panda_hand")));
  EXPECT_FALSE(acm.allowed(link("panda_link0"), link("panda_link4")));
  std::map<std::string, std::string> reasons;
  for (const auto& [pair, reason] : acm.entries()) {
    reasons[panda().links()[static_cast<std::size_t>(pair.first)].name + "-" +
            panda().links()[static_cast<std::size_t>(pair.second)].name] = reason;
  }
  EXPECT_EQ(reasons.at("panda_link0-panda_link1"), "adjacent");
  EXPECT_EQ(reasons.at("panda_link0-panda_link3"), "never");
  EXPECT_EQ(reasons.at("panda_hand-panda_rightfinger"), "default");
  EXPECT_EQ(reasons.at("panda_leftfinger-panda_rightfinger"), "user");
  EXPECT_EQ(reasons.at("panda_link6-panda_link8"), "srdf");
}

// MoveIt's Setup Assistant writes passive joints inside groups (moveit_resources' panda.srdf);
// they are never planned for, and a group holding one still loads.
TEST(Srdf, PassiveJointInsideAGroupIsSkipped) {
  const Srdf srdf = Srdf::fromString(
      "<robot name=\"panda\"><group name=\"arm\"><chain base_link=\"panda_link0\" "
      "tip_link=\"panda_link8\"/><passive_joint name=\"panda_joint7\"/></group></robot>",
      "passive.srdf");
  EXPECT_EQ(srdf.groupJoints("arm", panda()), kArm);
  EXPECT_TRUE(srdf.validate(panda()).empty());
  EXPECT_NE(errorOf([] {
              (void)Srdf::fromString(
                  "<robot name=\"p\"><group name=\"a\"><elbow name=\"x\"/></group></robot>",
                  "bad.srdf");
            }).find("unknown group member"),
            std::string::npos);
}

TEST(Srdf, Errors) {
  const auto srdf = [](const std::string& body) {
    return Srdf::fromString("<robot name=\"panda\">" + body + "</robot>", "bad.srdf");
  };
  const std::string unknownJoint = errorOf(
      [&] { (void)srdf("<group name=\"a\"><joint name=\"elbow\"/></group>").validate(panda()); });
  EXPECT_NE(unknownJoint.find("bad.srdf: group 'a' names joints 'elbow' that robot 'panda' does "
                              "not have"),
            std::string::npos)
      << unknownJoint;
  const std::string chainLink = errorOf([&] {
    (void)srdf("<group name=\"a\"><chain base_link=\"panda_link0\" tip_link=\"tool\"/></group>")
        .validate(panda());
  });
  EXPECT_NE(chainLink.find("links 'tool'"), std::string::npos) << chainLink;
  const std::string cycle = errorOf([&] {
    (void)srdf(
        "<group name=\"a\"><group name=\"b\"/></group><group name=\"b\"><group "
        "name=\"a\"/></group>")
        .groupJoints("a", panda());
  });
  EXPECT_NE(cycle.find("cycle: a -> b -> a"), std::string::npos) << cycle;
  const std::string backwards = errorOf([&] {
    (void)srdf(
        "<group name=\"a\"><chain base_link=\"panda_link8\" tip_link=\"panda_link0\"/>"
        "</group>")
        .groupJoints("a", panda());
  });
  EXPECT_NE(backwards.find("does not descend"), std::string::npos) << backwards;
  EXPECT_NE(errorOf([&] {
              (void)Srdf::fromString("<robot><group>", "x.srdf");
            }).find("x.srdf: malformed XML"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              (void)srdf(
                  "<group_state name=\"s\" group=\"a\"><joint name=\"j\" value=\"1 2\"/>"
                  "</group_state>");
            }).find("is not one finite number"),
            std::string::npos);
  EXPECT_NE(errorOf([] { (void)Srdf::fromFile("/nonexistent.srdf"); }).find("/nonexistent.srdf"),
            std::string::npos);
}

// An SRDF written for another robot: a group naming joints or links the URDF lacks is an error
// naming all of them; another <robot name> and disable_collisions of unknown links are warnings
// (MoveIt warns and goes on), and those pairs are not added.
// The first <virtual_joint>: name, type (any case), parent frame and child link; an unknown type
// is an error, a child_link other than the URDF's root a warning.
TEST(Srdf, VirtualJoint) {
  const Srdf shipped = Srdf::fromFile(dataFile("panda.srdf"));
  ASSERT_TRUE(shipped.virtualJoint());
  EXPECT_EQ(shipped.virtualJoint()->name, "virtual_joint");
  EXPECT_EQ(shipped.virtualJoint()->type, Srdf::VirtualJoint::Type::kFixed);
  EXPECT_EQ(shipped.virtualJoint()->parentFrame, "world");
  EXPECT_EQ(shipped.virtualJoint()->childLink, "panda_link0");
  EXPECT_EQ(shipped.virtualJointParentFrame(), "world");
  auto with = [](const std::string& joints) {
    return Srdf::fromString("<robot name=\"panda\">" + joints + "</robot>", "v.srdf");
  };
  const Srdf two = with(
      "<virtual_joint name=\"base\" type=\"Planar\" parent_frame=\"/odom\" "
      "child_link=\"panda_link0\"/><virtual_joint name=\"other\" type=\"floating\" "
      "parent_frame=\"world\" child_link=\"panda_link0\"/>");
  EXPECT_EQ(two.virtualJoint()->name, "base");
  EXPECT_EQ(two.virtualJoint()->type, Srdf::VirtualJoint::Type::kPlanar);
  EXPECT_EQ(two.virtualJoint()->parentFrame, "odom");
  EXPECT_TRUE(two.validate(panda()).empty());
  EXPECT_FALSE(with("").virtualJoint());
  EXPECT_EQ(errorOf([&] {
              (void)with(
                  "<virtual_joint name=\"v\" type=\"revolute\" parent_frame=\"world\" "
                  "child_link=\"panda_link0\"/>");
            }),
            "v.srdf: <virtual_joint> at line 1: virtual joint 'v' has type 'revolute' (known: "
            "fixed, floating, planar)");
  const std::vector<std::string> w =
      with(
          "<virtual_joint name=\"v\" type=\"floating\" parent_frame=\"world\" "
          "child_link=\"panda_link3\"/>")
          .validate(panda());
  ASSERT_EQ(w.size(), 1u);
  EXPECT_EQ(w[0],
            "v.srdf: virtual joint 'v': child_link 'panda_link3' is not the root link "
            "'panda_link0' of robot 'panda'; it cannot place the robot");
}

TEST(Srdf, AnotherRobotsSrdf) {
  const Srdf other = Srdf::fromString(
      "<robot name=\"ur5\"><group name=\"arm\"><joint name=\"panda_joint1\"/></group>"
      "<disable_collisions link1=\"panda_link0\" link2=\"base_link\" reason=\"Adjacent\"/>"
      "<disable_collisions link1=\"wrist_1_link\" link2=\"panda_link1\"/>"
      "<disable_collisions link1=\"panda_link0\" link2=\"panda_link2\"/></robot>",
      "ur5.srdf");
  const std::vector<std::string> warnings = other.validate(panda());
  ASSERT_EQ(warnings.size(), 2u);
  EXPECT_EQ(warnings[0], "ur5.srdf: written for robot 'ur5', the URDF is of 'panda'");
  EXPECT_EQ(warnings[1],
            "ur5.srdf: disable_collisions: ignored the pairs naming links robot 'panda' does not "
            "have: 'base_link', 'wrist_1_link'");
  AllowedCollisionMatrix acm(panda().numLinks());
  other.addDisabledCollisions(acm, panda());
  EXPECT_EQ(acm.entries().size(), 1u);
  EXPECT_TRUE(acm.allowed(panda().linkIndex("panda_link0"), panda().linkIndex("panda_link2")));

  const std::string groups = errorOf([] {
    (void)Srdf::fromString(
        "<robot name=\"ur5\"><group name=\"manipulator\"><chain base_link=\"base_link\" "
        "tip_link=\"tool0\"/><joint name=\"shoulder_pan_joint\"/><joint name=\"elbow_joint\"/>"
        "</group></robot>",
        "ur5.srdf")
        .validate(panda());
  });
  EXPECT_EQ(groups,
            "ur5.srdf: group 'manipulator' names joints 'shoulder_pan_joint', 'elbow_joint' and "
            "links 'base_link', 'tool0' that robot 'panda' does not have");
}

// ---------------------------------------------------------------- planning scenes

TEST(MoveItScene, MotionBenchMakerFormReadAsWritten) {
  const MoveItScene s = MoveItScene::fromYamlFile(dataFile("scene0001.yaml"), panda());
  EXPECT_EQ(s.robotModelName, "panda");
  ASSERT_EQ(s.scene.obstacles.size(), 4u);
  EXPECT_EQ(s.scene.obstacles[0].name, "shelf/0");
  EXPECT_EQ(s.scene.obstacles[1].name, "shelf/1");
  EXPECT_EQ(s.scene.obstacles[2].name, "pillar");
  EXPECT_EQ(s.scene.obstacles[3].name, "ball");

  // shelf: object pose (0.8, 0, 0.5) with qz90 = (x y z w) (0, 0, s, s).
  const Eigen::Quaterniond qz90(kS, 0, 0, kS);  // Eigen: (w, x, y, z)
  const CollisionPrimitive& bottom = s.scene.obstacles[0].shape;
  EXPECT_EQ(bottom.type, CollisionPrimitive::Type::kBox);
  EXPECT_EQ(bottom.size, Eigen::Vector3d(1.2, 0.4, 0.04));
  expectPose(bottom.origin, pose({0.8, 0, 0.2}, qz90), "shelf/0");
  // shelf/1: primitive pose (0, 0.1, 0.3) with qx90 = (s, 0, 0, s). Rz90 (0, 0.1, 0.3) =
  // (-0.1, 0, 0.3); qz90 * qx90 by hand: w = s*s - 0 = 0.5, v = s (s,0,0) + s (0,0,s) +
  // (0,0,s) x (s,0,0) = (0.5, 0.5, 0.5).
  const CollisionPrimitive& top = s.scene.obstacles[1].shape;
  expectPose(top.origin, pose({0.7, 0, 0.8}, Eigen::Quaterniond(0.5, 0.5, 0.5, 0.5)), "shelf/1");

  const CollisionPrimitive& pillar = s.scene.obstacles[2].shape;
  EXPECT_EQ(pillar.type, CollisionPrimitive::Type::kCylinder);
  EXPECT_EQ(pillar.size, Eigen::Vector3d(0.05, 0.6, 0));  // [height, radius] -> (radius, length)
  expectPose(pillar.origin, pose({0.4, -0.4, 0.3}, Eigen::Quaterniond(kS, kS, 0, 0)), "pillar");

  const CollisionPrimitive& ball = s.scene.obstacles[3].shape;
  EXPECT_EQ(ball.type, CollisionPrimitive::Type::kSphere);
  EXPECT_EQ(ball.size.x(), 0.05);
  expectPose(ball.origin, pose({0.5, 0.3, 0.8}, Eigen::Quaterniond::Identity()), "ball (w: 2)");

  ASSERT_EQ(s.jointPositions.size(), 9u);
  EXPECT_EQ(s.jointPositions.at("panda_joint1"), 0.1);
  EXPECT_EQ(s.jointPositions.at("panda_joint4"), -2.356);
  EXPECT_EQ(s.jointPositions.at("panda_finger_joint2"), 0.035);

  using P = std::pair<std::string, std::string>;
  EXPECT_EQ(s.allowedPairs, (std::vector<P>{{"panda_hand", "panda_leftfinger"},
                                            {"panda_hand", "panda_rightfinger"},
                                            {"panda_leftfinger", "panda_rightfinger"}}));
  AllowedCollisionMatrix acm(panda().numLinks());
  s.addAllowedPairs(acm, panda());
  EXPECT_EQ(acm.entries().size(), 3u);
  EXPECT_TRUE(acm.allowed(panda().linkIndex("panda_rightfinger"), panda().linkIndex("panda_hand")));
  EXPECT_FALSE(acm.allowed(panda().linkIndex("panda_link0"), panda().linkIndex("panda_hand")));
}

TEST(MoveItScene, CompactFormFramesConeMeshAppendAndRemove) {
  const MoveItScene s = MoveItScene::fromYamlFile(dataFile("scene0002.yaml"), panda());
  ASSERT_EQ(s.scene.obstacles.size(), 4u);  // scratch was removed
  EXPECT_EQ(s.scene.obstacles[0].name, "table_top/0");
  EXPECT_EQ(s.scene.obstacles[1].name, "table_top/1");
  EXPECT_EQ(s.scene.obstacles[2].name, "cone");
  EXPECT_EQ(s.scene.obstacles[3].name, "wedge");

  // Frame "table": (0.6, 0, 0.2), qz90, relative to world (= the root panda_link0).
  const Eigen::Quaterniond qz90(kS, 0, 0, kS);
  expectPose(obstacle(s.scene, "table_top/0").shape.origin, pose({0.6, 0, 0.2}, qz90), "table");
  const CollisionPrimitive& rod = obstacle(s.scene, "table_top/1").shape;  // APPENDed
  EXPECT_EQ(rod.type, CollisionPrimitive::Type::kCylinder);
  EXPECT_EQ(rod.size, Eigen::Vector3d(0.02, 0.3, 0));
  // Rz90 (0.3, 0.2, 0.17) = (-0.2, 0.3, 0.17).
  expectPose(rod.origin, pose({0.4, 0.3, 0.37}, qz90), "appended rod");

  const CollisionPrimitive& cone = obstacle(s.scene, "cone").shape;
  EXPECT_EQ(cone.type, CollisionPrimitive::Type::kCone);
  EXPECT_EQ(cone.size, Eigen::Vector3d(0.05, 0.2, 0));  // [height, radius] -> (radius, height)
  expectPose(cone.origin, pose({0.5, 0.2, 0.4}, Eigen::Quaterniond(0, 1, 0, 0)), "cone");

  // Mesh: table * pose (0, 0, 0.1) * mesh pose (0.05, 0, 0) = (0.6, 0.05, 0.3), qz90; the
  // repeated vertex and the unused one are dropped.
  const CollisionPrimitive& wedge = obstacle(s.scene, "wedge").shape;
  EXPECT_EQ(wedge.type, CollisionPrimitive::Type::kConvexMesh);
  expectPose(wedge.origin, pose({0.6, 0.05, 0.3}, qz90), "wedge");
  EXPECT_EQ(wedge.vertices,
            (std::vector<Eigen::Vector3d>{{0, 0, 0}, {0.1, 0, 0}, {0, 0.1, 0}, {0, 0, 0.1}}));

  EXPECT_EQ(s.jointPositions,
            (std::map<std::string, double>{{"panda_joint1", 0.5}, {"panda_joint2", -0.5}}));
  EXPECT_EQ(s.allowedPairs,
            (std::vector<std::pair<std::string, std::string>>{{"panda_link6", "panda_link8"}}));
}

/// A scene with one collision object `object` (YAML flow map text) in world.
std::string withObject(const std::string& object) {
  return "world:\n  collision_objects:\n    - " + object + "\n";
}

std::string sceneError(const std::string& text) {
  return errorOf([&] { (void)MoveItScene::fromYamlString(text, panda(), "s.yaml"); });
}

TEST(MoveItScene, Errors) {
  const std::string box = "primitives: [{type: box, dimensions: [1, 1, 1]}], ";
  const std::string zeroQ = sceneError(withObject(
      "{id: a, " + box + "primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 0]}]}"));
  EXPECT_NE(zeroQ.find("s.yaml:3: world.collision_objects[0].primitive_poses[0].orientation"),
            std::string::npos)
      << zeroQ;
  EXPECT_NE(zeroQ.find("zero"), std::string::npos) << zeroQ;

  const std::string frame = sceneError(withObject("{id: a, header: {frame_id: kitchen}, " + box +
                                                  "primitive_poses: [{position: [0, 0, 0]}]}"));
  EXPECT_NE(frame.find("unknown frame 'kitchen'"), std::string::npos) << frame;
  const std::string moving =
      sceneError(withObject("{id: a, header: {frame_id: panda_hand}, " + box +
                            "primitive_poses: [{position: [0, 0, 0]}]}"));
  EXPECT_NE(moving.find("'panda_hand' is a link that moves with joint 'panda_joint1'"),
            std::string::npos)
      << moving;
  // panda_link0's rigidly attached links are frames too: none in lesplan's Panda but the root.
  EXPECT_TRUE(sceneError(withObject("{id: a, header: {frame_id: panda_link0}, " + box +
                                    "primitive_poses: [{position: [0, 0, 0]}]}"))
                  .empty());

  const std::string move = sceneError(withObject("{id: a, operation: 3}"));
  EXPECT_NE(move.find("MOVE (3) is not supported"), std::string::npos) << move;
  EXPECT_NE(sceneError(withObject("{id: a, operation: move}")).find("not supported"),
            std::string::npos);
  EXPECT_NE(sceneError(withObject("{id: ghost, operation: 1}"))
                .find("REMOVE of unknown collision object 'ghost'"),
            std::string::npos);
  EXPECT_NE(sceneError(withObject("{id: a, " + box + "primitive_poses: []}")).find("one per shape"),
            std::string::npos);
  EXPECT_NE(sceneError(withObject("{id: a, primitives: [{type: 5, dimensions: [1]}], "
                                  "primitive_poses: [{}]}"))
                .find("PRISM"),
            std::string::npos);
  EXPECT_NE(sceneError(withObject("{id: a, primitives: [{type: cylinder, dimensions: [1]}], "
                                  "primitive_poses: [{}]}"))
                .find("[height, radius]"),
            std::string::npos);
  const std::string flat = sceneError(
      withObject("{id: a, meshes: [{vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], triangles: "
                 "[{vertex_indices: [0, 1, 2]}]}], mesh_poses: [{}]}"));
  EXPECT_NE(flat.find("at least 4 distinct vertices"), std::string::npos) << flat;
  EXPECT_NE(sceneError(withObject("{id: a, meshes: [{vertices: [[0, 0, 0]], triangles: []}], "
                                  "mesh_poses: [{}]}"))
                .find("at least one triangle"),
            std::string::npos);
  EXPECT_NE(sceneError("allowed_collision_matrix: {entry_names: [panda_link0, panda_link1], "
                       "entry_values: [[false, true], [true]]}")
                .find("square"),
            std::string::npos);
  EXPECT_NE(sceneError("allowed_collision_matrix: {entry_names: [panda_link0, table], "
                       "entry_values: [[false, true], [true, false]]}")
                .find("'table' is not a link of robot 'panda'"),
            std::string::npos);
  EXPECT_NE(sceneError("robot_state: {joint_state: {name: [a, b], position: [1]}}")
                .find("1 positions for 2 joint names"),
            std::string::npos);
  EXPECT_NE(sceneError(withObject("{id: a, primitve_poses: []}")).find("unknown key"),
            std::string::npos);
}

// Every key at every level is a field of its message: a misspelt or repeated one is an error
// naming the file, the line and the key, with the nearest field.
TEST(MoveItScene, UnknownAndRepeatedKeysAreErrors) {
  EXPECT_EQ(sceneError("name: a\nwrold:\n  collision_objects: []\n").substr(0, 76),
            "s.yaml:2: unknown key 'wrold' in planning scene; did you mean 'world'? (know");
  const std::string twice = sceneError(withObject("{id: a}") + "world: {}\n");
  EXPECT_NE(twice.find("s.yaml:4: duplicate key 'world' (first on line 1)"), std::string::npos)
      << twice;
  const std::string nested = sceneError("robot_state:\n  joint_sate: {name: [a], position: [1]}\n");
  EXPECT_NE(nested.find("s.yaml:2: robot_state: unknown key 'joint_sate' in robot state; did you "
                        "mean 'joint_state'?"),
            std::string::npos)
      << nested;
  EXPECT_NE(sceneError("object_colors: [{id: a, colour: {r: 1}}]\n").find("unknown key 'colour'"),
            std::string::npos);
  EXPECT_NE(sceneError("object_colors: [{id: a, color: {r: red}}]\n")
                .find("object_colors[0].color.r: expected a number, got 'red'"),
            std::string::npos);
  EXPECT_NE(sceneError("link_padding: [{link_name: panda_link1, pading: 0.1}]\n")
                .find("did you mean 'padding'?"),
            std::string::npos);
  EXPECT_NE(sceneError("world: {octomap: {octomap: {dat: []}}}\n").find("unknown key 'dat'"),
            std::string::npos);
  EXPECT_NE(sceneError(withObject("{id: a, type: {key: '', dbb: ''}}")).find("unknown key 'dbb'"),
            std::string::npos);
  EXPECT_NE(sceneError("robot_state: {joint_state: {header: {stamp: {secs: 0, nsec: 0}}}}\n")
                .find("unknown key 'nsec' in time stamp"),
            std::string::npos);
  EXPECT_NE(sceneError("robot_state: {joint_state: {name: [a], position: [1], velocity: [fast]}}\n")
                .find("velocity[0]: expected a number"),
            std::string::npos);
}

Srdf::VirtualJoint virtualJoint(Srdf::VirtualJoint::Type type) {
  return {"virtual_joint", type, "world", "panda_link0"};
}

MoveItScene sceneWith(const std::string& text, Srdf::VirtualJoint::Type type) {
  return MoveItScene::fromYamlString(text, panda(), "s.yaml", virtualJoint(type));
}

std::string sceneErrorWith(const std::string& text, Srdf::VirtualJoint::Type type) {
  return errorOf([&] { (void)sceneWith(text, type); });
}

/// A robot_state whose multi_dof_joint_state gives `transform` to `joints` (a YAML list), with
/// `header` (a YAML map; empty: none).
std::string multiDof(const std::string& joints, const std::string& transforms,
                     const std::string& header = "") {
  return "robot_state:\n  multi_dof_joint_state:\n" +
         (header.empty() ? "" : "    header: " + header + "\n") + "    joint_names: " + joints +
         "\n    transforms: " + transforms + "\n";
}

using VJ = Srdf::VirtualJoint::Type;

// A floating virtual joint's transform is the base pose: the root link (and links fixed to it)
// are posed by it, obstacles in 'world' stay; an obstacle in the root link's frame moves with it.
TEST(MoveItScene, FloatingVirtualJointPosesTheBase) {
  const std::string t =
      "[{translation: {x: 1, y: 2, z: 0.5}, rotation: {x: 0, y: 0, z: " + std::to_string(kS) +
      ", w: " + std::to_string(kS) + "}}]";
  const std::string objects =
      "world:\n  collision_objects:\n"
      "    - {id: w, header: {frame_id: world}, primitives: [{type: sphere, dimensions: [0.1]}],"
      " primitive_poses: [{position: [0.5, 0, 0]}]}\n"
      "    - {id: r, header: {frame_id: panda_link0}, primitives: [{type: sphere, dimensions: "
      "[0.1]}], primitive_poses: [{position: [0.5, 0, 0]}]}\n";
  const MoveItScene s =
      sceneWith(multiDof("[virtual_joint]", t, "{frame_id: world}") + objects, VJ::kFloating);
  ASSERT_TRUE(s.basePose);
  const Eigen::Isometry3d base =
      pose({1, 2, 0.5}, Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())));
  EXPECT_LT((s.basePose->matrix() - base.matrix()).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_LT((obstacle(s.scene, "w").shape.origin.translation() - Eigen::Vector3d(0.5, 0, 0)).norm(),
            kTol);
  // (0.5, 0, 0) in the root frame, rotated a quarter turn about z and moved by (1, 2, 0.5).
  EXPECT_LT(
      (obstacle(s.scene, "r").shape.origin.translation() - Eigen::Vector3d(1, 2.5, 0.5)).norm(),
      1e-6);
  EXPECT_LT((s.frames.at("panda_link0").matrix() - base.matrix()).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_TRUE(s.frames.at("world").isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_TRUE(s.warnings.empty());
  // The identity, an empty state and none at all: the base at the identity, as before.
  EXPECT_TRUE(sceneWith(multiDof("[virtual_joint]", "[{rotation: {w: 1}}]"), VJ::kFloating)
                  .basePose->isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_FALSE(sceneWith(multiDof("[]", "[]"), VJ::kFloating).basePose);
  EXPECT_FALSE(MoveItScene::fromYamlString("name: x\n", panda(), "s.yaml").basePose);
}

// A planar virtual joint keeps x, y and theta (MoveIt's PlanarJointModel); z and the rotation
// about x and y are dropped with a warning. A fixed one has no variables: a pose other than the
// identity is ignored with a warning (as MoveIt ignores it).
TEST(MoveItScene, PlanarAndFixedVirtualJoints) {
  const Eigen::Quaterniond yaw(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  std::ostringstream t;
  t << std::setprecision(17) << "[{translation: [0.3, -0.2, 0], rotation: [0, 0, " << yaw.z()
    << ", " << yaw.w() << "]}]";
  const MoveItScene planar = sceneWith(multiDof("[virtual_joint]", t.str()), VJ::kPlanar);
  ASSERT_TRUE(planar.basePose);
  expectPose(*planar.basePose, pose({0.3, -0.2, 0}, yaw), "planar");
  EXPECT_TRUE(planar.warnings.empty());
  const Eigen::Quaterniond tilted =
      yaw * Eigen::Quaterniond(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()));
  std::ostringstream u;
  u << std::setprecision(17) << "[{translation: [0.3, -0.2, 0.4], rotation: [" << tilted.x() << ", "
    << tilted.y() << ", " << tilted.z() << ", " << tilted.w() << "]}]";
  const MoveItScene dropped = sceneWith(multiDof("[virtual_joint]", u.str()), VJ::kPlanar);
  ASSERT_EQ(dropped.warnings.size(), 1u);
  EXPECT_NE(dropped.warnings[0].find("s.yaml:4: robot_state.multi_dof_joint_state.transforms[0]: "
                                     "ignored: z 0.4 and the rotation about x and y: virtual "
                                     "joint 'virtual_joint' is planar"),
            std::string::npos)
      << dropped.warnings[0];
  // theta is the rotation angle times the z component of its unit axis.
  const Eigen::AngleAxisd aa(tilted);
  const Eigen::Isometry3d expected = pose(
      {0.3, -0.2, 0},
      Eigen::Quaterniond(Eigen::AngleAxisd(aa.angle() * aa.axis().z(), Eigen::Vector3d::UnitZ())));
  expectPose(*dropped.basePose, expected, "planar, dropped");

  const MoveItScene fixed = sceneWith(multiDof("[virtual_joint]", t.str()), VJ::kFixed);
  EXPECT_FALSE(fixed.basePose);
  ASSERT_EQ(fixed.warnings.size(), 1u);
  EXPECT_NE(fixed.warnings[0].find("ignored: virtual joint 'virtual_joint' is fixed"),
            std::string::npos)
      << fixed.warnings[0];
  EXPECT_TRUE(sceneWith(multiDof("[virtual_joint]", "[{}]"), VJ::kFixed).warnings.empty());
}

// A quaternion that is not normalised is normalised with a warning; a zero one is an error.
TEST(MoveItScene, MultiDofQuaternionIsNormalised) {
  const MoveItScene s =
      sceneWith(multiDof("[virtual_joint]", "[{rotation: {z: 1, w: 1}}]"), VJ::kFloating);
  ASSERT_EQ(s.warnings.size(), 1u);
  EXPECT_NE(s.warnings[0].find("s.yaml:4: robot_state.multi_dof_joint_state.transforms[0]."
                               "rotation: quaternion of norm 1.41421 normalised"),
            std::string::npos)
      << s.warnings[0];
  expectPose(
      *s.basePose,
      pose({0, 0, 0}, Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()))),
      "normalised");
  EXPECT_TRUE(
      sceneWith(multiDof("[virtual_joint]", "[{rotation: [0, 0, 0, 1.0000000001]}]"), VJ::kFloating)
          .warnings.empty());
  const std::string zero =
      sceneErrorWith(multiDof("[virtual_joint]", "[{rotation: [0, 0, 0, 0]}]"), VJ::kFloating);
  EXPECT_NE(zero.find("s.yaml:4: robot_state.multi_dof_joint_state.transforms[0].rotation: zero "
                      "or non-finite quaternion"),
            std::string::npos)
      << zero;
}

// Joint names other than the virtual joint, a count mismatch, a name twice, a frame other than
// the virtual joint's parent frame: errors naming the line and what exists.
TEST(MoveItScene, MultiDofJointStateErrors) {
  const std::string one = "[{translation: [1, 0, 0]}]";
  const std::string unknown = sceneErrorWith(multiDof("[virtual_jiont]", one), VJ::kFloating);
  EXPECT_NE(unknown.find("s.yaml:3: robot_state.multi_dof_joint_state.joint_names[0]: unknown "
                         "multi-DOF joint 'virtual_jiont'; did you mean 'virtual_joint'? "
                         "(known: the SRDF's virtual joint 'virtual_joint')"),
            std::string::npos)
      << unknown;
  const std::string none = sceneError(multiDof("[virtual_joint]", one));
  EXPECT_NE(none.find("s.yaml:4: robot_state.multi_dof_joint_state.transforms[0]: joint "
                      "'virtual_joint' has a pose other than the identity but is not a virtual "
                      "joint: the SRDF declares no <virtual_joint>"),
            std::string::npos)
      << none;
  // Without a virtual joint, identities load (nothing moves), as lesplan always read them.
  EXPECT_TRUE(sceneError(multiDof("[virtual_joint]", "[{rotation: {w: 1}}]")).empty());
  EXPECT_NE(sceneErrorWith(multiDof("[virtual_joint, base]", one), VJ::kFloating)
                .find("s.yaml:4: robot_state.multi_dof_joint_state.transforms: 1 transforms for "
                      "2 joint names"),
            std::string::npos);
  EXPECT_NE(sceneError("robot_state: {multi_dof_joint_state: {joint_names: [v], transforms: []}}")
                .find("0 transforms for 1 joint names"),
            std::string::npos);
  EXPECT_NE(sceneErrorWith(multiDof("[virtual_joint, virtual_joint]", "[{}, {}]"), VJ::kFloating)
                .find("joint_names[1]: duplicate joint 'virtual_joint'"),
            std::string::npos);
  const std::string frame =
      sceneErrorWith(multiDof("[virtual_joint]", one, "{frame_id: odom}"), VJ::kFloating);
  EXPECT_NE(frame.find("s.yaml:3: robot_state.multi_dof_joint_state.header.frame_id: frame "
                       "'odom': the pose of virtual joint 'virtual_joint' must be given in its "
                       "parent frame 'world'"),
            std::string::npos)
      << frame;
  EXPECT_TRUE(sceneErrorWith(multiDof("[virtual_joint]", one, "{frame_id: /world}"), VJ::kFloating)
                  .empty());
  EXPECT_TRUE(
      sceneErrorWith(multiDof("[virtual_joint]", one, "{frame_id: ''}"), VJ::kFloating).empty());
  // A fixed_frame_transforms entry defining 'world' from the root link contradicts a base pose.
  const std::string contradiction = sceneErrorWith(
      "fixed_frame_transforms:\n  - {child_frame_id: world, header: {frame_id: panda_link0}, "
      "transform: {}}\n" +
          multiDof("[virtual_joint]", one),
      VJ::kFloating);
  EXPECT_NE(contradiction.find("contradicts the robot's or an earlier one (robot_state."
                               "multi_dof_joint_state poses the root link in the world frame)"),
            std::string::npos)
      << contradiction;
}

// Fields that change the problem but are ignored (link padding, link scale) are one warning line
// each naming the field and the links; the defaults MoveIt writes give none.
TEST(MoveItScene, IgnoredPaddingAndScaleAreWarnings) {
  const MoveItScene quiet = MoveItScene::fromYamlString(
      "link_padding: [{link_name: panda_link1, padding: 0}]\n"
      "link_scale: [{link_name: panda_link1, scale: 1}]\n",
      panda(), "s.yaml");
  EXPECT_TRUE(quiet.warnings.empty());
  const MoveItScene padded = MoveItScene::fromYamlString(
      "name: x\nlink_padding:\n  - {link_name: panda_link1, padding: 0.05}\n"
      "link_scale: [{link_name: panda_link2, scale: 1.5}]\n",
      panda(), "s.yaml");
  ASSERT_EQ(padded.warnings.size(), 2u);
  EXPECT_EQ(padded.warnings[0],
            "s.yaml:3: link_padding: ignored: lesplan does not apply a padding to robot links "
            "('panda_link1' 0.05)");
  EXPECT_NE(padded.warnings[1].find("s.yaml:4: link_scale: ignored"), std::string::npos);
  EXPECT_NE(padded.warnings[1].find("'panda_link2' 1.5"), std::string::npos);
}

// Every scene and request shipped in tests/data/moveit, as MotionBenchMaker or `lesplan
// generate-problems` writes them, loads without warnings.
TEST(MoveItScene, ShippedScenesAndRequestsLoadWithoutWarnings) {
  std::size_t scenes = 0, requests = 0;
  for (const auto& f :
       std::filesystem::recursive_directory_iterator(LESPLAN_MOVEIT_TEST_DATA_DIR)) {
    const std::string name = f.path().filename().string();
    const std::string path = f.path().string();
    if (f.path().extension() != ".yaml" || name.find("lesplan") != std::string::npos) continue;
    std::vector<std::string> warnings;
    if (name.rfind("scene", 0) == 0) {
      warnings = MoveItScene::fromYamlFile(path, panda()).warnings;
      ++scenes;
    } else if (name.rfind("request", 0) == 0) {
      warnings = MotionPlanRequest::fromYamlFile(path).warnings;
      ++requests;
    }
    EXPECT_TRUE(warnings.empty()) << path << ": " << warnings.front();
  }
  EXPECT_GT(scenes, 10u);
  EXPECT_GT(requests, 10u);
}

// The same obstacle from MoveIt YAML and from lesplan's scene YAML: identical primitives.
TEST(MoveItScene, AgreesWithLesplanSceneFiles) {
  const double r = 0.3, p = -0.5, y = 1.2;
  const Eigen::Quaterniond q = fromRpy(r, p, y);
  std::ostringstream quat;
  quat << std::setprecision(17) << "[" << q.x() << ", " << q.y() << ", " << q.z() << ", " << q.w()
       << "]";
  // Through the primitive pose, and split between the object pose (rotation) and the primitive
  // pose (translation in the rotated frame: R^T t).
  const Eigen::Vector3d t(0.4, -0.2, 0.7);
  const Eigen::Vector3d local = q.toRotationMatrix().transpose() * t;
  std::ostringstream localText;
  localText << std::setprecision(17) << "[" << local.x() << ", " << local.y() << ", " << local.z()
            << "]";
  const std::string moveit =
      "world:\n  collision_objects:\n"
      "    - {id: b, primitives: [{type: box, dimensions: [0.3, 0.2, 0.1]}], primitive_poses: "
      "[{position: [0.4, -0.2, 0.7], orientation: " +
      quat.str() +
      "}]}\n"
      "    - {id: s, primitives: [{type: 2, dimensions: [0.15]}], primitive_poses: [{position: "
      "{x: 0.4, y: -0.2, z: 0.7}, orientation: " +
      quat.str() +
      "}]}\n"
      "    - {id: c, primitives: [{type: cylinder, dimensions: [0.5, 0.08]}], primitive_poses: "
      "[{position: [0.4, -0.2, 0.7], orientation: " +
      quat.str() +
      "}]}\n"
      "    - {id: c2, pose: {orientation: " +
      quat.str() +
      "}, primitives: [{type: 3, "
      "dimensions: [0.5, 0.08]}], primitive_poses: [{position: " +
      localText.str() + "}]}\n";
  const std::string lesplan =
      "obstacles:\n"
      "  - {name: b, type: box, size: [0.3, 0.2, 0.1], centre: [0.4, -0.2, 0.7], rpy: [0.3, -0.5, "
      "1.2]}\n"
      "  - {name: s, type: sphere, radius: 0.15, centre: [0.4, -0.2, 0.7], rpy: [0.3, -0.5, 1.2]}\n"
      "  - {name: c, type: cylinder, radius: 0.08, length: 0.5, centre: [0.4, -0.2, 0.7], rpy: "
      "[0.3, -0.5, 1.2]}\n"
      "  - {name: c2, type: cylinder, radius: 0.08, length: 0.5, centre: [0.4, -0.2, 0.7], rpy: "
      "[0.3, -0.5, 1.2]}\n";
  const Scene a = MoveItScene::fromYamlString(moveit, panda()).scene;
  const Scene b = Scene::fromYamlString(lesplan);
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) {
    const CollisionPrimitive& m = a.obstacles[i].shape;
    const CollisionPrimitive& l = b.obstacles[i].shape;
    EXPECT_EQ(a.obstacles[i].name, b.obstacles[i].name);
    EXPECT_EQ(m.type, l.type) << a.obstacles[i].name;
    EXPECT_EQ(m.size, l.size) << a.obstacles[i].name;
    expectPose(m.origin, l.origin, a.obstacles[i].name);
  }
}

// ---------------------------------------------------------------- motion-plan requests

TEST(MotionPlanRequest, MotionBenchMakerFormReadAsWritten) {
  const MotionPlanRequest r = MotionPlanRequest::fromYamlFile(dataFile("request0001.yaml"));
  EXPECT_EQ(r.groupName, "panda_arm");
  ASSERT_TRUE(r.allowedPlanningTime);
  EXPECT_EQ(*r.allowedPlanningTime, 60.0);
  EXPECT_EQ(r.numPlanningAttempts, 2);
  EXPECT_EQ(r.plannerId, "RRTConnectkConfigDefault");
  EXPECT_EQ(r.startJoints.size(), 9u);
  EXPECT_EQ(r.startJoints.at("panda_joint1"), 0.1);
  ASSERT_EQ(r.goal.size(), 7u);
  EXPECT_EQ(r.goal[0].joint, "panda_joint1");
  EXPECT_EQ(r.goal[0].position, 1.489);
  EXPECT_EQ(r.goal[1].toleranceBelow, 0.002);
  EXPECT_EQ(r.goal[6].toleranceAbove, 0.003);
  EXPECT_EQ(r.goal[6].toleranceBelow, 0.001);

  const Srdf srdf = Srdf::fromFile(dataFile("panda.srdf"));
  const std::vector<std::string> group = srdf.groupJoints(r.groupName, panda());
  EXPECT_NO_THROW(r.checkGoalJoints(group));
  EXPECT_NO_THROW(r.checkStartJoints(
      {"panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4", "panda_joint5",
       "panda_joint6", "panda_joint7", "panda_finger_joint1", "panda_finger_joint2"}));
  const State goal = r.goalState(group);
  ASSERT_EQ(goal.size(), 7);
  EXPECT_EQ(goal[3], -1.702);
  EXPECT_EQ(r.startState(group)[1], -0.785);
  const std::string start = errorOf([&] { r.checkStartJoints(group); });
  EXPECT_NE(start.find("unknown joint 'panda_finger_joint1'"), std::string::npos) << start;
}

TEST(MotionPlanRequest, DefaultTolerances) {
  const MotionPlanRequest r = MotionPlanRequest::fromYamlFile(dataFile("request0002.yaml"));
  EXPECT_FALSE(r.allowedPlanningTime);
  ASSERT_EQ(r.goal.size(), 7u);
  EXPECT_EQ(r.goal[0].toleranceAbove, MotionPlanRequest::kDefaultJointTolerance);
  EXPECT_EQ(r.goal[0].toleranceBelow, 1e-3);
  EXPECT_EQ(r.goal[1].toleranceAbove, 0.01);
  EXPECT_EQ(r.goal[1].toleranceBelow, 1e-3);
  EXPECT_EQ(r.startState(kArm)[3], -2.356);
}

std::string requestError(const std::string& goal, const std::string& rest = "") {
  return errorOf([&] {
    (void)MotionPlanRequest::fromYamlString(
        "group_name: panda_arm\ngoal_constraints:\n" + goal + rest, "r.yaml");
  });
}

TEST(MotionPlanRequest, Errors) {
  const std::string one = "  - joint_constraints: [{joint_name: panda_joint1, position: 0}]\n";
  EXPECT_TRUE(requestError(one).empty());
  const std::string two = requestError(one + one);
  EXPECT_NE(two.find("r.yaml:4: goal_constraints[1]: only one goal constraint set is supported"),
            std::string::npos)
      << two;
  const std::string position = requestError(one + "    position_constraints: [{link_name: a}]\n");
  EXPECT_NE(position.find("goal_constraints[0].position_constraints: position_constraints together "
                          "with joint_constraints are not supported"),
            std::string::npos)
      << position;
  EXPECT_NE(
      requestError(one + "    orientation_constraints: [{}]\n").find("orientation_constraints"),
      std::string::npos);
  EXPECT_NE(requestError(one + "    visibility_constraints: [{}]\n").find("visibility_constraints"),
            std::string::npos);
  const std::string path =
      requestError(one, "path_constraints: {joint_constraints: [{joint_name: a, position: 0}]}\n");
  EXPECT_NE(path.find("r.yaml:4: path_constraints.joint_constraints"), std::string::npos) << path;
  EXPECT_NE(requestError("  []\n").find("empty goal"), std::string::npos);
  EXPECT_NE(requestError("  - {joint_constraints: []}\n").find("empty goal"), std::string::npos);
  const std::string negative =
      requestError("  - joint_constraints: [{joint_name: a, position: 0, tolerance_below: -1}]\n");
  EXPECT_NE(negative.find("tolerance_below: a tolerance must be >= 0"), std::string::npos)
      << negative;
  const std::string duplicate = requestError(
      "  - joint_constraints:\n      - {joint_name: a, position: 0}\n      - {joint_name: a, "
      "position: 1}\n");
  EXPECT_NE(duplicate.find("r.yaml:5: goal_constraints[0].joint_constraints[1].joint_name: "
                           "duplicate joint 'a'"),
            std::string::npos)
      << duplicate;

  const MotionPlanRequest r = MotionPlanRequest::fromYamlString(
      "group_name: panda_arm\ngoal_constraints:\n  - joint_constraints:\n"
      "      - {joint_name: panda_joint1, position: 0}\n      - {joint_name: elbow, position: 0}\n",
      "r.yaml");
  const std::string unknown = errorOf([&] { r.checkGoalJoints(kArm); });
  EXPECT_EQ(unknown,
            "r.yaml:5: goal_constraints[0].joint_constraints[1]: joint 'elbow' is not a joint of "
            "group 'panda_arm'");
  const MotionPlanRequest partial =
      MotionPlanRequest::fromYamlString("group_name: panda_arm\ngoal_constraints:\n" + one);
  EXPECT_NE(errorOf([&] {
              (void)partial.goalState(kArm);
            }).find("no constraint for joint 'panda_joint2'"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              (void)MotionPlanRequest::fromYamlString("goal_constraints: []\n");
            }).find("group_name: missing key"),
            std::string::npos);
}

// A request's keys at every level are fields of its message; numeric fields must be numbers even
// when lesplan does not use them.
TEST(MotionPlanRequest, UnknownKeysAndNonNumbersAreErrors) {
  const std::string one = "  - joint_constraints: [{joint_name: panda_joint1, position: 0}]\n";
  const std::string start = requestError(one, "start_sate: {joint_state: {}}\n");
  EXPECT_NE(start.find("r.yaml:4: unknown key 'start_sate' in motion plan request; did you mean "
                       "'start_state'?"),
            std::string::npos)
      << start;
  const std::string heavy = requestError(
      "  - joint_constraints: [{joint_name: panda_joint1, position: 0, weight: heavy}]\n");
  EXPECT_NE(heavy.find("r.yaml:3: goal_constraints[0].joint_constraints[0].weight: expected a "
                       "number, got 'heavy'"),
            std::string::npos)
      << heavy;
  EXPECT_NE(requestError("  - joint_constraints: [{joint_name: a, position: 0, tolerance_above: "
                         "wide}]\n")
                .find("tolerance_above: expected a number"),
            std::string::npos);
  EXPECT_NE(requestError(one, "max_velocity_scaling_factor: fast\n")
                .find("r.yaml:4: max_velocity_scaling_factor: expected a number"),
            std::string::npos);
  EXPECT_NE(requestError(one, "workspace_parameters: {min_corner: {x: 0, w: 1}}\n")
                .find("unknown key 'w' in point"),
            std::string::npos);
  EXPECT_NE(requestError("  - joint_constraints: [{joint_name: a, positon: 0}]\n")
                .find("did you mean 'position'?"),
            std::string::npos);
  EXPECT_NE(requestError(one, "group_name: other\n").find("duplicate key 'group_name'"),
            std::string::npos);
  const MotionPlanRequest withReference = MotionPlanRequest::fromYamlString(
      "group_name: panda_arm\ngoal_constraints:\n" + one + "reference_trajectories: [{}]\n",
      "r.yaml");
  ASSERT_EQ(withReference.warnings.size(), 1u);
  EXPECT_NE(withReference.warnings[0].find("r.yaml:4: reference_trajectories: ignored"),
            std::string::npos)
      << withReference.warnings[0];
}

// ---------------------------------------------------------------- the cone in Bullet

TEST(BulletCone, ContactAtTheApexAndPaddingAsMinkowskiSum) {
  // A cone (radius 0.05, height 0.1) whose apex points at the hand's +x face (hand box half
  // depth 0.0325 in x, centred 0.03 along the hand's z), `gap` away from it.
  State q0(7);  // MoveIt's "ready" pose (the zero configuration is in self-collision)
  q0 << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
  const Eigen::Isometry3d hand = panda().linkPose(q0, "panda_hand");
  auto scene = [&](double gap) {
    Obstacle cone;
    cone.name = "cone";
    cone.shape.type = CollisionPrimitive::Type::kCone;
    cone.shape.size = {0.05, 0.1, 0};
    Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
    local.translation() = Eigen::Vector3d(0.0325 + gap + 0.05, 0, 0.03);
    local.linear() = Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    cone.shape.origin = hand * local;  // local z (apex) -> hand -x
    Scene s;
    s.obstacles.push_back(cone);
    return s;
  };
  auto contact = [&](double gap, double padding) {
    const RobotWorld world(
        RobotModel(panda()), scene(gap), padding, 0.01,
        AllowedCollisionMatrix::fromYamlFile(robotDataDirectory() + "/panda-acm.yaml", panda()));
    BulletCollisionChecker checker(world, 0.01);
    return checker.findContact(q0);
  };
  const auto touching = contact(-0.01, 0.0);
  ASSERT_TRUE(touching);
  EXPECT_EQ(touching->first == "cone" ? touching->second : touching->first, "panda_hand");
  const auto free = contact(0.01, 0.0);
  EXPECT_FALSE(free) << free->first << " " << free->second;
  EXPECT_TRUE(contact(0.01, 0.015));  // the padding reaches past the apex
  EXPECT_FALSE(contact(0.01, 0.005));
}

}  // namespace
}  // namespace lesplan
