// The `lesplan` binary on bad input: every case exits with the status of docs/cli.md's table and,
// for errors, writes exactly one line to stderr that names the problem.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "test_util.h"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using lesplan::testing::TempDir;
using lesplan::testing::writeFile;

/// The binary under test; LESPLAN_CLI overrides it (to see these tests fail on another build).
const std::string kCli = std::getenv("LESPLAN_CLI") ? std::getenv("LESPLAN_CLI") : LESPLAN_CLI_PATH;
const std::string kRobotData = LESPLAN_ROBOT_DATA_DIR;
const std::string kEnvData = LESPLAN_ENV_DATA_DIR;
const std::string kCliDoc = LESPLAN_CLI_DOC;
/// Every command runs under timeout(1): a hang fails the test in this many seconds.
const std::string kTimeoutSeconds = "60";

/// `plan` of the shipped Panda problem (panda.urdf, panda.srdf, group panda_arm, its first
/// request) with `scene` as the scene, 10 iterations.
std::vector<std::string> pandaScenePlan(const fs::path& scene) {
  const std::string data = kRobotData + "/../../../tests/data/moveit";
  return {"plan",
          "--urdf",
          kRobotData + "/panda.urdf",
          "--srdf",
          data + "/panda.srdf",
          "--group",
          "panda_arm",
          "--scene",
          scene.string(),
          "--request",
          data + "/problems/request0001.yaml",
          "--iterations",
          "10"};
}

std::string readFile(const fs::path& path) {
  std::ifstream f(path);
  return {std::istreambuf_iterator<char>(f), std::istreambuf_iterator<char>()};
}

struct CliRun {
  int status = -1;  ///< exit status; 128 + n when killed by signal n
  std::string out;
  std::string err;
};

/// Starts `lesplan args...` in `cwd` (under timeout(1)) with stdout and stderr in files of `dir`.
pid_t start(const std::vector<std::string>& args, const fs::path& dir, const fs::path& cwd) {
  std::vector<std::string> argv{"/usr/bin/timeout", kTimeoutSeconds, kCli};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargs;
  for (const std::string& a : argv) cargs.push_back(const_cast<char*>(a.c_str()));
  cargs.push_back(nullptr);
  const std::string out = (dir / "stdout").string();
  const std::string err = (dir / "stderr").string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, cargs[0], &actions, nullptr, cargs.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return rc == 0 ? pid : -1;
}

CliRun finish(pid_t pid, const fs::path& dir) {
  CliRun r;
  int status = 0;
  if (pid < 0 || ::waitpid(pid, &status, 0) != pid) return r;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = readFile(dir / "stdout");
  r.err = readFile(dir / "stderr");
  return r;
}

class CliErrors : public ::testing::Test {
 protected:
  CliRun lesplan(const std::vector<std::string>& args) { return lesplan(args, tmp_.path()); }
  CliRun lesplan(const std::vector<std::string>& args, const fs::path& cwd) {
    const fs::path logs = tmp_ / "logs";
    fs::create_directories(logs);
    return finish(start(args, logs, cwd), logs);
  }
  /// Expects exit status 2 and exactly one line on stderr containing every one of `parts`.
  void expectUsageError(const std::vector<std::string>& args,
                        const std::vector<std::string>& parts) {
    const CliRun r = lesplan(args);
    std::string command;
    for (const std::string& a : args) command += " " + a;
    EXPECT_EQ(r.status, 2) << "lesplan" << command << "\nstderr: " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1)
        << "lesplan" << command << ": stderr is not one line:\n"
        << r.err;
    for (const std::string& p : parts) {
      EXPECT_NE(r.err.find(p), std::string::npos)
          << "lesplan" << command << ": stderr lacks '" << p << "':\n"
          << r.err;
    }
  }
  fs::path file(const std::string& name, const std::string& text) {
    const fs::path p = tmp_ / name;
    writeFile(p, text);
    return p;
  }
  /// A robot environment file (the Panda among the shelf) with `extra` appended.
  fs::path pandaFile(const std::string& name, const std::string& extra,
                     const std::string& scene = "") {
    return file(name, "type: robot\nrobot:\n  urdf: " + kRobotData +
                          "/panda.urdf\n  joints: [panda_joint1, panda_joint2, panda_joint3, "
                          "panda_joint4, panda_joint5, panda_joint6, panda_joint7]\n" +
                          (scene.empty() ? "" : "scene: " + scene + "\n") +
                          "resolution: 0.05\nstart: [0, 0, 0, -1.5, 0, 1.5, 0]\n"
                          "goal: [0.5, 0, 0, -1.5, 0, 1.5, 0]\neta: 1.2\n" +
                          extra);
  }
  /// expectUsageError() that also expects the refusal within a few seconds (before the work).
  void expectQuickUsageError(const std::vector<std::string>& args,
                             const std::vector<std::string>& parts) {
    const auto begin = std::chrono::steady_clock::now();
    expectUsageError(args, parts);
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - begin;
    EXPECT_LT(took.count(), 10.0) << args.front() << ": the refusal took " << took.count() << " s";
  }
  TempDir tmp_{"cli_errors"};
};

