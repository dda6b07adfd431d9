// Robot models from URDF: forward kinematics against the published DH tables, limits, and the
// errors of bad inputs.
#include "lesplan/robot/robot_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "lesplan/core/rng.h"
#include "lesplan/robot/register_robot_environments.h"
#include "lesplan/robot/scene.h"
#include "test_util.h"

namespace lesplan {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTol = 1e-9;

std::string dataFile(const std::string& name) { return robotDataDirectory() + "/" + name; }

const std::vector<std::string> kPandaJoints = {"panda_joint1", "panda_joint2", "panda_joint3",
                                               "panda_joint4", "panda_joint5", "panda_joint6",
                                               "panda_joint7"};
std::vector<std::string> baxterJoints() {
  std::vector<std::string> out;
  for (const char* side : {"left", "right"}) {
    for (const char* j : {"s0", "s1", "e0", "e1", "w0", "w1", "w2"}) {
      out.push_back(std::string(side) + "_" + j);
    }
  }
  return out;
}

Eigen::Isometry3d rotX(double a) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()));
}
Eigen::Isometry3d rotZ(double a) {
  return Eigen::Isometry3d(Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()));
}
Eigen::Isometry3d trans(double x, double y, double z) {
  return Eigen::Isometry3d(Eigen::Translation3d(x, y, z));
}

void expectPoseNear(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b,
                    const std::string& what) {
  EXPECT_LT((a.translation() - b.translation()).norm(), kTol) << what;
  EXPECT_LT((a.linear() - b.linear()).norm(), kTol) << what;
}

/// Configurations: zero, the limits' midpoint, and random ones within the limits.
std::vector<State> configurations(const State& lower, const State& upper) {
  std::vector<State> qs{State::Zero(lower.size()), (lower + upper) / 2};
  Rng rng(42);
  for (int k = 0; k < 6; ++k) {
    State q(lower.size());
    for (int j = 0; j < q.size(); ++j) q[j] = rng.uniform(lower[j], upper[j]);
    qs.push_back(q);
  }
  return qs;
}

TEST(RobotModel, PandaLimitsAndLinks) {
  const auto panda = RobotModel::fromUrdfFile(dataFile("panda.urdf"), kPandaJoints);
  EXPECT_EQ(panda.name(), "panda");
  ASSERT_EQ(panda.dof(), 7);
  const double lo[] = {-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973};
  const double hi[] = {2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973};
  for (int j = 0; j < 7; ++j) {
    EXPECT_DOUBLE_EQ(panda.lower()[j], lo[j]);
    EXPECT_DOUBLE_EQ(panda.upper()[j], hi[j]);
  }
  EXPECT_EQ(panda.links().front().name, "panda_link0");
  for (const auto& l : panda.links()) {
    if (l.name != "panda_link8") {
      EXPECT_FALSE(l.collisions.empty()) << l.name;
    }
  }
}

// Modified (Craig) DH: T(i-1, i) = RotX(alpha) TransX(a) RotZ(q) TransZ(d).
TEST(RobotModel, PandaForwardKinematicsMatchesModifiedDh) {
  const auto panda = RobotModel::fromUrdfFile(dataFile("panda.urdf"), kPandaJoints);
  const double a[] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
  const double alpha[] = {0, -kPi / 2, kPi / 2, kPi / 2, -kPi / 2, kPi / 2, kPi / 2};
  const double d[] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
  std::vector<Eigen::Isometry3d> poses(static_cast<std::size_t>(panda.numLinks()));
  for (const State& q : configurations(panda.lower(), panda.upper())) {
    panda.forwardKinematics(q, poses);
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    for (int i = 0; i < 7; ++i) {
      t = t * rotX(alpha[i]) * trans(a[i], 0, 0) * rotZ(q[i]) * trans(0, 0, d[i]);
      const std::string link = "panda_link" + std::to_string(i + 1);
      expectPoseNear(poses[static_cast<std::size_t>(panda.linkIndex(link))], t, link);
    }
    const Eigen::Isometry3d flange = t * trans(0, 0, 0.107);
    expectPoseNear(poses[static_cast<std::size_t>(panda.linkIndex("panda_link8"))], flange,
                   "flange");
    expectPoseNear(poses[static_cast<std::size_t>(panda.linkIndex("panda_hand"))],
                   flange * rotZ(-kPi / 4), "hand");
  }
}

