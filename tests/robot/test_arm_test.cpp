// The fixture package end to end: its environment file (package_paths, a package:// URDF) loads,
// the Bullet backend checks it, and `lesplan plan --env-file` plans on it; an unresolvable
// package makes `lesplan plan` exit with status 2 and a one-line error.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <sstream>

#include "lesplan/collision/bullet_collision_checker.h"
#include "lesplan/robot/register_robot_environments.h"
#include "lesplan/robot/robot_world.h"
#include "robot_test_util.h"

namespace lesplan {
namespace {

namespace fs = std::filesystem;
using testing::ScopedEnv;
using testing::TempDir;

std::string envFile() { return (testing::testDataDir() / "lesplan_test_arm_env.yaml").string(); }

/// Runs `lesplan <args>`.
testing::CommandResult runCli(const std::string& args) {
  return testing::runCommand(std::string(LESPLAN_CLI_PATH) + " " + args);
}

TEST(TestArm, EnvironmentFileLoadsWithBullet) {
  const ScopedEnv ros("ROS_PACKAGE_PATH", std::nullopt);
  const auto env = loadRobotEnvironmentFile(envFile());
  EXPECT_EQ(env->name, "lesplan-test-arm");
  EXPECT_EQ(env->problem.space.dimension(), 3);
  const auto& world = dynamic_cast<const RobotWorld&>(*env->geometry);
  EXPECT_EQ(world.robot().links()[4].collisions.size(), 2u);
  BulletCollisionChecker checker(world, world.resolution());
  EXPECT_TRUE(checker.isValid(env->problem.start));
  State upright = State::Zero(3);
  EXPECT_TRUE(checker.isValid(upright));
  // Reaching straight into the post.
  State intoPost(3);
  intoPost << 0.0, 0.9, 0.6;
  EXPECT_FALSE(checker.isValid(intoPost));
}

TEST(TestArm, LesplanPlanFindsAPath) {
  TempDir tmp("test_arm_plan");
  const ScopedEnv ros("ROS_PACKAGE_PATH", std::nullopt);
  const testing::CommandResult r =
      runCli("plan --env-file " + envFile() + " --time 10 --iterations 3000 --seed 1 --out " +
             tmp.path().string());
  ASSERT_EQ(r.status, 0) << r.output;
  std::ifstream path(tmp / "path.csv");
  ASSERT_TRUE(path) << r.output;
  int lines = 0;
  for (std::string line; std::getline(path, line);) lines += line.empty() ? 0 : 1;
  EXPECT_GE(lines, 3) << "no solution path (header plus at least 2 states): " << r.output;
}

TEST(TestArm, UnresolvablePackageExitsWithStatus2) {
  TempDir tmp("test_arm_unresolved");
  const ScopedEnv ros("ROS_PACKAGE_PATH", std::nullopt);
  const ScopedEnv ament("AMENT_PREFIX_PATH", std::nullopt);
  std::ifstream in(envFile());
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = text.str();
  yaml.replace(yaml.find("package_paths: [.]"), 18, "package_paths: [empty]");
  fs::create_directories(tmp / "empty");
  const std::string file = (tmp / "env.yaml").string();
  testing::writeFile(file, yaml);
  const testing::CommandResult r = runCli("plan --quiet --env-file " + file + " --iterations 10");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find("package 'lesplan_test_description' not found"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find((tmp / "empty").string()), std::string::npos) << r.output;
  ASSERT_FALSE(r.output.empty());
  EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << r.output;
}

}  // namespace
}  // namespace lesplan