/// "[0, 1, ..., n - 1]".
std::string valueList(int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) s += (i ? ", " : "") + std::to_string(i);
  return s + "]";
}

/// An experiment on potential-2d with the given pipelines entries (YAML flow maps, one a line).
std::string experimentWith(const std::string& trials, const std::vector<std::string>& pipelines) {
  std::string s =
      "name: cap\ntime: 1\ntrials: " + trials + "\nenvironments: [potential-2d]\npipelines:\n";
  for (const std::string& p : pipelines) s += "  - " + p + "\n";
  return s;
}

/// A MoveIt planning scene of `objects` boxes far from the Panda, each with `primitives` boxes.
std::string sceneOf(int objects, int primitives) {
  std::string prims = "[";
  std::string poses = "[";
  for (int k = 0; k < primitives; ++k) {
    prims += std::string(k ? ", " : "") + "{type: box, dimensions: [0.01, 0.01, 0.01]}";
    poses += std::string(k ? ", " : "") + "{position: [3, 0, 0]}";
  }
  std::string s = "robot_model_name: panda\nworld:\n  collision_objects:\n";
  for (int i = 0; i < objects; ++i) {
    s += "    - {id: o" + std::to_string(i) +
         ", header: {frame_id: panda_link0}, primitives: " + prims +
         "], primitive_poses: " + poses + "]}\n";
  }
  return s;
}

// ---- exit statuses and parse errors ----

TEST_F(CliErrors, ParseErrorsExit2WithOneLine) {
  expectUsageError({"plan", "--no-such-flag"}, {"--no-such-flag"});
  expectUsageError({"plan", "--time"}, {"--time"});
  expectUsageError({}, {"subcommand"});
}

// The flags of a MoveIt problem without --urdf are usage errors, not dropped.
TEST_F(CliErrors, MoveItFlagsWithoutUrdfExit2) {
  expectUsageError({"plan", "--scene", "scene.yaml"}, {"--scene", "--urdf"});
  expectUsageError({"plan", "--request", "r.yaml", "--group", "arm"},
                   {"--group", "--request", "--urdf"});
  expectUsageError({"plan", "--srdf", "robot.srdf"}, {"--srdf"});
  expectUsageError({"plan", "--env", "potential-2d", "--scene", "scene.yaml"}, {"--scene"});
  expectUsageError({"plan", "--env-file", "env.yaml", "--scene", "scene.yaml"}, {"--scene"});
}