// Standard DH per arm: A_i = RotZ(q_i + offset_i) TransZ(d_i) TransX(a_i) RotX(alpha_i), after
// the torso mount and the mount-to-s0 offset.
TEST(RobotModel, BaxterForwardKinematicsMatchesStandardDh) {
  const auto baxter = RobotModel::fromUrdfFile(dataFile("baxter.urdf"), baxterJoints());
  ASSERT_EQ(baxter.dof(), 14);
  EXPECT_DOUBLE_EQ(baxter.lower()[1], -2.147);
  EXPECT_DOUBLE_EQ(baxter.upper()[3], 2.618);
  EXPECT_DOUBLE_EQ(baxter.lower()[12], -1.5708);
  const double d[] = {0.27035, 0, 0.36435, 0, 0.37429, 0, 0.229525};
  const double a[] = {0.069, 0, 0.069, 0, 0.010, 0, 0};
  const double alpha[] = {-kPi / 2, kPi / 2, -kPi / 2, kPi / 2, -kPi / 2, kPi / 2, 0};
  const double offset[] = {0, kPi / 2, 0, 0, 0, 0, 0};
  const char* names[] = {"upper_shoulder", "lower_shoulder", "upper_elbow", "lower_elbow",
                         "upper_forearm",  "lower_forearm",  "wrist"};
  std::vector<Eigen::Isometry3d> poses(static_cast<std::size_t>(baxter.numLinks()));
  for (const State& q : configurations(baxter.lower(), baxter.upper())) {
    baxter.forwardKinematics(q, poses);
    for (int arm = 0; arm < 2; ++arm) {
      const std::string side = arm == 0 ? "left_" : "right_";
      const double sy = arm == 0 ? 1.0 : -1.0;
      Eigen::Isometry3d t = trans(0.024645, sy * 0.219645, 0.118588) * rotZ(sy * kPi / 4) *
                            trans(0.055695, 0, 0.011038);
      for (int i = 0; i < 7; ++i) {
        const double qi = q[7 * arm + i] + offset[i];
        // The URDF link of joint i is DH frame i-1 rotated by q_i + offset_i.
        expectPoseNear(poses[static_cast<std::size_t>(baxter.linkIndex(side + names[i]))],
                       t * rotZ(qi), side + names[i]);
        t = t * rotZ(qi) * trans(0, 0, d[i]) * trans(a[i], 0, 0) * rotX(alpha[i]);
      }
      expectPoseNear(poses[static_cast<std::size_t>(baxter.linkIndex(side + "hand"))], t,
                     side + "hand");
    }
  }
}

TEST(RobotModel, InactiveJointsAreHeldAtZero) {
  const auto arm = RobotModel::fromUrdfFile(
      dataFile("baxter.urdf"),
      {"left_s0", "left_s1", "left_e0", "left_e1", "left_w0", "left_w1", "left_w2"});
  ASSERT_EQ(arm.dof(), 7);
  const auto both = RobotModel::fromUrdfFile(dataFile("baxter.urdf"), baxterJoints());
  State q7 = State::Constant(7, 0.3);
  State q14 = State::Zero(14);
  q14.head(7) = q7;
  expectPoseNear(arm.linkPose(q7, "right_hand"), both.linkPose(q14, "right_hand"), "right hand");
  expectPoseNear(arm.linkPose(q7, "left_hand"), both.linkPose(q14, "left_hand"), "left hand");
}

// ---- errors ----

using lesplan::testing::errorOf;

const char* kOneJointUrdf = R"(<?xml version="1.0"?>
<robot name="one">
  <link name="base"/>
  <link name="arm">%GEOMETRY%</link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/>
  </joint>
</robot>)";

std::string oneJoint(const std::string& geometry) {
  std::string s = kOneJointUrdf;
  return s.replace(s.find("%GEOMETRY%"), 10, geometry);
}

