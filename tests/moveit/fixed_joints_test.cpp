// MotionBenchMaker-style problems whose start states give values of joints the URDF declares
// fixed (tests/data/moveit/fixed-fingers: VAMP's Panda URDFs fix the fingers, the problems name
// them): the values are ignored and listed (Environment::ignoredJoints, summary.json, one warning
// line), --strict makes them an error, a joint the URDF does not have is an error; a problem set
// with a start in collision runs its other problems and records that one as invalid.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "bench_lib/benchmark_database.h"
#include "bench_test_util.h"
#include "lesplan/robot/moveit_environment.h"

namespace lesplan::bench {
namespace {

const std::string kFixture = std::string(LESPLAN_MOVEIT_DATA) + "/fixed-fingers";
const std::vector<std::string> kFingers = {"panda_finger_joint1", "panda_finger_joint2"};

MoveItProblemSpec problem(const std::string& id) {
  MoveItProblemSpec spec;
  spec.urdf = kFixture + "/arm.urdf";
  spec.srdf = kFixture + "/arm.srdf";
  spec.group = "panda_arm";
  spec.scene = kFixture + "/set/scene" + id + ".yaml";
  spec.request = kFixture + "/set/request" + id + ".yaml";
  return spec;
}

template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

/// The lines of `text` that contain `what`.
std::size_t linesWith(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    n += text.substr(begin, end - begin).find(what) != std::string::npos;
    begin = end + 1;
  }
  return n;
}

TEST(FixedJoints, StartStateValuesOfFixedJointsAreIgnoredAndListed) {
  const std::unique_ptr<Environment> env = makeMoveItEnvironment(problem("0001"));
  EXPECT_EQ(env->ignoredJoints, kFingers);
  EXPECT_EQ(env->problem.space.dimension(), 2);
  EXPECT_EQ(env->problem.start[0], 1.5);
  EXPECT_EQ(env->problem.start[1], 0.0);
}

TEST(FixedJoints, StrictMakesThemAnError) {
  MoveItProblemSpec spec = problem("0001");
  spec.strict = true;
  const std::string e = errorOf([&] { (void)makeMoveItEnvironment(spec); });
  EXPECT_NE(e.find("scene0001.yaml: robot_state.joint_state: values of joints the URDF declares "
                   "fixed: 'panda_finger_joint1', 'panda_finger_joint2'"),
            std::string::npos)
      << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

TEST(FixedJoints, AJointTheUrdfDoesNotHaveIsAnErrorNamingItAndTheFile) {
  MoveItProblemSpec spec = problem("0001");
  spec.request = kFixture + "/unknown-joint-request.yaml";
  const std::string e = errorOf([&] { (void)makeMoveItEnvironment(spec); });
  EXPECT_NE(e.find("unknown-joint-request.yaml: start_state.joint_state: unknown joint "
                   "'panda_joint9' (robot 'panda' has no joint of that name)"),
            std::string::npos)
      << e;
  EXPECT_EQ(e.find('\n'), std::string::npos) << e;
}

/// `lesplan plan` on problem `id` of the set, with `request` instead of its request when given.
std::vector<std::string> planCommand(const std::string& id, const std::string& request = "") {
  const MoveItProblemSpec p = problem(id);
  return {LESPLAN_CLI_PATH, "plan",  "--urdf",    p.urdf,
          "--srdf",         p.srdf,  "--group",   p.group,
          "--scene",        p.scene, "--request", request.empty() ? p.request : request,
          "--time",         "0.5",   "--seed",    "1",
          "--quiet"};
}

TEST(FixedJointsCli, PlanWarnsOnceAndSummaryListsThem) {
  testing::TempDir dir("fixed-joints-plan");
  std::vector<std::string> cmd = planCommand("0001");
  cmd.insert(cmd.end(), {"--out", (dir / "out").string()});
  const std::string log = (dir / "log.txt").string();
  const int status = testing::run(cmd, log);
  EXPECT_TRUE(status == 0 || status == 1) << testing::readFile(log);  // 1: no path in 0.5 s
  const std::string out = testing::readFile(log);
  EXPECT_EQ(linesWith(out, "fixed joints"), 1u) << out;  // besides the trajectory's warnings
  EXPECT_NE(out.find("lesplan: warning: ignored the start state's values of fixed joints "
                     "'panda_finger_joint1', 'panda_finger_joint2' (" +
                     kFixture + "/set/request0001.yaml)"),
            std::string::npos)
      << out;
  const nlohmann::json summary = nlohmann::json::parse(testing::readFile(dir / "out/summary.json"));
  EXPECT_EQ(summary.at("ignored_joints"), nlohmann::json(kFingers));
}

TEST(FixedJointsCli, SummaryListsNoneForOtherEnvironments) {
  testing::TempDir dir("fixed-joints-none");
  const std::string log = (dir / "log.txt").string();
  ASSERT_EQ(testing::run({LESPLAN_CLI_PATH, "plan", "--env", "potential-2d", "--iterations", "200",
                          "--quiet", "--out", (dir / "out").string()},
                         log),
            0)
      << testing::readFile(log);
  const nlohmann::json summary = nlohmann::json::parse(testing::readFile(dir / "out/summary.json"));
  EXPECT_EQ(summary.at("ignored_joints"), nlohmann::json::array());
}

TEST(FixedJointsCli, StrictAndUnknownJointsExitTwoWithOneLine) {
  testing::TempDir dir("fixed-joints-strict");
  const std::string log = (dir / "log.txt").string();
  std::vector<std::string> strict = planCommand("0001");
  strict.push_back("--strict");
  EXPECT_EQ(testing::run(strict, log), 2);
  std::string out = testing::readFile(log);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  EXPECT_NE(out.find("'panda_finger_joint1', 'panda_finger_joint2'"), std::string::npos) << out;

  const std::string log2 = (dir / "log2.txt").string();  // run() appends to its log
  EXPECT_EQ(testing::run(planCommand("0001", kFixture + "/unknown-joint-request.yaml"), log2), 2);
  out = testing::readFile(log2);
  EXPECT_EQ(std::count(out.begin(), out.end(), '\n'), 1) << out;
  EXPECT_NE(out.find("unknown-joint-request.yaml: start_state.joint_state: unknown joint "
                     "'panda_joint9'"),
            std::string::npos)
      << out;
}

/// An experiment over the fixture's problem set (problem 0002's start is in collision).
std::filesystem::path writeSetExperiment(const testing::TempDir& dir, const std::string& extra) {
  const std::filesystem::path file = dir / "set.yaml";
  testing::writeFile(file, "name: fingers\ntime: 0.5\ntrials: 1\nseed: 1\n" + extra +
                               "environments:\n  - {name: box, problem_set: " + kFixture +
                               "/set, moveit: " + kFixture +
                               "/arm.yaml}\npipelines:\n  - {name: informed, sampler: informed}\n");
  return file;
}

TEST(FixedJointsBench, AProblemWithItsStartInCollisionIsRecordedInvalidAndTheRestRuns) {
  testing::TempDir dir("fixed-joints-bench");
  const std::string db = (dir / "set.db").string();
  const std::string log = (dir / "log.txt").string();
  ASSERT_EQ(testing::run({LESPLAN_CLI_PATH, "bench", writeSetExperiment(dir, "").string(), "--db",
                          db, "-j", "2", "--quiet"},
                         log),
            0)
      << testing::readFile(log);
  const std::string out = testing::readFile(log);
  EXPECT_EQ(linesWith(out, "ignored the start state's values of fixed joints"), 1u) << out;
  EXPECT_NE(out.find("lesplan: warning: problem set 'box': ignored the start state's values of "
                     "fixed joints 'panda_finger_joint1', 'panda_finger_joint2' (3 of 3 problems)"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("lesplan: warning: problem set 'box': 1 of 3 problems invalid, not run "
                     "(0002; first: "),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("start state is in collision"), std::string::npos) << out;

  BenchmarkDatabase d(db, false);
  EXPECT_EQ(testing::count(d.connection(), "SELECT COUNT(*) FROM experiments"), 3);
  EXPECT_EQ(
      testing::count(d.connection(), "SELECT COUNT(*) FROM experiments WHERE invalid IS NULL"), 2);
  EXPECT_EQ(testing::count(d.connection(),
                           "SELECT COUNT(*) FROM experiments WHERE environment = 'box/0002' AND "
                           "invalid LIKE '%start state is in collision%'"),
            1);
  EXPECT_EQ(testing::count(d.connection(), "SELECT COUNT(*) FROM runs"), 2);
  EXPECT_EQ(testing::count(d.connection(),
                           "SELECT COUNT(*) FROM runs JOIN experiments e ON e.id = experimentid "
                           "WHERE e.environment = 'box/0002'"),
            0);

  // Resuming runs nothing more; the report counts the invalid problem apart, with its reason.
  ASSERT_EQ(
      testing::run({LESPLAN_CLI_PATH, "bench", (dir / "set.yaml").string(), "--db", db, "--quiet"},
                   log),
      0)
      << testing::readFile(log);
  EXPECT_EQ(testing::count(d.connection(), "SELECT COUNT(*) FROM runs"), 2);
  ASSERT_EQ(testing::run({LESPLAN_CLI_PATH, "report", db, "-o", (dir / "out").string()}, log), 0)
      << testing::readFile(log);
  const std::string report = testing::readFile(dir / "out/report.md");
  EXPECT_NE(report.find("| informed | 2 | 2 |"), std::string::npos) << report;
  EXPECT_NE(report.find("Invalid problems (recorded, not run; not in the table): 1"),
            std::string::npos)
      << report;
  EXPECT_NE(report.find("| 0002 | "), std::string::npos) << report;
  const std::string sets = testing::readFile(dir / "out/problem_sets.csv");
  EXPECT_NE(sets.find(",invalid_problems\n"), std::string::npos) << sets;
  EXPECT_EQ(sets.substr(sets.size() - 3), ",1\n") << sets;
}

TEST(FixedJointsBench, StrictRefusesTheExperiment) {
  testing::TempDir dir("fixed-joints-bench-strict");
  const std::string log = (dir / "log.txt").string();
  const std::string experiment = writeSetExperiment(dir, "").string();
  EXPECT_EQ(testing::run({LESPLAN_CLI_PATH, "bench", experiment, "--db", (dir / "a.db").string(),
                          "--strict"},
                         log),
            2);
  std::string out = testing::readFile(log);
  EXPECT_NE(out.find("values of joints the URDF declares fixed: 'panda_finger_joint1', "
                     "'panda_finger_joint2' (strict)"),
            std::string::npos)
      << out;
  EXPECT_FALSE(std::filesystem::exists(dir / "a.db")) << out;

  const std::string inFile = writeSetExperiment(dir, "strict: true\n").string();
  const std::string log2 = (dir / "log2.txt").string();
  EXPECT_EQ(
      testing::run({LESPLAN_CLI_PATH, "bench", inFile, "--db", (dir / "b.db").string()}, log2), 2);
  out = testing::readFile(log2);
  EXPECT_NE(out.find("(strict)"), std::string::npos) << out;
}

}  // namespace
}  // namespace lesplan::bench
