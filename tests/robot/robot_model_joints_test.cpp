// URDF loading with packages (the fixture arm), models without active joints, withActiveJoints
// and withHeldPositions.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "lesplan/robot/register_robot_environments.h"
#include "lesplan/robot/robot_model.h"
#include "robot_test_util.h"
#include "test_util.h"

namespace lesplan {
namespace {

namespace fs = std::filesystem;
using testing::errorOf;
using testing::ScopedEnv;
using testing::TempDir;
using V = Eigen::Vector3d;

std::string fixtureUrdf() {
  return (testing::fixturePackage() / "urdf/lesplan_test_arm.urdf").string();
}
UrdfLoadOptions fixtureOptions() { return {{testing::testDataDir().string()}}; }

void expectSamePose(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                    const std::string& what) {
  EXPECT_LT((a.matrix() - b.matrix()).norm(), 1e-12) << what;
}

TEST(FixtureArm, LoadsWithPackageMeshesAndMissingVisuals) {
  ASSERT_FALSE(fs::exists(testing::fixturePackage() / "meshes/visual"));
  const ScopedEnv ros("ROS_PACKAGE_PATH", std::nullopt);
  const RobotModel arm = RobotModel::loadUrdfFile(fixtureUrdf(), fixtureOptions());
  EXPECT_EQ(arm.name(), "lesplan_test_arm");
  EXPECT_EQ(arm.dof(), 0);
  ASSERT_EQ(arm.numLinks(), 5);
  const std::vector<std::size_t> parts = {1, 1, 2, 1, 2};  // OBJ objects, DAE node instances
  for (int i = 0; i < 5; ++i) {
    const RobotLink& l = arm.links()[static_cast<std::size_t>(i)];
    ASSERT_EQ(l.collisions.size(), parts[static_cast<std::size_t>(i)]) << l.name;
    for (const auto& c : l.collisions) {
      EXPECT_EQ(c.type, CollisionPrimitive::Type::kConvexMesh);
      EXPECT_EQ(c.vertices.size(), 8u) << l.name;
    }
  }
  const RobotLink& link2 = arm.links()[static_cast<std::size_t>(arm.linkIndex("link2"))];
  testing::expectSameVertices(link2.collisions[1].vertices,
                              testing::boxCorners(V(-0.03, -0.03, 0.13), V(0.03, 0.03, 0.25)),
                              "link2 lower part (URDF scale 0.5)");
  // Limits are stored for movable joints.
  EXPECT_TRUE(link2.hasLimits);
  EXPECT_DOUBLE_EQ(link2.lower, -1.5);
  EXPECT_DOUBLE_EQ(link2.upper, 1.5);
}

TEST(FixtureArm, FoundThroughRosPackagePathAndPackageXml) {
  // A copy whose directory name differs from the package name: found by its package.xml.
  TempDir tmp("fixture_copy");
  fs::create_directories(tmp / "ws/src");
  fs::copy(testing::fixturePackage(), tmp / "ws/src/renamed_description",
           fs::copy_options::recursive);
  const ScopedEnv ros("ROS_PACKAGE_PATH", (tmp / "ws").string());
  const RobotModel arm = RobotModel::fromUrdfFile(
      (tmp / "ws/src/renamed_description/urdf/lesplan_test_arm.urdf").string(), {"joint1"});
  EXPECT_EQ(arm.dof(), 1);
  EXPECT_EQ(arm.links()[4].collisions.size(), 2u);
}

TEST(FixtureArm, UnresolvedPackageNamesPackageLinkAndDirectories) {
  TempDir tmp("fixture_unresolved");
  const ScopedEnv ros("ROS_PACKAGE_PATH", std::nullopt);
  const ScopedEnv ament("AMENT_PREFIX_PATH", std::nullopt);
  const std::string msg = errorOf(
      [&] { (void)RobotModel::fromUrdfFile(fixtureUrdf(), {"joint1"}, {{tmp.path().string()}}); });
  EXPECT_NE(msg.find("URDF '" + fixtureUrdf() + "'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("link 'base_link'"), std::string::npos) << msg;
  EXPECT_NE(msg.find("package 'lesplan_test_description' not found"), std::string::npos) << msg;
  EXPECT_NE(msg.find("'" + tmp.path().string() + "'"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
}

// 50,000 nested elements (350 KB): a one-line error, not a stack overflow in the XML parser.
TEST(UrdfReading, DeeplyNestedXmlIsAnErrorNotACrash) {
  std::string xml = "<robot name=\"deep\"><link name=\"a\">";
  constexpr int kDepth = 50000;
  for (int i = 0; i < kDepth; ++i) xml += "<x>";
  for (int i = 0; i < kDepth; ++i) xml += "</x>";
  xml += "</link></robot>";
  const std::string message = errorOf([&] { (void)RobotModel::loadUrdfString(xml, "."); });
  EXPECT_NE(message.find("nested more than 100 deep"), std::string::npos) << message;
  // A URDF at ordinary depth is unaffected.
  EXPECT_NO_THROW((void)RobotModel::loadUrdfString(
      "<robot name=\"r\"><link name=\"a\"><visual><geometry><box size=\"1 1 1\"/>"
      "</geometry></visual></link></robot>",
      "."));
}

TEST(RobotModelJoints, WithActiveJointsPicksAndChecksJoints) {
  const RobotModel arm = RobotModel::loadUrdfFile(fixtureUrdf(), fixtureOptions());
  const RobotModel two = arm.withActiveJoints({"joint3", "joint1"});
  ASSERT_EQ(two.dof(), 2);
  EXPECT_EQ(two.jointNames(), (std::vector<std::string>{"joint3", "joint1"}));
  EXPECT_DOUBLE_EQ(two.lower()[0], -2.0);
  EXPECT_DOUBLE_EQ(two.upper()[1], 2.9);
  EXPECT_EQ(arm.dof(), 0);  // unchanged
  // Re-picking from a model with active joints forgets the old ones.
  const RobotModel one = two.withActiveJoints({"joint2"});
  EXPECT_EQ(one.dof(), 1);
  for (const auto& l : one.links()) EXPECT_EQ(l.variable, l.jointName == "joint2" ? 0 : -1);

  EXPECT_NE(errorOf([&] { (void)arm.withActiveJoints({}); }).find("no active joints"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              (void)arm.withActiveJoints({"tool_joint"});
            }).find("'tool_joint' is a fixed joint"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              (void)arm.withActiveJoints({"joint1", "joint1"});
            }).find("listed twice"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              (void)arm.withActiveJoints({"elbow"});
            }).find("unknown joint 'elbow' in robot 'lesplan_test_arm'"),
            std::string::npos);
}

TEST(RobotModelJoints, ContinuousAndMimicJointsCannotBeActive) {
  const RobotModel m = RobotModel::loadUrdfString(R"(<?xml version="1.0"?>
<robot name="cm">
  <link name="base"/><link name="a"/><link name="b"/>
  <joint name="spin" type="continuous">
    <parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
  </joint>
  <joint name="copy" type="revolute">
    <parent link="a"/><child link="b"/><axis xyz="0 1 0"/>
    <limit lower="-1" upper="1" effort="1" velocity="1"/><mimic joint="spin"/>
  </joint>
</robot>)");
  EXPECT_TRUE(m.links()[1].continuous);
  EXPECT_TRUE(m.links()[2].mimic);
  EXPECT_NE(errorOf([&] { (void)m.withActiveJoints({"spin"}); }).find("'spin' is continuous"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { (void)m.withActiveJoints({"copy"}); }).find("'copy' is a mimic joint"),
            std::string::npos);
  // Both can be held.
  const RobotModel held = m.withHeldPositions({{"spin", 0.5}, {"copy", -0.25}});
  EXPECT_DOUBLE_EQ(held.links()[1].heldPosition, 0.5);
  EXPECT_DOUBLE_EQ(held.links()[2].heldPosition, -0.25);
}

/// A one-joint robot whose revolute joint `j` has the limits `lower` and `upper` (as written).
std::string oneJointUrdf(const std::string& lower, const std::string& upper) {
  return R"(<?xml version="1.0"?>
<robot name="one"><link name="base"/><link name="a"/>
  <joint name="j" type="revolute"><parent link="base"/><child link="a"/><axis xyz="0 0 1"/>
    <limit lower=")" +
         lower + R"(" upper=")" + upper + R"(" effort="1" velocity="1"/></joint>
</robot>)";
}

// Limits of +-1e300 are finite, but the joint-limit box's diagonal (the default range) is not:
// such limits, and lower > upper, are errors naming the joint when the URDF loads.
TEST(RobotModelJoints, HugeOrInvertedLimitsAreErrorsNamingTheJoint) {
  EXPECT_NO_THROW((void)RobotModel::loadUrdfString(oneJointUrdf("-1e6", "1e6")));
  const std::string huge =
      errorOf([] { (void)RobotModel::loadUrdfString(oneJointUrdf("-1e300", "1e300")); });
  EXPECT_NE(huge.find("joint 'j': limits [-1e+300, 1e+300] exceed +-1e+06"), std::string::npos)
      << huge;
  const std::string inverted =
      errorOf([] { (void)RobotModel::loadUrdfString(oneJointUrdf("1", "-1")); });
  EXPECT_NE(inverted.find("joint 'j': lower limit 1 > upper limit -1"), std::string::npos)
      << inverted;
  TempDir dir("huge-limits");
  const fs::path urdf = dir / "huge.urdf";
  testing::writeFile(urdf, oneJointUrdf("-1e300", "1e300"));
  const std::string named = errorOf([&] { (void)RobotModel::loadUrdfFile(urdf.string()); });
  EXPECT_NE(named.find("URDF '" + urdf.string() + "': joint 'j': limits"), std::string::npos)
      << named;
}

TEST(RobotModelJoints, HeldPositionsPoseInactiveJoints) {
  const RobotModel arm = RobotModel::loadUrdfFile(fixtureUrdf(), fixtureOptions());
  const RobotModel all = arm.withActiveJoints({"joint1", "joint2", "joint3"});
  const RobotModel held =
      arm.withActiveJoints({"joint1", "joint3"})
          .withHeldPositions({{"joint2", 0.7}, {"joint1", 5.0}});  // joint1 is active: ignored
  State q2(2);
  q2 << 0.3, -0.4;
  State q3(3);
  q3 << 0.3, 0.7, -0.4;
  for (const char* link : {"link1", "link2", "link3", "tool"}) {
    expectSamePose(held.linkPose(q2, link), all.linkPose(q3, link), link);
  }
  // The held position survives re-picking the active joints while joint2 stays inactive; it is
  // overridden by the configuration once joint2 is active.
  const RobotModel picked = held.withActiveJoints({"joint1", "joint3"});
  expectSamePose(picked.linkPose(q2, "tool"), all.linkPose(q3, "tool"), "re-picked");
  State q3b = q3;
  q3b[1] = -0.2;
  expectSamePose(held.withActiveJoints({"joint1", "joint2", "joint3"}).linkPose(q3b, "tool"),
                 all.linkPose(q3b, "tool"), "joint2 active again");
  // Errors name every name that is not a movable joint.
  const std::string msg = errorOf([&] {
    (void)arm.withHeldPositions({{"tool_joint", 0.1}, {"nope", 1}, {"joint2", 0.1}});
  });
  EXPECT_NE(msg.find("cannot hold 'nope', 'tool_joint': not movable joints"), std::string::npos)
      << msg;
  EXPECT_NE(errorOf([&] {
              (void)arm.withHeldPositions({{"joint2", std::nan("")}});
            }).find("not finite"),
            std::string::npos);
}

TEST(RobotModelJoints, LoadThenPickEqualsFromUrdfFileBitForBit) {
  const std::string panda = robotDataDirectory() + "/panda.urdf";
  const std::vector<std::string> joints = {"panda_joint1", "panda_joint2", "panda_joint3",
                                           "panda_joint4", "panda_joint5", "panda_joint6",
                                           "panda_joint7"};
  const RobotModel a = RobotModel::fromUrdfFile(panda, joints);
  const RobotModel b = RobotModel::loadUrdfFile(panda).withActiveJoints(joints);
  std::vector<Eigen::Isometry3d> pa(static_cast<std::size_t>(a.numLinks()));
  std::vector<Eigen::Isometry3d> pb(pa.size());
  State q = (a.lower() + a.upper()) / 3;
  a.forwardKinematics(q, pa);
  b.forwardKinematics(q, pb);
  for (std::size_t i = 0; i < pa.size(); ++i) EXPECT_TRUE(pa[i].matrix() == pb[i].matrix()) << i;
}

/// A URDF of links a, b, c, d (boxes 0.1 m) with the joints given as (name, parent, child).
std::string treeUrdf(const std::vector<std::array<std::string, 3>>& joints,
                     const std::string& box = "0.1 0.1 0.1") {
  std::string xml = "<robot name='t'>";
  for (const char* l : {"a", "b", "c", "d"}) {
    xml += std::string("<link name='") + l + "'><collision><geometry><box size='" + box +
           "'/></geometry></collision></link>";
  }
  for (const auto& [name, parent, child] : joints) {
    xml += "<joint name='" + name + "' type='revolute'><parent link='" + parent +
           "'/><child link='" + child +
           "'/><axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='1' velocity='1'/></joint>";
  }
  return xml + "</robot>";
}

TEST(RobotModelTree, ALinkWithTwoParentsIsAnError) {
  // The chain a-b-c-d plus a joint from d back to b: b has two parents (a loop through the root's
  // tree, which a depth-first walk would follow forever).
  const std::string xml =
      treeUrdf({{"j1", "a", "b"}, {"j2", "b", "c"}, {"j3", "c", "d"}, {"loop", "d", "b"}});
  EXPECT_EQ(errorOf([&] { (void)RobotModel::loadUrdfString(xml); }),
            "link 'b' has two parents: 'a' (joint 'j1') and 'd' (joint 'loop')");
  EXPECT_NE(errorOf([&] { (void)RobotModel::fromUrdfString(xml, {"j1"}); }).find("two parents"),
            std::string::npos);
}

TEST(RobotModelTree, ACycleOffTheRootsTreeIsAnError) {
  // a-b is the tree; c and d are each other's parent: not reached from the root.
  const std::string xml = treeUrdf({{"j1", "a", "b"}, {"j2", "c", "d"}, {"j3", "d", "c"}});
  EXPECT_EQ(errorOf([&] { (void)RobotModel::loadUrdfString(xml); }),
            "joint cycle: c -> d -> c (the links of a URDF must form a tree with root 'a')");
  // With a joint of the cycle asked for as active, the cycle is reported (not "unknown joint").
  EXPECT_NE(errorOf([&] { (void)RobotModel::fromUrdfString(xml, {"j2"}); }).find("joint cycle"),
            std::string::npos);
}

TEST(RobotModelTree, ATreeWithoutOrWithTwoRootsIsAnError) {
  const std::string none = treeUrdf({{"j1", "a", "b"},
                                     {"j2", "b", "c"},
                                     {"j3", "c", "d"},
                                     {"j4", "d", "a"}});  // every link has a parent
  EXPECT_NE(errorOf([&] { (void)RobotModel::loadUrdfString(none); }).find("malformed URDF"),
            std::string::npos);
  const std::string two = treeUrdf({{"j1", "a", "b"}, {"j2", "c", "d"}});  // roots a and c
  const std::string message = errorOf([&] { (void)RobotModel::loadUrdfString(two); });
  EXPECT_NE(message.find("root"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

TEST(RobotModelTree, UrdfdomsLogIsTheMessage) {
  const std::vector<std::array<std::string, 3>> chain = {
      {"j1", "a", "b"}, {"j2", "b", "c"}, {"j3", "c", "d"}};
  EXPECT_EQ(RobotModel::loadUrdfString(treeUrdf(chain)).numLinks(), 4);
  // urdfdom drops a collision element it cannot parse (and logs why): that is an error here.
  const std::string message =
      errorOf([&] { (void)RobotModel::loadUrdfString(treeUrdf(chain, "5 nan 5")); });
  EXPECT_NE(message.find("malformed URDF"), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  for (const char* box : {"5 1e300 5", "5 0 5", "5 -1 5", "5 five 5", "5 inf 5"}) {
    EXPECT_NE(errorOf([&] { (void)RobotModel::loadUrdfString(treeUrdf(chain, box)); }), "") << box;
  }
}

}  // namespace
}  // namespace lesplan