TEST(RobotModelErrors, MalformedUrdf) {
  const std::string msg =
      errorOf([] { (void)RobotModel::fromUrdfString("<robot name='x'><link name='a'>", {"j"}); });
  EXPECT_NE(msg.find("malformed URDF"), std::string::npos) << msg;
  EXPECT_EQ(msg.find('\n'), std::string::npos);
  const std::string missing =
      errorOf([] { (void)RobotModel::fromUrdfFile("/nonexistent/robot.urdf", {"j"}); });
  EXPECT_NE(missing.find("cannot read URDF file '/nonexistent/robot.urdf'"), std::string::npos);
}

TEST(RobotModelErrors, UnknownJointNamed) {
  const std::string msg = errorOf([] {
    (void)RobotModel::fromUrdfFile(dataFile("panda.urdf"), {"panda_joint1", "elbow_9"});
  });
  EXPECT_NE(msg.find("unknown joint 'elbow_9'"), std::string::npos) << msg;
  const std::string fixed =
      errorOf([] { (void)RobotModel::fromUrdfFile(dataFile("panda.urdf"), {"panda_hand_joint"}); });
  EXPECT_NE(fixed.find("'panda_hand_joint' is a fixed joint"), std::string::npos) << fixed;
  const std::string twice = errorOf([] {
    (void)RobotModel::fromUrdfString(oneJoint(""), {"j1", "j1"});
  });
  EXPECT_NE(twice.find("listed twice"), std::string::npos) << twice;
}

TEST(RobotModelErrors, MissingMeshNamed) {
  const std::string msg = errorOf([] {
    (void)RobotModel::fromUrdfString(
        oneJoint("<collision><geometry><mesh filename=\"meshes/missing.stl\"/></geometry>"
                 "</collision>"),
        {"j1"}, "/tmp/lesplan_no_such_dir");
  });
  EXPECT_NE(msg.find("mesh file '/tmp/lesplan_no_such_dir/meshes/missing.stl' not found"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("link 'arm'"), std::string::npos) << msg;
}

TEST(RobotModel, MeshesAreReadAsVertices) {
  const auto dir = std::filesystem::temp_directory_path() / "lesplan_mesh_test";
  std::filesystem::create_directories(dir);
  {
    std::ofstream obj(dir / "tet.obj");
    obj << "# tetrahedron\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 2 3\nf 1 2 4\nf 1 4 3\n"
           "f 2 3 4\n";
    std::ofstream stl(dir / "tet.stl");
    stl << "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 2 0 0\nvertex 0 2 0\n"
           "endloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 0 0 2\n"
           "vertex 0 2 0\nendloop\nendfacet\nendsolid t\n";
  }
  const auto robot = RobotModel::fromUrdfString(
      oneJoint("<collision><geometry><mesh filename=\"tet.obj\" scale=\"2 2 2\"/></geometry>"
               "</collision><collision><geometry><mesh filename=\"file://" +
               (dir / "tet.stl").string() + "\"/></geometry></collision>"),
      {"j1"}, dir.string());
  const auto& c = robot.links()[1].collisions;
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c[0].type, CollisionPrimitive::Type::kConvexMesh);
  ASSERT_EQ(c[0].vertices.size(), 4u);
  EXPECT_DOUBLE_EQ(c[0].vertices[1].x(), 2.0);
  EXPECT_EQ(c[1].vertices.size(), 4u);  // the distinct vertices of its two triangles
}

TEST(SceneFile, ShelfSceneAsPublished) {
  const Scene shelf = Scene::fromYamlFile(dataFile("shelf.yaml"));
  ASSERT_EQ(shelf.obstacles.size(), 6u);
  EXPECT_EQ(shelf.obstacles[0].shape.size, Eigen::Vector3d(0.6, 1.1, 0.02));
  EXPECT_EQ(shelf.obstacles[3].shape.origin.translation(), Eigen::Vector3d(0.65, 0, 1.4));
  EXPECT_EQ(shelf.obstacles[5].shape.origin.translation(), Eigen::Vector3d(0.65, -0.55, 0.7));
  const std::string bad = errorOf(
      [] { (void)Scene::fromYamlString("obstacles:\n  - {type: cone, centre: [0, 0, 0]}\n"); });
  EXPECT_NE(bad.find("unknown obstacle type 'cone'"), std::string::npos) << bad;
}

}  // namespace
}  // namespace lesplan