// The pose goal's mode (--pose-goal, pose_goal_mode) and K (--nearest-ik-solutions,
// nearest_ik_solutions): bad values exit 2 with one line naming them.
TEST_F(CliErrors, PoseGoalModeBadValuesExit2) {
  const std::string data = kRobotData + "/../../../tests/data/moveit";
  const std::vector<std::string> problem{"plan",
                                         "--urdf",
                                         kRobotData + "/panda.urdf",
                                         "--srdf",
                                         data + "/panda.srdf",
                                         "--group",
                                         "panda_arm",
                                         "--request",
                                         data + "/problems/request0001.yaml",
                                         "--iterations",
                                         "10"};
  auto with = [&](std::vector<std::string> extra) {
    std::vector<std::string> args = problem;
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  expectQuickUsageError(with({"--pose-goal", "nearest"}),
                        {"unknown pose goal mode 'nearest'", "nearest-ik"});
  expectQuickUsageError(with({"--nearest-ik-solutions", "0"}), {"--nearest-ik-solutions", "0"});
  expectQuickUsageError(with({"--nearest-ik-solutions", "many"}), {"--nearest-ik-solutions"});
  expectUsageError({"plan", "--pose-goal", "nearest-ik"}, {"--pose-goal", "--urdf"});
  const std::string head = "type: moveit\nurdf: " + kRobotData + "/panda.urdf\nsrdf: " + data +
                           "/panda.srdf\ngroup: panda_arm\nrequest: " + data +
                           "/problems/request0001.yaml\n";
  expectQuickUsageError(
      {"plan", "--env-file", file("mode.yaml", head + "pose_goal_mode: nearest_ik\n").string(),
       "--iterations", "10"},
      {"mode.yaml", "pose_goal_mode", "did you mean 'nearest-ik'"});
  expectQuickUsageError(
      {"plan", "--env-file", file("k.yaml", head + "nearest_ik_solutions: 0\n").string(),
       "--iterations", "10"},
      {"k.yaml", "nearest_ik_solutions", "[1, 1000000]"});
}

TEST_F(CliErrors, UnknownCommandSuggestsTheNearest) {
  expectUsageError({"frobnicate"}, {"unknown command 'frobnicate'", "did you mean"});
  expectUsageError({"pln", "--env", "potential-2d"}, {"unknown command 'pln'", "'plan'"});
  expectUsageError({"benhc"}, {"'bench'"});
}

// A mistyped option, module name or parameter key: one line naming it and the nearest name.
TEST_F(CliErrors, UnknownOptionSuggestsTheNearest) {
  expectQuickUsageError({"plan", "--itrations", "5"},
                        {"unknown option '--itrations' for 'lesplan plan'; did you mean "
                         "'--iterations'?"});
  expectQuickUsageError({"plan", "--env=potential-2d", "--sed=3"}, {"did you mean '--seed'?"});
  expectQuickUsageError({"bench", "--dry-rn"}, {"'lesplan bench'; did you mean '--dry-run'?"});
  expectQuickUsageError({"plan", "--zzzzzzzz"},
                        {"unknown option '--zzzzzzzz' for 'lesplan plan' (see 'lesplan plan "
                         "--help')"});
  // After "--" a word is no option.
  expectQuickUsageError({"plan", "--", "--itrations"}, {"--itrations"});
}

TEST_F(CliErrors, UnknownModuleOrKeySuggestsTheNearestAndListsAll) {
  expectQuickUsageError(
      {"plan", "--sampler", "infromed"},
      {"unknown sampler 'infromed'; did you mean 'informed'? (known: ", "uniform"});
  expectQuickUsageError({"plan", "--processing", "rrt-shrp"}, {"did you mean 'rrt-sharp'?"});
  expectQuickUsageError({"plan", "--growth", "extnd"}, {"did you mean 'extend'?"});
  expectQuickUsageError({"plan", "--refinement", "shortcutt"}, {"did you mean 'shortcut'?"});
  expectQuickUsageError({"plan", "--env", "potential-2dd"},
                        {"unknown environment 'potential-2dd'; did you mean 'potential-2d'?"});
  expectQuickUsageError({"plan", "--collision", "grd"}, {"unknown collision 'grd'", "(known: "});
  expectQuickUsageError(
      {"plan", "--sampler-param", "max_atempts=3"},
      {"unknown parameter 'max_atempts'; did you mean 'max_attempts'? (valid: ", "uninformed"});
  expectQuickUsageError({"plan", "--sampler", "zzzzzz"}, {"unknown sampler 'zzzzzz' (known: "});
}

// Experiment files: module names, parameter keys and --pipeline names get the suggestion too.
TEST_F(CliErrors, ExperimentNamesSuggestTheNearest) {
  file("s.yaml", experimentWith("1", {"{name: a, sampler: infromed}"}));
  expectQuickUsageError({"bench", "s.yaml", "--dry-run"},
                        {"s.yaml:6", "unknown sampler 'infromed'; did you mean 'informed'?"});
  file("p.yaml", experimentWith("1", {"{name: a, sampler: {name: informed, params: "
                                      "{max_atempts: 3}}}"}));
  expectQuickUsageError({"bench", "p.yaml", "--dry-run"}, {"did you mean 'max_attempts'?"});
  file("k.yaml", experimentWith("1", {"{name: a, sampler: uniform, procesing: rrt-sharp}"}));
  expectQuickUsageError({"bench", "k.yaml", "--dry-run"}, {"did you mean 'processing'?"});
  file("w.yaml", experimentWith("1", {"{name: a, sampler: uniform, sweep: {smpler.x: [1]}}"}));
  expectQuickUsageError({"bench", "w.yaml", "--dry-run"},
                        {"sweep.smpler.x", "did you mean 'sampler'?"});
  file("f.yaml", experimentWith("1", {"{name: alpha, sampler: uniform}"}));
  expectQuickUsageError({"bench", "f.yaml", "--dry-run", "--pipeline", "alpah"},
                        {"no pipeline named 'alpah'", "did you mean 'alpha'? (known: alpha)"});
}

TEST_F(CliErrors, VersionPrintsTheProjectVersion) {
  const CliRun r = lesplan({"--version"});
  EXPECT_EQ(r.status, 0);
  EXPECT_TRUE(std::regex_search(r.out, std::regex(R"(^lesplan [0-9]+\.[0-9]+\.[0-9]+\n$)")))
      << r.out;
  EXPECT_EQ(r.err, "");
}

TEST_F(CliErrors, PlanWithoutSolutionExits1AndWritesNull) {
  // 3 iterations cannot reach the goal of potential-2d (eta 0.5 over a distance > 10).
  const CliRun r = lesplan({"plan", "--env", "potential-2d", "--iterations", "3", "--out", "o"});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_EQ(r.err, "");
  const nlohmann::json j = nlohmann::json::parse(readFile(tmp_ / "o" / "summary.json"));
  EXPECT_TRUE(j["first_solution_iteration"].is_null()) << j["first_solution_iteration"];
  EXPECT_TRUE(j["best_cost"].is_null());
  // Solved: 0, with the iteration of the first solution.
  const CliRun solved =
      lesplan({"plan", "--env", "potential-2d", "--iterations", "3000", "--out", "s"});
  EXPECT_EQ(solved.status, 0) << solved.err;
  const nlohmann::json s = nlohmann::json::parse(readFile(tmp_ / "s" / "summary.json"));
  EXPECT_TRUE(s["first_solution_iteration"].is_number_unsigned());
  EXPECT_GT(s["first_solution_iteration"].get<std::uint64_t>(), 0u);
}

TEST_F(CliErrors, InterruptedBenchExits130) {
  const fs::path experiment = file("long.yaml", R"(name: long
trials: 4
time: 3
environments: [potential-2d]
pipelines:
  - {name: informed, sampler: informed, processing: rrt-sharp}
)");
  const fs::path logs = tmp_ / "bench-logs";
  fs::create_directories(logs);
  const pid_t pid = start(
      {"bench", experiment.string(), "--db", (tmp_ / "long.db").string(), "-j", "1", "--quiet"},
      logs, tmp_.path());
  ASSERT_GT(pid, 0);
  std::this_thread::sleep_for(std::chrono::seconds(1));
  // The child is timeout(1): interrupt its child, lesplan, as a terminal's Ctrl-C would.
  const std::string pids = lesplan::testing::runCommand("pgrep -P " + std::to_string(pid)).output;
  ASSERT_FALSE(pids.empty());
  ::kill(std::stoi(pids), SIGINT);
  const CliRun r = finish(pid, logs);
  EXPECT_EQ(r.status, 130) << r.err;
  // The last line says what to do (the bench also reports the interrupt when it happens).
  EXPECT_NE(r.err.find("lesplan: interrupted: re-run the same command"), std::string::npos)
      << r.err;
}

// ---- numbers that wrapped or were ignored ----

TEST_F(CliErrors, NumbersAreCheckedWhenParsed) {
  expectUsageError({"plan", "--iterations", "-5"}, {"--iterations", "-5"});
  expectUsageError({"plan", "--seed", "-1"}, {"--seed", "-1"});
  expectUsageError({"plan", "--seed", "184467440737095516160"}, {"--seed"});
  expectUsageError({"plan", "--eta", "0"}, {"--eta", "0"});
  expectUsageError({"plan", "--eta", "nan"}, {"--eta"});
  expectUsageError({"plan", "--target-cost", "nan"}, {"--target-cost"});
  expectUsageError({"plan", "--target-cost", "inf"}, {"--target-cost"});
  expectUsageError({"plan", "--time", "nan"}, {"--time"});
  expectUsageError({"plan", "--time", "-1"}, {"--time"});
  expectUsageError({"plan", "--goal-bias", "1.5"}, {"--goal-bias"});
  expectUsageError({"plan", "--refine-share", "0"}, {"--refine-share"});
  expectUsageError({"bench", "x.yaml", "--trials", "0"}, {"--trials"});
  expectUsageError({"bench", "x.yaml", "--trials", "-2"}, {"--trials"});
  expectUsageError({"bench", "x.yaml", "--jobs", "-1"}, {"--jobs"});
  expectUsageError({"generate-problems", "--scenario", "shelf", "--count", "0", "-o", "g"},
                   {"--count"});
  expectUsageError(
      {"generate-problems", "--scenario", "shelf", "--count", "1", "--seed", "-1", "-o", "g"},
      {"--seed"});
  expectUsageError({"spherize", "r.urdf", "--budget", "0"}, {"--budget"});
  expectUsageError({"spherize", "r.urdf", "--tolerance", "nan"}, {"--tolerance"});
  expectUsageError({"spherize", "r.urdf", "--samples", "-3"}, {"--samples"});
  expectUsageError({"reference-cost", "potential-2d", "--seeds", "0"}, {"--seeds"});
  expectUsageError({"reference-cost", "potential-2d", "--tolerance", "nan"}, {"--tolerance"});
  expectUsageError({"reference-cost", "potential-2d", "--max-waypoints", "1"}, {"--max-waypoints"});
  expectUsageError({"reference-cost", "potential-2d", "--rules", "radius,knn"},
                   {"unknown near-set rule 'knn'"});
  expectUsageError({"reference-cost", "potential-2d", "--time", "1", "--iterations", "5"},
                   {"--time and --iterations"});
  expectUsageError({"reference-cost", "nowhere"}, {"unknown environment 'nowhere'"});
  expectUsageError({"reference-cost"}, {"name an environment"});
}

TEST_F(CliErrors, InfiniteTimeIsNoTimeLimit) {
  const CliRun r = lesplan({"plan", "--env", "potential-2d", "--time", "inf", "--iterations", "50",
                            "--quiet", "--out", "o"});
  EXPECT_EQ(r.err, "");
  const nlohmann::json j = nlohmann::json::parse(readFile(tmp_ / "o" / "summary.json"));
  EXPECT_EQ(j["iterations"], 50);
}

// ---- environment and input files ----

TEST_F(CliErrors, EnvFileThatIsADirectory) {
  fs::create_directories(tmp_ / "adir");
  expectUsageError({"plan", "--env-file", (tmp_ / "adir").string()}, {"adir", "is a directory"});
  expectUsageError({"plan", "--env-file", (tmp_ / "nothing.yaml").string()},
                   {"nothing.yaml", "no such file"});
}

TEST_F(CliErrors, EnvAndEnvFileTogether) {
  expectUsageError(
      {"plan", "--env", "potential-6d", "--env-file", kEnvData + "/potential-3d-example.yaml"},
      {"--env", "--env-file"});
}

TEST_F(CliErrors, DeeplyNestedYamlNamesTheLimit) {
  std::string deep = "type: potential\nname: ";
  for (int i = 0; i < 10000; ++i) deep += "[";
  for (int i = 0; i < 10000; ++i) deep += "]";
  expectUsageError({"plan", "--env-file", file("deep.yaml", deep + "\n").string()},
                   {"deep.yaml", "nesting deeper than 2000"});
}

TEST_F(CliErrors, StartInCollisionNamesTheFile) {
  const fs::path env = file("blocked.yaml", R"(type: point
bounds: {lower: [0, 0], upper: [10, 10]}
obstacles:
  - {type: box, lower: [0, 0], upper: [2, 2]}
resolution: 0.01
start: [1, 1]
goal: [9, 9]
eta: 0.5
)");
  expectUsageError({"plan", "--env-file", env.string()}, {"blocked.yaml", "start state"});
}

TEST_F(CliErrors, UnknownKeysInRobotFilesAreErrors) {
  expectUsageError({"plan", "--env-file", pandaFile("pad.yaml", "paddding: 0.5\n").string()},
                   {"pad.yaml", "paddding", "unknown key", "padding"});
  expectUsageError({"plan", "--env-file", pandaFile("dir.yaml", "", ".").string()},
                   {"dir.yaml", "is a directory"});
}

TEST_F(CliErrors, UnknownKeysInPointAndSceneFilesAreErrors) {
  const fs::path point = file("p.yaml", R"(type: point
bounds: {lower: [0, 0], upper: [10, 10]}
obstacles:
  - {type: box, lower: [3, 3], upper: [4, 4], colour: red}
resolution: 0.01
start: [1, 1]
goal: [9, 9]
eta: 0.5
)");
  expectUsageError({"plan", "--env-file", point.string()}, {"colour", "unknown key"});
  const fs::path scene = file("s.yaml",
                              "obstacles:\n  - {type: box, size: [1, 1, 1], "
                              "centre: [2, 2, 2], rotation: [0, 0, 1]}\n");
  expectUsageError({"plan", "--env-file", pandaFile("ps.yaml", "", scene.string()).string()},
                   {"rotation", "unknown key", "rpy"});
  const fs::path top = file("t.yaml", "obstacle:\n  - {type: box, size: [1, 1, 1]}\n");
  expectUsageError({"plan", "--env-file", pandaFile("pt.yaml", "", top.string()).string()},
                   {"obstacle", "unknown key"});
}

// A scene path naming a text or binary file: one line naming the file and saying it is not a
// YAML mapping; the file's content is not echoed (binary bytes would garble the terminal).
TEST_F(CliErrors, SceneFileThatIsNotYamlIsNamedWithoutItsContent) {
  const fs::path notes = file("notes.txt", "SECRET first line\nsecond line\n");
  const std::vector<std::string> args = {"plan", "--env-file",
                                         pandaFile("e.yaml", "", notes.string()).string()};
  expectUsageError(args, {"notes.txt", "not a scene: the file is not a YAML mapping"});
  EXPECT_EQ(lesplan(args).err.find("SECRET"), std::string::npos);
  const fs::path binary = file("blob.bin", std::string("\x1b[31m\x01\x02 garbage \xff", 16));
  const CliRun r =
      lesplan({"plan", "--env-file", pandaFile("b.yaml", "", binary.string()).string()});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find('\xff'), std::string::npos) << r.err;
}

