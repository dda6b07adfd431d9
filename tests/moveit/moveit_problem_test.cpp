// MoveIt problems as the field writes them, planned by lesplan: the same scene read from MoveIt's
// PlanningScene YAML and from lesplan's scene YAML gives the same Bullet answers; a moveit
// environment (URDF + SRDF + scene + request) takes its start, goal, held joints and allowed
// collisions from the files and plans.
#include <gtest/gtest.h>

#include <filesystem>

#include "bench_test_util.h"
#include "lesplan/collision/bullet_collision_checker.h"
#include "lesplan/lesplan.h"
#include "lesplan/robot/allowed_collision_matrix.h"
#include "lesplan/robot/moveit_environment.h"
#include "lesplan/robot/moveit_scene.h"
#include "lesplan/robot/robot_world.h"

namespace lesplan {
namespace {

const std::string kData = LESPLAN_MOVEIT_DATA;
const std::string kRobot = LESPLAN_ROBOT_DATA_DIR;
const std::vector<std::string> kArm = {"panda_joint1", "panda_joint2", "panda_joint3",
                                       "panda_joint4", "panda_joint5", "panda_joint6",
                                       "panda_joint7"};

RobotModel panda() { return RobotModel::fromUrdfFile(kRobot + "/panda.urdf", kArm); }

std::unique_ptr<BulletCollisionChecker> checker(Scene scene) {
  RobotModel robot = panda();
  AllowedCollisionMatrix acm = adjacentLinkPairs(robot);
  static std::vector<std::unique_ptr<RobotWorld>> worlds;  // the checkers borrow them
  worlds.push_back(
      std::make_unique<RobotWorld>(std::move(robot), std::move(scene), 0.0, 0.01, std::move(acm)));
  return std::make_unique<BulletCollisionChecker>(*worlds.back(), 0.01);
}

TEST(MoveItScene, SameAnswersAsTheSameSceneInLesplansFormatOnRandomStates) {
  const RobotModel robot = panda();
  const MoveItScene moveit =
      MoveItScene::fromYamlFile(kData + "/equivalence/scene_moveit.yaml", robot);
  const Scene lesplan = Scene::fromYamlFile(kData + "/equivalence/scene_lesplan.yaml");
  ASSERT_EQ(moveit.scene.obstacles.size(), lesplan.obstacles.size());
  auto a = checker(moveit.scene);
  auto b = checker(lesplan);
  Rng rng(2024);
  State q(robot.dof());
  int valid = 0, disagreements = 0;
  const int n = 10000;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < robot.dof(); ++j) {
      q[j] = robot.lower()[j] + rng.uniform01() * (robot.upper()[j] - robot.lower()[j]);
    }
    const bool va = a->isValid(q);
    disagreements += va != b->isValid(q);
    valid += va;
  }
  EXPECT_EQ(disagreements, 0);
  // The scene matters: both outcomes are common.
  EXPECT_GT(valid, n / 20);
  EXPECT_LT(valid, n - n / 20);
}

std::unique_ptr<Environment> problem(const std::string& id) {
  MoveItProblemSpec spec;
  spec.urdf = kRobot + "/panda.urdf";
  spec.srdf = kData + "/panda.srdf";
  spec.scene = kData + "/problems/scene" + id + ".yaml";
  spec.request = kData + "/problems/request" + id + ".yaml";
  spec.eta = 1.2;
  return makeMoveItEnvironment(spec);
}

TEST(MoveItEnvironment, StartGoalAndJointsComeFromTheRequest) {
  const auto env = problem("0001");
  EXPECT_EQ(env->name, "request0001");
  ASSERT_EQ(env->problem.space.dimension(), 7);
  EXPECT_EQ(env->geometry->coordinateNames(), kArm);
  const State start = (State(7) << 1.794, -1.761, -2.144, -1.568, -0.805, 2.537, 0.808).finished();
  EXPECT_EQ(env->problem.start, start);
  const State goal = (State(7) << 1.817, 1.762, -1.196, -1.676, 1.639, 1.871, 0.926).finished();
  // Every joint is constrained (+-0.001): the goal is the largest ball inside the box.
  EXPECT_TRUE(env->problem.goal->isPointGoal());
  EXPECT_LT((env->problem.goal->representative() - goal).norm(), 1e-12);
  EXPECT_TRUE(env->problem.goal->isSatisfied(goal));
  State corner = goal;
  corner.array() += 0.0009;  // inside the box, outside the inscribed ball
  EXPECT_FALSE(env->problem.goal->isSatisfied(corner));
  EXPECT_EQ(env->defaultCollision, "bullet");
}

