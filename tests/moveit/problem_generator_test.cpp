// `lesplan generate-problems`: the shipped arm sets (tests/data/moveit/arm-sets) regenerate byte
// for byte, every shipped problem loads through the MoveIt readers with a valid start and goal,
// the hand in the scenario's region and a colliding straight segment, and bad input fails with
// status 2 and one line.
#include "bench_lib/problem_generator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "bench_test_util.h"
#include "lesplan/collision/bullet_collision_checker.h"
#include "lesplan/core/goal.h"
#include "lesplan/robot/motion_plan_request.h"
#include "lesplan/robot/moveit_environment.h"
#include "lesplan/robot/robot_world.h"

namespace lesplan::bench {
namespace {

namespace fs = std::filesystem;

const std::string kSets = std::string(LESPLAN_MOVEIT_DATA) + "/arm-sets";
const std::string kUrdf = std::string(LESPLAN_ROBOT_DATA_DIR) + "/panda.urdf";
const std::string kSrdf = std::string(LESPLAN_MOVEIT_DATA) + "/panda.srdf";
constexpr int kShipped = 4;  // problems per shipped scenario

/// The options of the shipped set of `scenario` (see arm-sets/README.md).
ProblemGeneratorOptions shippedOptions(const std::string& scenario) {
  ProblemGeneratorOptions o;
  o.scenario = scenario;
  o.count = kShipped;
  o.seed = 1;
  o.urdf = kUrdf;
  o.srdf = kSrdf;
  return o;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  for (std::size_t end; (end = text.find('\n', begin)) != std::string::npos; begin = end + 1) {
    out.push_back(text.substr(begin, end - begin));
  }
  if (begin < text.size()) out.push_back(text.substr(begin));
  return out;
}

TEST(ProblemGenerator, CommandRegeneratesAShippedSetByteForByte) {
  testing::TempDir dir("generate-problems");
  const std::string out = (dir / "box").string();
  const std::string log = (dir / "log.txt").string();
  ASSERT_EQ(testing::run({LESPLAN_CLI_PATH, "generate-problems", "--scenario", "box", "--count",
                          std::to_string(kShipped), "--seed", "1", "-o", out, "--urdf", kUrdf,
                          "--srdf", kSrdf, "-q"},
                         log),
            0)
      << testing::readFile(log);
  std::vector<std::string> files{"README.md"};
  for (const MoveItProblemFiles& p : listProblemSet(kSets + "/box")) {
    files.push_back(fs::path(p.scene).filename().string());
    files.push_back(fs::path(p.request).filename().string());
  }
  ASSERT_EQ(files.size(), 1u + 2u * kShipped);
  for (const std::string& f : files) {
    const std::string shipped = testing::readFile(fs::path(kSets) / "box" / f);
    ASSERT_FALSE(shipped.empty()) << f;
    EXPECT_EQ(testing::readFile(fs::path(out) / f), shipped) << f;
  }
}

TEST(ProblemGenerator, EveryShippedScenarioIsReproducedAndNeedsPlanning) {
  for (const std::string& scenario : problemScenarios()) {
    SCOPED_TRACE(scenario);
    const ProblemGeneratorOptions o = shippedOptions(scenario);
    const std::vector<GeneratedProblem> problems = generateProblems(o);
    const std::vector<MoveItProblemFiles> files = listProblemSet(kSets + "/" + scenario);
    ASSERT_EQ(files.size(), problems.size());
    for (std::size_t i = 0; i < files.size(); ++i) {
      SCOPED_TRACE(files[i].request);
      const GeneratedProblem& p = problems[i];
      EXPECT_EQ(testing::readFile(files[i].scene), p.sceneYaml);
      EXPECT_EQ(testing::readFile(files[i].request), p.requestYaml);
      MoveItProblemSpec spec;
      spec.urdf = kUrdf;
      spec.srdf = kSrdf;
      spec.scene = files[i].scene;
      spec.request = files[i].request;
      const std::unique_ptr<Environment> env = makeMoveItEnvironment(spec);
      const auto& world = dynamic_cast<const RobotWorld&>(*env->geometry);
      BulletCollisionChecker checker(world, world.resolution());
      const State start = env->problem.start;
      const State goal = env->problem.goal->representative();
      EXPECT_TRUE(checker.isValid(start));
      EXPECT_TRUE(checker.isValid(goal));
      EXPECT_FALSE(checker.isValidMotion(start, goal)) << "the straight segment is free";
      const Eigen::Vector3d hand = world.robot().linkPose(goal, o.hand).translation();
      EXPECT_TRUE(p.goalRegion.contains(hand)) << hand.transpose();
      if (p.hasStartRegion) {
        EXPECT_TRUE(p.startRegion.contains(world.robot().linkPose(start, o.hand).translation()));
      }
      // Round trip: the goal ball is centred on the request's joint positions.
      const State written =
          MotionPlanRequest::fromYamlFile(files[i].request).goalState(world.robot().jointNames());
      EXPECT_LT((written - goal).cwiseAbs().maxCoeff(), 1e-12);
    }
  }
}

TEST(ProblemGenerator, SameSeedSameProblemsOtherSeedOthers) {
  ProblemGeneratorOptions o = shippedOptions("shelf");
  o.count = 2;
  const std::vector<GeneratedProblem> a = generateProblems(o);
  const std::vector<GeneratedProblem> b = generateProblems(o);
  o.seed = 2;
  const std::vector<GeneratedProblem> c = generateProblems(o);
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(a[1].sceneYaml, b[1].sceneYaml);
  EXPECT_EQ(a[1].requestYaml, b[1].requestYaml);
  EXPECT_NE(a[1].requestYaml, c[1].requestYaml);
}

/// Runs the command with `args`; expects status 2 and one line containing `message`.
void expectOneLineError(const std::vector<std::string>& args, const std::string& message) {
  testing::TempDir dir("generate-problems-bad");
  const std::string log = (dir / "log.txt").string();
  std::vector<std::string> argv{LESPLAN_CLI_PATH,
                                "generate-problems",
                                "-o",
                                (dir / "out").string(),
                                "--urdf",
                                kUrdf,
                                "--srdf",
                                kSrdf,
                                "-q"};
  argv.insert(argv.end(), args.begin(), args.end());
  EXPECT_EQ(testing::run(argv, log), 2);
  const std::vector<std::string> text = lines(testing::readFile(log));
  ASSERT_EQ(text.size(), 1u) << testing::readFile(log);
  EXPECT_NE(text[0].find(message), std::string::npos) << text[0];
  EXPECT_FALSE(fs::exists(dir / "out"));
}

TEST(ProblemGenerator, BadInputExitsWithStatusTwoAndOneLine) {
  expectOneLineError({"--scenario", "kitchen", "--count", "3"}, "unknown scenario 'kitchen'");
  expectOneLineError({"--scenario", "shelf", "--count", "0"}, "--count must be >= 1");
  expectOneLineError({"--scenario", "shelf", "--count", "1", "--hand", "no_such_link"},
                     "no_such_link");
  // The base link's origin never enters a shelf compartment: the caps end the search.
  expectOneLineError({"--scenario", "shelf", "--count", "1", "--hand", "panda_link0",
                      "--max-scenes", "2", "--max-state-draws", "200"},
                     "scenario 'shelf': problem 0001: no valid start and goal in 2 scenes");
}

}  // namespace
}  // namespace lesplan::bench