TEST_F(CliErrors, AbsurdSceneNumbersAreErrors) {
  for (const std::string box :
       {"size: [1, .nan, 1], centre: [2, 2, 2]", "size: [1, 1e300, 1], centre: [2, 2, 2]",
        "size: [1, 1, 1], centre: [2, .nan, 2]", "size: [1, 1, 1], centre: [2, 1e300, 2]",
        "size: [1, 1, 1], centre: [2, 2, 2], rpy: [0, .nan, 0]",
        "size: [1, 1, 1], centre: [2, 2, 2], rpy: [0, 1e300, 0]"}) {
    const fs::path scene = file("s.yaml", "obstacles:\n  - {type: box, " + box + "}\n");
    expectUsageError({"plan", "--env-file", pandaFile("e.yaml", "", scene.string()).string()},
                     {"obstacle 0"});
  }
}

TEST_F(CliErrors, UrdfWithTwoParentsIsAnErrorNotAHang) {
  std::string urdf = readFile(kRobotData + "/panda.urdf");
  const std::string extra = R"(<joint name="extra" type="fixed">
    <parent link="panda_link7"/><child link="panda_link1"/></joint>
</robot>)";
  urdf.replace(urdf.rfind("</robot>"), 8, extra);
  const fs::path robot = file("two-parents.urdf", urdf);
  std::string env = readFile(pandaFile("e.yaml", ""));
  env.replace(env.find(kRobotData + "/panda.urdf"), kRobotData.size() + 11, robot.string());
  expectUsageError({"plan", "--env-file", file("tp.yaml", env).string()},
                   {"link 'panda_link1' has two parents", "'extra'"});
}

