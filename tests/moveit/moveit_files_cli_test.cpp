// `lesplan plan` on MoveIt files with mistakes: a misspelt scene or request key exits 2 with one
// line naming the file, the line, the key and the nearest field; a field that changes the
// problem but is ignored (link_padding) is one warning line and listed in summary.json.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "bench_test_util.h"

namespace lesplan::bench {
namespace {

const std::string kFixture = std::string(LESPLAN_MOVEIT_DATA) + "/fixed-fingers";

/// `lesplan plan` on the fixture's robot (or `urdf` and `srdf`) with `scene` and `request`.
std::vector<std::string> planCommand(const std::string& scene, const std::string& request,
                                     const std::string& urdf = kFixture + "/arm.urdf",
                                     const std::string& srdf = kFixture + "/arm.srdf") {
  return {LESPLAN_CLI_PATH, "plan",      "--urdf",  urdf,  "--srdf",    srdf,
          "--group",        "panda_arm", "--scene", scene, "--request", request,
          "--time",         "0.5",       "--seed",  "1",   "--quiet"};
}

/// The fixture's file `name` (of the set, or `file` under the fixture) with the first `from`
/// replaced by `to`, written to `dir`.
std::string edited(const testing::TempDir& dir, const std::string& name, const std::string& from,
                   const std::string& to, const std::string& file = "") {
  std::string text = testing::readFile(kFixture + (file.empty() ? "/set/" + name : "/" + file));
  const std::size_t at = text.find(from);
  if (at != std::string::npos) text.replace(at, from.size(), to);
  const std::string path = (dir / name).string();
  testing::writeFile(path, text);
  return path;
}

std::size_t lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

TEST(MoveItFilesCli, MisspeltKeysExitTwoWithOneLine) {
  testing::TempDir dir("moveit-keys");
  const std::string scene = edited(dir, "scene0001.yaml", "\nworld:", "\nwrold:");
  const std::string request = kFixture + "/set/request0001.yaml";
  const std::string log = (dir / "log.txt").string();
  EXPECT_EQ(testing::run(planCommand(scene, request), log), 2) << testing::readFile(log);
  std::string out = testing::readFile(log);
  EXPECT_EQ(lines(out), 1u) << out;
  EXPECT_NE(out.find(scene + ":"), std::string::npos) << out;
  EXPECT_NE(out.find("unknown key 'wrold' in planning scene; did you mean 'world'?"),
            std::string::npos)
      << out;

  const std::string badRequest = edited(dir, "request0001.yaml", "\nstart_state:", "\nstart_sate:");
  const std::string log2 = (dir / "log2.txt").string();
  EXPECT_EQ(testing::run(planCommand(kFixture + "/set/scene0001.yaml", badRequest), log2), 2);
  out = testing::readFile(log2);
  EXPECT_EQ(lines(out), 1u) << out;
  EXPECT_NE(out.find("unknown key 'start_sate' in motion plan request; did you mean "
                     "'start_state'?"),
            std::string::npos)
      << out;
}

// A scene or request path naming a file that is not YAML (text, binary): one line naming the file
// and saying it is not a YAML mapping, without echoing its content.
TEST(MoveItFilesCli, NonYamlFilesAreNamedWithoutTheirContent) {
  testing::TempDir dir("moveit-not-yaml");
  const std::string text = (dir / "notes.txt").string();
  testing::writeFile(text, "SECRET first line of some notes\nsecond line\n");
  const std::string request = kFixture + "/set/request0001.yaml";
  const std::string log = (dir / "log.txt").string();
  EXPECT_EQ(testing::run(planCommand(text, request), log), 2);
  std::string out = testing::readFile(log);
  EXPECT_EQ(lines(out), 1u) << out;
  EXPECT_NE(out.find(text + ": not a planning scene: the file is not a YAML mapping"),
            std::string::npos)
      << out;
  EXPECT_EQ(out.find("SECRET"), std::string::npos) << out;
  const std::string log2 = (dir / "log2.txt").string();
  EXPECT_EQ(testing::run(planCommand(kFixture + "/set/scene0001.yaml", text), log2), 2);
  out = testing::readFile(log2);
  EXPECT_NE(out.find(text + ": not a motion plan request"), std::string::npos) << out;
  EXPECT_EQ(out.find("SECRET"), std::string::npos) << out;
}

// Limits of +-1e300 once gave "eta must be positive and finite" (the default range overflowed).
TEST(MoveItFilesCli, HugeJointLimitsNameTheJointAndTheUrdf) {
  testing::TempDir dir("moveit-limits");
  const std::string urdf = edited(dir, "huge.urdf", "lower=\"-2.9\" upper=\"2.9\"",
                                  "lower=\"-1e300\" upper=\"1e300\"", "arm.urdf");
  const std::string log = (dir / "log.txt").string();
  EXPECT_EQ(testing::run(planCommand(kFixture + "/set/scene0001.yaml",
                                     kFixture + "/set/request0001.yaml", urdf),
                         log),
            2);
  const std::string out = testing::readFile(log);
  EXPECT_EQ(lines(out), 1u) << out;
  EXPECT_NE(out.find("URDF '" + urdf + "': joint 'panda_joint1': limits [-1e+300, 1e+300]"),
            std::string::npos)
      << out;
  EXPECT_EQ(out.find("eta"), std::string::npos) << out;
}

// An SRDF of another robot's name loads with one warning line naming both robots.
TEST(MoveItFilesCli, SrdfOfAnotherRobotWarns) {
  testing::TempDir dir("moveit-srdf");
  const std::string srdf =
      edited(dir, "ur5.srdf", "<robot name=\"panda\">", "<robot name=\"ur5\">", "arm.srdf");
  std::vector<std::string> cmd =
      planCommand(kFixture + "/set/scene0001.yaml", kFixture + "/set/request0001.yaml",
                  kFixture + "/arm.urdf", srdf);
  cmd.insert(cmd.end(), {"--out", (dir / "out").string()});
  const std::string log = (dir / "log.txt").string();
  const int status = testing::run(cmd, log);
  EXPECT_TRUE(status == 0 || status == 1) << testing::readFile(log);
  const std::string out = testing::readFile(log);
  EXPECT_NE(
      out.find("lesplan: warning: " + srdf + ": written for robot 'ur5', the URDF is of 'panda'\n"),
      std::string::npos)
      << out;
  const nlohmann::json summary = nlohmann::json::parse(testing::readFile(dir / "out/summary.json"));
  EXPECT_EQ(summary.at("warnings").size(), 1u) << summary.dump();
}

/// `lesplan plan --out` on the fixture's first request with `scene`: what it printed and its
/// summary.json.
std::pair<std::string, nlohmann::json> planWithScene(const testing::TempDir& dir,
                                                     const std::string& scene) {
  std::vector<std::string> cmd = planCommand(scene, kFixture + "/set/request0001.yaml");
  cmd.insert(cmd.end(), {"--out", (dir / "out").string()});
  const std::string log = (dir / "log.txt").string();
  const int status = testing::run(cmd, log);
  EXPECT_TRUE(status == 0 || status == 1) << testing::readFile(log);  // 1: no path in 0.5 s
  return {testing::readFile(log),
          nlohmann::json::parse(testing::readFile(dir / "out/summary.json"))};
}

// MoveIt warns when a scene's robot_model_name is not the loaded robot's and uses the scene.
TEST(MoveItFilesCli, SceneOfAnotherRobotModelWarns) {
  testing::TempDir dir("moveit-model-name");
  const std::string scene =
      edited(dir, "scene0001.yaml", "robot_model_name: panda", "robot_model_name: ur5");
  const auto [out, summary] = planWithScene(dir, scene);
  EXPECT_NE(out.find("lesplan: warning: " + scene +
                     ": robot_model_name 'ur5' is not the URDF's robot 'panda'"),
            std::string::npos)
      << out;
  EXPECT_EQ(summary.at("warnings").size(), 1u) << summary.dump();
}

TEST(MoveItFilesCli, IgnoredLinkPaddingWarnsAndSummaryListsIt) {
  testing::TempDir dir("moveit-padding");
  const std::string scene =
      edited(dir, "scene0001.yaml",
             "\nworld:", "\nlink_padding: [{link_name: panda_link3, padding: 0.02}]\nworld:");
  const auto [out, summary] = planWithScene(dir, scene);
  EXPECT_NE(out.find("lesplan: warning: " + scene), std::string::npos) << out;
  EXPECT_NE(out.find("link_padding: ignored"), std::string::npos) << out;
  ASSERT_EQ(summary.at("warnings").size(), 1u) << summary.dump();
  EXPECT_NE(summary.at("warnings")[0].get<std::string>().find("'panda_link3' 0.02"),
            std::string::npos);
}

// `lesplan bench` over a problem set whose scenes give link_padding: one warning line for the set
// (how many problems, the first warning).
TEST(MoveItFilesCli, BenchWarnsOncePerProblemSet) {
  testing::TempDir dir("moveit-bench-warnings");
  namespace fs = std::filesystem;
  fs::create_directories(dir / "set");
  for (const char* f : {"arm.urdf", "arm.srdf", "arm.yaml"}) {
    fs::copy_file(kFixture + "/" + f, dir / f);
  }
  for (const char* id : {"0001", "0002", "0003"}) {
    fs::copy_file(kFixture + "/set/request" + std::string(id) + ".yaml",
                  dir / "set" / ("request" + std::string(id) + ".yaml"));
  }
  const std::string padding = "\nlink_padding: [{link_name: panda_link3, padding: 0.02}]\nworld:";
  (void)edited(dir, "set/scene0001.yaml", "\nworld:", padding, "set/scene0001.yaml");
  (void)edited(dir, "set/scene0002.yaml", "\nworld:", "\nworld:", "set/scene0002.yaml");
  (void)edited(dir, "set/scene0003.yaml", "\nworld:", padding, "set/scene0003.yaml");
  const fs::path experiment = dir / "e.yaml";
  testing::writeFile(experiment,
                     "name: pad\ntime: 0.2\ntrials: 1\nenvironments:\n  - {name: box, "
                     "problem_set: set, moveit: arm.yaml}\npipelines:\n  - {name: u}\n");
  const std::string log = (dir / "log.txt").string();
  ASSERT_EQ(testing::run({LESPLAN_CLI_PATH, "bench", experiment.string(), "--db",
                          (dir / "e.db").string(), "--quiet"},
                         log),
            0)
      << testing::readFile(log);
  const std::string out = testing::readFile(log);
  const std::string line = "lesplan: warning: problem set 'box': 2 of 3 problems: ";
  EXPECT_NE(out.find(line), std::string::npos) << out;
  EXPECT_EQ(out.find(line), out.rfind(line)) << out;
  EXPECT_NE(out.find("link_padding: ignored"), std::string::npos) << out;
  EXPECT_NE(out.find("(and similar)"), std::string::npos) << out;
}

}  // namespace
}  // namespace lesplan::bench
