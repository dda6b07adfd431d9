// `lesplan plan` on a MoveIt request whose goal is a pose (position and orientation constraints):
// connect, lean-connect and extend reach a state whose hand meets the constraints (checked here
// by hand from the URDF's kinematics); a sphere region with XYZ Euler tolerances too; and the
// errors of unsupported or bad constraints exit 2 with one line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "lesplan/robot/inverse_kinematics.h"
#include "test_util.h"

namespace lesplan {
namespace {

namespace fs = std::filesystem;

/// A path in the temporary directory, unique to this process.
fs::path tempPath(const std::string& name) {
  return fs::temp_directory_path() /
         ("lesplan-pose-goal-" + std::to_string(::getpid()) + "-" + name);
}
const std::string kData = LESPLAN_MOVEIT_DATA;
const std::string kRequest = kData + "/pose-goal/request0001.yaml";

std::string planCommand(const std::string& request, const std::string& growth,
                        const std::string& out) {
  return testing::shellWord(LESPLAN_CLI_PATH) + " plan --urdf " +
         testing::shellWord(std::string(LESPLAN_ROBOT_DATA_DIR) + "/panda.urdf") + " --srdf " +
         testing::shellWord(kData + "/panda.srdf") + " --group panda_arm --scene " +
         testing::shellWord(kData + "/scene0001.yaml") + " --request " +
         testing::shellWord(request) + " --growth " + growth +
         " --processing rrt --iterations 40 --time 60 --seed 2 --quiet" +
         (out.empty() ? "" : " --out " + testing::shellWord(out));
}

/// The last state of path.csv in `dir`.
State lastPathState(const fs::path& dir) {
  std::istringstream in(testing::readTextFile(dir / "path.csv"));
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  std::vector<double> v;
  std::stringstream row(last);
  for (std::string cell; std::getline(row, cell, ',');) v.push_back(std::stod(cell));
  return Eigen::Map<const State>(v.data(), static_cast<Eigen::Index>(v.size()));
}

RobotModel panda() {
  return RobotModel::fromUrdfFile(std::string(LESPLAN_ROBOT_DATA_DIR) + "/panda.urdf",
                                  {"panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4",
                                   "panda_joint5", "panda_joint6", "panda_joint7"});
}

/// The request's target: the hand's point 0.1 m along z in a 2 cm box at `centre`, the hand's
/// rotation within 0.05 rad per rotation-vector axis of `desired`.
const Eigen::Vector3d kCentre(0.2180, -0.5606, 0.2092);
const Eigen::Quaterniond kDesired(0, 0.825448, -0.564478, 0);  // (w, x, y, z)

TEST(PoseGoalCli, EveryGrowthReachesThePose) {
  const RobotModel m = panda();
  const KinematicChain hand(m, "panda_hand");
  for (const std::string growth : {"connect", "lean-connect", "extend"}) {
    const fs::path dir = tempPath(growth);
    fs::remove_all(dir);
    const auto r = testing::runCommand(planCommand(kRequest, growth, dir.string()));
    ASSERT_EQ(r.status, 0) << growth << ": " << r.output;
    const State q = lastPathState(dir);
    ASSERT_EQ(q.size(), 7) << growth;
    const Eigen::Isometry3d pose = hand.pose(q);
    const Eigen::Vector3d point = pose * Eigen::Vector3d(0, 0, 0.1);
    EXPECT_LE((point - kCentre).cwiseAbs().maxCoeff(), 0.01) << growth;
    const Eigen::AngleAxisd diff(kDesired.normalized().toRotationMatrix().transpose() *
                                 pose.linear());
    EXPECT_LE((diff.angle() * diff.axis()).cwiseAbs().maxCoeff(), 0.05) << growth;
    fs::remove_all(dir);
  }
}

/// The request with `from` replaced by `to`, written to a temporary file.
std::string edited(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = testing::readTextFile(kRequest);
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const fs::path path = tempPath(name + ".yaml");
  testing::writeFile(path, text);
  return path.string();
}

TEST(PoseGoalCli, SphereRegionWithEulerTolerances) {
  std::string request =
      edited("sphere", "            - type: 1\n              dimensions: [0.02, 0.02, 0.02]",
             "            - type: 2\n              dimensions: [0.01]");
  std::string text = testing::readTextFile(request);
  const std::string rv = "parameterization: 1";
  text.replace(text.find(rv), rv.size(), "parameterization: 0");
  testing::writeFile(request, text);
  const fs::path dir = tempPath("sphere");
  fs::remove_all(dir);
  const auto r = testing::runCommand(planCommand(request, "connect", dir.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const RobotModel m = panda();
  const Eigen::Isometry3d pose = KinematicChain(m, "panda_hand").pose(lastPathState(dir));
  EXPECT_LE((pose * Eigen::Vector3d(0, 0, 0.1) - kCentre).norm(), 0.01);
  fs::remove_all(dir);
  fs::remove(request);
}

TEST(PoseGoalCli, MeshRegionIsTheConvexHullOfItsVertices) {
  // The request's 2 cm box as a shape_msgs/Mesh: its 8 corners, 12 triangles (MoveIt decides a
  // mesh region by the convex hull of its vertices, bodies::ConvexMesh), posed by mesh_poses.
  std::string corners, triangles;
  for (int i = 0; i < 8; ++i) {
    corners += std::string(i ? ", " : "") + "{x: " + ((i & 1) ? "0.01" : "-0.01") +
               ", y: " + ((i & 2) ? "0.01" : "-0.01") + ", z: " + ((i & 4) ? "0.01" : "-0.01") +
               "}";
  }
  for (const char* t :
       {"[0, 1, 3]", "[0, 3, 2]", "[4, 5, 7]", "[4, 7, 6]", "[0, 1, 5]", "[0, 5, 4]", "[2, 3, 7]",
        "[2, 7, 6]", "[0, 2, 6]", "[0, 6, 4]", "[1, 3, 7]", "[1, 7, 5]"}) {
    triangles += std::string(triangles.empty() ? "" : ", ") + t;
  }
  std::string request =
      edited("mesh",
             "          primitives:\n            - type: 1\n              dimensions: [0.02, 0.02, "
             "0.02]\n          primitive_poses:",
             "          primitives: []\n          primitive_poses: []\n          mesh_poses:");
  std::string text = testing::readTextFile(request);
  const std::string none = "          meshes: []\n          mesh_poses: []";
  text.replace(text.find(none), none.size(),
               "          meshes: [{vertices: [" + corners + "], triangles: [" + triangles + "]}]");
  testing::writeFile(request, text);
  const fs::path dir = tempPath("mesh");
  fs::remove_all(dir);
  const auto r = testing::runCommand(planCommand(request, "connect", dir.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const RobotModel m = panda();
  const Eigen::Isometry3d pose = KinematicChain(m, "panda_hand").pose(lastPathState(dir));
  EXPECT_LE((pose * Eigen::Vector3d(0, 0, 0.1) - kCentre).cwiseAbs().maxCoeff(), 0.01 + 1e-9);
  fs::remove_all(dir);
  fs::remove(request);
}

TEST(PoseGoalCli, BadConstraintsExitTwoWithOneLine) {
  const std::vector<std::pair<std::string, std::pair<std::string, std::string>>> cases = {
      {"a mesh needs at least 4 distinct vertices for a convex hull, got 3",
       {"          meshes: []\n          mesh_poses: []",
        "          meshes: [{vertices: [{x: 0, y: 0, z: 0}, {x: 1, y: 0, z: 0}, "
        "{x: 0, y: 1, z: 0}], triangles: [{vertex_indices: [0, 1, 2]}]}]\n"
        "          mesh_poses: [{position: {x: 0, y: 0, z: 0}, orientation: {w: 1}}]"}},
      {"mesh_poses: expected a list of 1 poses",
       {"          meshes: []",
        "          meshes: [{vertices: [{x: 0, y: 0, z: 0}, {x: 1, y: 0, z: 0}, "
        "{x: 0, y: 1, z: 0}, {x: 0, y: 0, z: 1}], triangles: [[0, 1, 2], [0, 1, 3]]}]"}},
      {"position_constraints[0].weight: must be finite and > 0",
       {"        weight: 1\n    orientation", "        weight: 0\n    orientation"}},
      {"unknown frame 'wrold': not a frame fixed to the robot's root; did you mean 'world'?",
       {"          frame_id: world\n        link_name: panda_hand\n        target",
        "          frame_id: wrold\n        link_name: panda_hand\n        target"}},
      {"unknown link 'panda_hnd'",
       {"link_name: panda_hand\n        target", "link_name: panda_hnd\n        target"}},
      {"cone regions are not supported",
       {"            - type: 1\n              dimensions: [0.02, 0.02, 0.02]",
        "            - type: 4\n              dimensions: [0.02, 0.02]"}},
      {"unknown parameterization 2", {"parameterization: 1", "parameterization: 2"}},
      {"no configuration within the joint limits meets the constraints",
       {"                x: 0.2180", "                x: 3.2180"}},
      {"position_constraints together with joint_constraints are not supported",
       {"    joint_constraints: []",
        "    joint_constraints: [{joint_name: panda_joint1, position: 0}]"}},
  };
  int k = 0;
  for (const auto& [message, edit] : cases) {
    const std::string request = edited("bad" + std::to_string(k++), edit.first, edit.second);
    const auto r = testing::runCommand(planCommand(request, "connect", ""));
    EXPECT_EQ(r.status, 2) << message << ": " << r.output;
    EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
    EXPECT_NE(r.output.find(message), std::string::npos) << r.output;
    fs::remove(request);
  }
}

/// `lesplan plan --goal-pose` on the Panda in the bookshelf scene (start: the scene's
/// robot_state) with `extra` flags.
std::string goalPoseCommand(const std::string& extra, const std::string& out) {
  return testing::shellWord(LESPLAN_CLI_PATH) + " plan --urdf " +
         testing::shellWord(std::string(LESPLAN_ROBOT_DATA_DIR) + "/panda.urdf") + " --srdf " +
         testing::shellWord(kData + "/panda.srdf") + " --group panda_arm --scene " +
         testing::shellWord(kData + "/scene0001.yaml") + " --growth connect" +
         " --processing rrt --iterations 40 --time 60 --seed 2 --quiet " + extra +
         (out.empty() ? "" : " --out " + testing::shellWord(out));
}

TEST(PoseGoalCli, GoalPoseFlag) {
  const fs::path dir = tempPath("flag");
  fs::remove_all(dir);
  const auto r = testing::runCommand(
      goalPoseCommand("--goal-pose panda_hand 0.218 -0.5606 0.3092 0.825448 -0.564478 0 0 "
                      "--position-tolerance 0.005 --orientation-tolerance 0.02",
                      dir.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const RobotModel m = panda();
  const Eigen::Isometry3d pose = KinematicChain(m, "panda_hand").pose(lastPathState(dir));
  EXPECT_LE((pose.translation() - Eigen::Vector3d(0.218, -0.5606, 0.3092)).norm(), 0.005);
  EXPECT_LE(Eigen::AngleAxisd(kDesired.normalized().toRotationMatrix().transpose() * pose.linear())
                .angle(),
            0.06);  // three XYZ Euler angles within 0.02 each
  fs::remove_all(dir);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--goal-pose panda_hand 0.2 -0.5 x 0 0 0 1", "--goal-pose: 'x' is not a finite number"},
      {"--goal-pose panda_hand 0.2 -0.5 0.3 0 0 0 0", "--goal-pose: the quaternion is zero"},
      {"--goal-pose panda_hnd 0.2 -0.5 0.3 0 0 0 1",
       "unknown link 'panda_hnd' of robot 'panda'; did you mean 'panda_hand'?"},
      {"--position-tolerance 0.01",
       "--position-tolerance and --orientation-tolerance need "
       "--goal-pose"},
      {"--goal-pose panda_hand 0.2 -0.5 0.3 0 0 0 1 --orientation-tolerance -1",
       "--orientation-tolerance must be finite and > 0"},
  };
  for (const auto& [flags, message] : cases) {
    const auto bad = testing::runCommand(goalPoseCommand(flags, ""));
    EXPECT_EQ(bad.status, 2) << flags << ": " << bad.output;
    EXPECT_NE(bad.output.find(message), std::string::npos) << bad.output;
  }
}

// The same pose as a `type: moveit` file's goal_pose key (an experiment's environment): the plan
// reaches it as with --goal-pose; bad values name the key and exit 2.
TEST(PoseGoalCli, GoalPoseKeyOfAnEnvironmentFile) {
  const std::string head = "type: moveit\nurdf: " + std::string(LESPLAN_ROBOT_DATA_DIR) +
                           "/panda.urdf\nsrdf: " + kData + "/panda.srdf\ngroup: panda_arm\n" +
                           "scene: " + kData + "/scene0001.yaml\n";
  const auto envFile = [&](const std::string& name, const std::string& goal) {
    const fs::path path = tempPath(name + ".yaml");
    testing::writeFile(path, head + goal);
    return path;
  };
  const fs::path file =
      envFile("env-pose",
              "goal_pose: {link: panda_hand, pose: [0.218, -0.5606, 0.3092, 0.825448, -0.564478, "
              "0, 0], position_tolerance: 0.005, orientation_tolerance: 0.02}\n");
  const fs::path dir = tempPath("env-pose");
  fs::remove_all(dir);
  const std::string plan = testing::shellWord(LESPLAN_CLI_PATH) + " plan --env-file ";
  const std::string flags =
      " --growth connect --processing rrt --iterations 40 --time 60 "
      "--seed 2 --quiet";
  const auto r = testing::runCommand(plan + testing::shellWord(file.string()) + flags + " --out " +
                                     testing::shellWord(dir.string()));
  ASSERT_EQ(r.status, 0) << r.output;
  const RobotModel m = panda();
  const Eigen::Isometry3d pose = KinematicChain(m, "panda_hand").pose(lastPathState(dir));
  EXPECT_LE((pose.translation() - Eigen::Vector3d(0.218, -0.5606, 0.3092)).norm(), 0.005);
  fs::remove_all(dir);
  fs::remove(file);
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"goal_pose: {link: panda_hand, pose: [0, 0, 0, 0, 0, 0, 0]}\n",
       "goal_pose.pose: the quaternion is zero"},
      {"goal_pose: {link: panda_hand, pose: [0.2, -0.5, 0.3, 0, 0, 1]}\n", "goal_pose.pose"},
      {"goal_pose: {link: panda_hand, pose: [0.2, -0.5, 0.3, 0, 0, 0, 1], "
       "position_tolerance: 0}\n",
       "goal_pose.position_tolerance must be finite and > 0"},
      {"goal_pose: {link: panda_hand, pos: [0.2, -0.5, 0.3, 0, 0, 0, 1]}\n", "pos"},
  };
  int k = 0;
  for (const auto& [goal, message] : cases) {
    const fs::path bad = envFile("env-bad" + std::to_string(k++), goal);
    const auto e = testing::runCommand(plan + testing::shellWord(bad.string()) + flags);
    EXPECT_EQ(e.status, 2) << goal << ": " << e.output;
    EXPECT_EQ(std::count(e.output.begin(), e.output.end(), '\n'), 1) << e.output;
    EXPECT_NE(e.output.find(message), std::string::npos) << e.output;
    fs::remove(bad);
  }
}

TEST(PoseGoalCli, GeneratedPoseProblemsPlan) {
  const fs::path dir = tempPath("generated");
  fs::remove_all(dir);
  const std::string urdf = std::string(LESPLAN_ROBOT_DATA_DIR) + "/panda.urdf";
  const auto g = testing::runCommand(
      testing::shellWord(LESPLAN_CLI_PATH) +
      " generate-problems --scenario table-pick --count 1 --seed 1 --goal pose -q --urdf " +
      testing::shellWord(urdf) + " --srdf " + testing::shellWord(kData + "/panda.srdf") + " -o " +
      testing::shellWord(dir.string()));
  ASSERT_EQ(g.status, 0) << g.output;
  const std::string request = testing::readTextFile(dir / "request0001.yaml");
  EXPECT_NE(request.find("--goal pose"), std::string::npos);
  EXPECT_NE(request.find("position_constraints:\n      - {header: {frame_id: world}, link_name: "
                         "panda_hand"),
            std::string::npos)
      << request;
  const auto r = testing::runCommand(
      testing::shellWord(LESPLAN_CLI_PATH) + " plan --urdf " + testing::shellWord(urdf) +
      " --srdf " + testing::shellWord(kData + "/panda.srdf") + " --scene " +
      testing::shellWord((dir / "scene0001.yaml").string()) + " --request " +
      testing::shellWord((dir / "request0001.yaml").string()) +
      " --growth connect --processing rrt --iterations 40 --time 60 --seed 1 --quiet");
  EXPECT_EQ(r.status, 0) << r.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace lesplan