TEST_F(CliErrors, UrdfGeometryUrdfdomDropsIsAnError) {
  for (const char* size : {"5 nan 5", "5 1e300 5", "5 five 5"}) {
    std::string urdf = readFile(kRobotData + "/panda.urdf");
    const std::string link = R"(<link name="panda_link0">)";
    urdf.replace(urdf.find(link), link.size(),
                 link + "<collision><geometry><box size=\"" + size + "\"/></geometry></collision>");
    const fs::path robot = file("bad.urdf", urdf);
    std::string env = readFile(pandaFile("e.yaml", ""));
    env.replace(env.find(kRobotData + "/panda.urdf"), kRobotData.size() + 11, robot.string());
    expectUsageError({"plan", "--env-file", file("n.yaml", env).string()}, {"bad.urdf", "URDF"});
  }
}

// ---- collision resolution ----

TEST_F(CliErrors, ResolutionNeedingTooManyStatesIsAnErrorAtSetUp) {
  expectUsageError({"plan", "--env", "panda-shelf", "--collision-param", "resolution=1e-12"},
                   {"resolution", "states per motion"});
  expectUsageError({"plan", "--env", "boxes-2d", "--collision", "bullet", "--collision-param",
                    "resolution=1e-300"},
                   {"resolution", "states per motion"});
}