TEST(MoveItEnvironment, PlansWithBullet) {
  const auto env = problem("0001");
  PipelineSpec spec;
  spec.sampler = {"informed", {}};
  spec.seed = 3;
  auto planner = buildPlanner(builtinRegistries(), *env, spec);
  Termination t;
  t.iterations = 20000;
  t.seconds = 60;
  t.targetCost = 1e9;  // the first solution
  planner->run(t);
  ASSERT_TRUE(planner->stats().bestCost < kInfinity);
  const std::vector<State> path = planner->solutionPath();
  EXPECT_EQ(path.front(), env->problem.start);
  EXPECT_TRUE(env->problem.goal->isSatisfied(path.back()));
}

int runCli(const std::vector<std::string>& args, const std::string& log) {
  std::vector<std::string> argv{LESPLAN_CLI_PATH};
  argv.insert(argv.end(), args.begin(), args.end());
  return lesplan::bench::testing::run(argv, log);
}

TEST(MoveItEnvironment, CommandLineWritesATrajectoryMoveItLoads) {
  lesplan::bench::testing::TempDir dir("moveit-cli");
  const std::string log = (dir / "log.txt").string();
  const int rc = runCli(
      {"plan", "--urdf", kRobot + "/panda.urdf", "--srdf", kData + "/panda.srdf", "--scene",
       kData + "/problems/scene0002.yaml", "--request", kData + "/problems/request0002.yaml",
       "--eta", "1.2", "--time", "30", "--target-cost", "1e9", "--out", (dir / "out").string()},
      log);
  ASSERT_EQ(rc, 0) << lesplan::bench::testing::readFile(log);
  const std::string trajectory = lesplan::bench::testing::readFile(dir / "out/trajectory.yaml");
  EXPECT_NE(trajectory.find("joint_names: [panda_joint1, panda_joint2"), std::string::npos);
  EXPECT_NE(trajectory.find("    - positions: [1.79"), std::string::npos) << trajectory;
  const std::string path = lesplan::bench::testing::readFile(dir / "out/path.csv");
  EXPECT_EQ(path.substr(0, path.find('\n')),
            "panda_joint1,panda_joint2,panda_joint3,panda_joint4,panda_joint5,panda_joint6,"
            "panda_joint7");
}

/// Runs `lesplan plan` on the Panda with the given scene and request texts (empty: the fixture
/// problem's file); returns the output, which must be one line, with status 2.
std::string badPlan(const std::string& scene, const std::string& request) {
  lesplan::bench::testing::TempDir dir("moveit-bad");
  std::string scenePath = kData + "/problems/scene0001.yaml";
  std::string requestPath = kData + "/problems/request0001.yaml";
  if (!scene.empty()) {
    scenePath = (dir / "scene.yaml").string();
    lesplan::bench::testing::writeFile(scenePath, scene);
  }
  if (!request.empty()) {
    requestPath = (dir / "request.yaml").string();
    lesplan::bench::testing::writeFile(requestPath, request);
  }
  const std::string log = (dir / "log.txt").string();
  const int rc = runCli({"plan", "--urdf", kRobot + "/panda.urdf", "--srdf", kData + "/panda.srdf",
                         "--scene", scenePath, "--request", requestPath},
                        log);
  const std::string text = lesplan::bench::testing::readFile(log);
  EXPECT_EQ(rc, 2) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  return text;
}

const std::string kStart =
    "group_name: panda_arm\nstart_state: {joint_state: {name: [panda_joint1, panda_joint2, "
    "panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7], position: [1.794, "
    "-1.761, -2.144, -1.568, -0.805, 2.537, 0.808]}}\n";

TEST(MoveItEnvironment, BadInputIsOneLineAndStatusTwo) {
  EXPECT_NE(badPlan("", kStart + "goal_constraints:\n  - joint_constraints: [{joint_name: "
                                 "panda_joint9, position: 1}]\n")
                .find("panda_joint9"),
            std::string::npos);
  EXPECT_NE(badPlan("", kStart + "goal_constraints:\n  - joint_constraints: [{joint_name: "
                                 "panda_joint1, position: 1}]\n    position_constraints: "
                                 "[{link_name: panda_hand}]\n")
                .find("position_constraints"),
            std::string::npos);
  EXPECT_NE(badPlan("world:\n  collision_objects:\n    - id: box\n      header: {frame_id: "
                    "panda_link0}\n      primitives: [{type: box, dimensions: [0.1, 0.1, 0.1]}]\n"
                    "      primitive_poses: [{position: [1, 1, 1], orientation: [0, 0, 0, 0]}]\n",
                    "")
                .find("quaternion"),
            std::string::npos);
  EXPECT_NE(badPlan("world:\n  collision_objects:\n    - id: box\n      header: {frame_id: "
                    "no_such_frame}\n      primitives: [{type: sphere, dimensions: [0.1]}]\n"
                    "      primitive_poses: [{position: [1, 1, 1], orientation: [0, 0, 0, 1]}]\n",
                    "")
                .find("no_such_frame"),
            std::string::npos);
}

}  // namespace
}  // namespace lesplan