// ---- output directory ----

// --joint-limits (a MoveIt joint_limits.yaml) is read before planning: a mistake, or a file for
// an environment without a robot, is one line and exit status 2 within seconds.
TEST_F(CliErrors, BadJointLimitsExit2BeforePlanning) {
  const std::string limits =
      file("jl.yaml", "joint_limits:\n  panda_joint1: {max_vel: 1}\n").string();
  const std::vector<std::string> panda{
      "plan", "--env", "panda-shelf-spheres", "--time", "60", "--joint-limits", limits};
  expectQuickUsageError(panda, {limits + ":2: joint_limits.panda_joint1.max_vel: unknown key"});
  expectQuickUsageError({"plan", "--env", "potential-2d", "--joint-limits", limits},
                        {"--joint-limits", "not a robot"});
  expectQuickUsageError({"plan", "--env", "panda-shelf-spheres", "--joint-limits", "missing.yaml"},
                        {"missing.yaml"});
  expectUsageError({"plan", "--env", "panda-shelf-spheres", "--velocity-scaling", "0"},
                   {"--velocity-scaling"});
}

TEST_F(CliErrors, OutIsCheckedBeforePlanning) {
  file("taken", "a file, not a directory\n");
  const CliRun r = lesplan({"plan", "--env", "potential-2d", "--time", "30", "--out", "taken"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("'taken'"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("best cost"), std::string::npos) << "it planned first:\n" << r.out;
}

TEST_F(CliErrors, ReusedOutKeepsNoStaleFiles) {
  ASSERT_EQ(lesplan({"plan", "--env", "potential-2d", "--iterations", "200", "--out", "o"}).status,
            0);
  ASSERT_TRUE(fs::exists(tmp_ / "o" / "costmap.csv"));
  const CliRun r = lesplan({"plan", "--env-file", kEnvData + "/potential-3d-example.yaml",
                            "--iterations", "200", "--out", "o"});
  EXPECT_LE(r.status, 1) << r.err;
  EXPECT_TRUE(fs::exists(tmp_ / "o" / "summary.json"));
  EXPECT_FALSE(fs::exists(tmp_ / "o" / "costmap.csv")) << "a 2-D costmap.csv of the earlier run";
  const nlohmann::json j = nlohmann::json::parse(readFile(tmp_ / "o" / "summary.json"));
  EXPECT_EQ(j["dimension"], 3);
}

TEST_F(CliErrors, BenchDryRunCreatesNothing) {
  const fs::path experiment = file("dry.yaml", R"(name: dry
trials: 2
time: 1
environments: [potential-2d]
pipelines:
  - {name: informed, sampler: informed, processing: rrt-sharp}
)");
  const fs::path cwd = tmp_ / "cwd";
  fs::create_directories(cwd);
  const CliRun r = lesplan({"bench", experiment.string(), "--dry-run"}, cwd);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(fs::is_empty(cwd)) << "bench --dry-run created "
                                 << fs::directory_iterator(cwd)->path();
}

// ---- the exit-status table of docs/cli.md ----

/// The words of `command` (split at spaces; the table's commands quote nothing).
std::vector<std::string> words(const std::string& command) {
  std::vector<std::string> out;
  std::istringstream in(command);
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

TEST_F(CliErrors, DocumentedExitStatusTableIsTrue) {
  const std::string doc = readFile(kCliDoc);
  const std::size_t begin = doc.find("## Exit statuses");
  ASSERT_NE(begin, std::string::npos);
  const std::string section = doc.substr(begin, doc.find("\n#", begin + 1) - begin);
  // Rows "| status | meaning | example |"; an example in backticks starting with "lesplan " is run.
  const std::regex row(R"(\n\| (\d+) \| [^|]+ \| ([^|\n]+) \|)");
  std::vector<int> statuses;
  for (std::sregex_iterator it(section.begin(), section.end(), row), end; it != end; ++it) {
    const int status = std::stoi((*it)[1]);
    statuses.push_back(status);
    std::smatch command;
    const std::string example = (*it)[2];
    if (!std::regex_match(example, command, std::regex(R"(`lesplan ([^`]+)`)"))) continue;
    const CliRun r = lesplan(words(command[1]));
    EXPECT_EQ(r.status, status) << "docs/cli.md: lesplan " << command[1] << "\n" << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), status == 2 ? 1 : 0) << r.err;
  }
  // 130 is checked by InterruptedBenchExits130.
  EXPECT_EQ(statuses, (std::vector<int>{0, 1, 2, 130}));
}

// ---- shards and merge ----

TEST_F(CliErrors, BadShardsAndMergeInputsExit2WithOneLine) {
  const fs::path experiment =
      file("shard.yaml",
           "name: shard\ntime: 1\niterations: 10\ntrials: 2\n"
           "environments: [potential-2d]\npipelines: [{sampler: uniform}]\n");
  const std::string db = (tmp_ / "shard.db").string();
  expectUsageError({"bench", experiment.string(), "--db", db, "--shard", "3/2"},
                   {"--shard '3/2'", "below N"});
  expectUsageError({"bench", experiment.string(), "--db", db, "--shard", "x"}, {"--shard 'x'"});
  expectUsageError({"bench", experiment.string(), "--db", db, "--shard", "1/0"}, {"--shard"});
  expectUsageError({"bench", experiment.string(), "--db", db, "--shard", "-1/2"}, {"--shard"});
  EXPECT_FALSE(fs::exists(db));
  const std::string out = (tmp_ / "all.db").string();
  expectUsageError({"merge", experiment.string(), "-o", out},
                   {"shard.yaml", "not a lesplan benchmark database"});
  expectUsageError({"merge", (tmp_ / "missing.db").string(), "-o", out},
                   {"missing.db", "no database file"});
  expectUsageError({"merge", "-o", out}, {"databases"});
  EXPECT_FALSE(fs::exists(out));
}

// ---- caps (docs/cli.md, "Limits"): the value just beyond each is refused at once, naming it ----

TEST_F(CliErrors, ExperimentSizeCapsExit2BeforeExpanding) {
  const std::string sweep = "{sampler: uniform, sweep: {sampler.a: " + valueList(101) +
                            ", sampler.b: " + valueList(100) + "}}";
  expectQuickUsageError(
      {"bench", file("sweep.yaml", experimentWith("1", {sweep})).string(), "--dry-run"},
      {"sweep.yaml:6", "101 x 100 = 10100 pipelines", "at most 10000 pipelines per experiment"});
  // 100 x 100 variants alone fit; after two pipelines they do not.
  const std::string square = "{sampler: uniform, sweep: {sampler.a: " + valueList(100) +
                             ", sampler.b: " + valueList(100) + "}}";
  expectQuickUsageError(
      {"bench",
       file("after.yaml", experimentWith("1", {"{name: u, sampler: uniform}",
                                               "{name: v, sampler: uniform}", square}))
           .string(),
       "--dry-run"},
      {"with 2 before it", "at most 10000 pipelines"});
  std::vector<std::string> eleven;
  for (int i = 0; i < 11; ++i)
    eleven.push_back("{name: p" + std::to_string(i) + ", sampler: uniform}");
  expectQuickUsageError(
      {"bench", file("trials.yaml", experimentWith("1000000", eleven)).string(), "--dry-run"},
      {"trials.yaml", "1 environment(s) x 11 pipeline(s) x 1000000 trial(s) = 11000000 trials",
       "at most 10000000"});
  expectQuickUsageError({"bench", file("one.yaml", experimentWith("1", eleven)).string(),
                         "--dry-run", "--trials", "1000000"},
                        {"11000000 trials", "at most 10000000"});
}

TEST_F(CliErrors, JobsSpherizeAndGoalSamplesCapsExit2) {
  const fs::path experiment = file("jobs.yaml", experimentWith("1", {"{sampler: uniform}"}));
  expectQuickUsageError({"bench", experiment.string(), "--jobs", "257", "--dry-run"},
                        {"--jobs", "[1, 256]"});
  const std::string urdf = kRobotData + "/panda.urdf";
  expectQuickUsageError({"spherize", urdf, "--budget", "1001"}, {"--budget", "[1, 1000]"});
  expectQuickUsageError({"spherize", urdf, "--samples", "10000001"},
                        {"--samples", "[1, 10000000]"});
  for (const char* growth : {"connect", "lean-connect"}) {
    expectQuickUsageError({"plan", "--env", "potential-2d", "--growth", growth, "--growth-param",
                           "goal_samples=10001", "--iterations", "10"},
                          {"goal_samples", "10000"});
  }
}

// More jobs than the CPUs this process may use is a warning; the bench runs, on no more threads
// than it has trials.
TEST_F(CliErrors, MoreJobsThanCpusIsAWarning) {
  const fs::path experiment =
      file("warn.yaml",
           "name: warn\ntime: 1\niterations: 50\ntrials: 2\n"
           "environments: [potential-2d]\npipelines: [{sampler: uniform}]\n");
  const CliRun r =
      lesplan({"bench", experiment.string(), "--db", (tmp_ / "warn.db").string(), "--jobs", "256"});
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("2 to run on 2 thread(s)"), std::string::npos) << r.err;
  const unsigned cpus = std::thread::hardware_concurrency();
  if (cpus < 256) {
    EXPECT_NE(r.err.find("warning: --jobs 256 is more than the"), std::string::npos) << r.err;
  }
}

// Without --jobs, bench runs as many threads as the CPUs the process may use (its affinity, as
// taskset or a Slurm binding sets it; its cgroup's quota), not the machine's cores.
TEST_F(CliErrors, JobsDefaultToTheCpusTheProcessMayUse) {
  const fs::path experiment =
      file("cpus.yaml",
           "name: cpus\ntime: 1\niterations: 50\ntrials: 4\n"
           "environments: [potential-2d]\npipelines: [{sampler: uniform}]\n");
  const auto r =
      lesplan::testing::runCommand("/usr/bin/taskset -c 0 " + kCli + " bench " +
                                   experiment.string() + " --db " + (tmp_ / "cpus.db").string());
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("4 to run on 1 thread(s)"), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("warning"), std::string::npos) << r.output;
}

// A scene's robot_state.multi_dof_joint_state that cannot place the base (the SRDF's virtual
// joint): a joint that is not the virtual joint, more names than transforms, a frame other than
// the virtual joint's parent frame, a zero quaternion. One line naming the file, line and key.
TEST_F(CliErrors, MoveItMultiDofJointStateErrorsExit2) {
  auto plan = [&](const std::string& name, const std::string& multiDof) {
    return pandaScenePlan(file(name, "robot_state:\n  multi_dof_joint_state:\n" + multiDof));
  };
  expectQuickUsageError(
      plan("name.yaml", "    joint_names: [base_joint]\n    transforms: [{}]\n"),
      {"name.yaml:3: robot_state.multi_dof_joint_state.joint_names[0]: unknown multi-DOF joint "
       "'base_joint'",
       "(known: the SRDF's virtual joint 'virtual_joint')"});
  expectQuickUsageError(
      plan("count.yaml", "    joint_names: [virtual_joint, x]\n    transforms: [{}]\n"),
      {"count.yaml:4: robot_state.multi_dof_joint_state.transforms: 1 transforms for 2 joint "
       "names"});
  expectQuickUsageError(plan("frame.yaml",
                             "    header: {frame_id: odom}\n    joint_names: [virtual_joint]\n"
                             "    transforms: [{}]\n"),
                        {"frame.yaml:3: robot_state.multi_dof_joint_state.header.frame_id",
                         "frame 'odom'", "parent frame 'world'"});
  expectQuickUsageError(
      plan("zero.yaml",
           "    joint_names: [virtual_joint]\n    transforms: [{rotation: [0, 0, 0, 0]}]\n"),
      {"zero.yaml:4: robot_state.multi_dof_joint_state.transforms[0].rotation: zero or "
       "non-finite quaternion"});
}

TEST_F(CliErrors, MoveItSceneCapsExit2BeforeReadingTheObjects) {
  const auto plan = pandaScenePlan;
  expectQuickUsageError(plan(file("objects.yaml", sceneOf(10001, 1))),
                        {"objects.yaml", "world.collision_objects[10000]",
                         "more than the 10000 collision objects a scene may have"});
  expectQuickUsageError(plan(file("shapes.yaml", sceneOf(1, 10001))),
                        {"shapes.yaml", "world.collision_objects[0]",
                         "more than the 10000 primitives and meshes a scene may have"});
  const fs::path big = tmp_ / "big.yaml";
  {
    std::ofstream out(big, std::ios::binary);
    out << sceneOf(1, 1) << "#";
    out << std::string((std::size_t{32} << 20) - static_cast<std::size_t>(out.tellp()) + 1, ' ');
  }
  ASSERT_EQ(fs::file_size(big), (std::uintmax_t{32} << 20) + 1);
  expectQuickUsageError(plan(big), {"big.yaml", "33554433 bytes; at most 33554432"});
}

// Outputs are written to a temporary file created exclusively beside the destination
// (O_CREAT | O_EXCL | O_NOFOLLOW, a unique name) and renamed over it: symbolic links planted at
// the names a writer might use (OUT.tmp) and at the destination itself are never written
// through; the destination's link is replaced by the file.
TEST_F(CliErrors, OutputsAreNeverWrittenThroughPlantedSymbolicLinks) {
  const fs::path victim = file("victim.txt", "precious\n");
  const fs::path out = tmp_ / "out";
  fs::create_directories(out);
  for (const char* name : {"summary.json", "path.csv", "tree.csv", "costmap.csv"}) {
    fs::create_symlink(victim, out / (std::string(name) + ".tmp"));
  }
  fs::create_symlink(victim, out / "path.csv");
  const CliRun plan = lesplan(
      {"plan", "--env", "potential-2d", "--iterations", "300", "--quiet", "--out", out.string()});
  EXPECT_EQ(plan.status, 0) << plan.err;
  const fs::path page = tmp_ / "page.html";
  fs::create_symlink(victim, tmp_ / "page.html.tmp");
  const CliRun view = lesplan({"view", out.string(), "-o", page.string()});
  EXPECT_EQ(view.status, 0) << view.err;
  EXPECT_EQ(readFile(victim), "precious\n");
  EXPECT_FALSE(fs::is_symlink(out / "path.csv"));
  EXPECT_NE(readFile(out / "path.csv").find(','), std::string::npos);
  EXPECT_TRUE(fs::is_regular_file(page));
}

}  // namespace
