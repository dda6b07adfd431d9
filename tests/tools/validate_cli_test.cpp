// `lesplan validate` on real paths: one backend's planned path checked by the other (a
// cross-backend oracle), an edited path whose edge crosses an obstacle, and bad input (exit
// statuses of docs/cli.md's table).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "test_util.h"

namespace {

namespace fs = std::filesystem;
using lesplan::testing::readTextFile;
using lesplan::testing::shellWord;
using lesplan::testing::TempDir;
using lesplan::testing::writeFile;

const std::string kCli = std::getenv("LESPLAN_CLI") ? std::getenv("LESPLAN_CLI") : LESPLAN_CLI_PATH;
const std::string kSource = LESPLAN_SOURCE_DIR;

struct CliRun {
  int status = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

/// A shelf problem of the generated Panda problem sets (tests/data/moveit/arm-sets) with the
/// robot of `urdf` (panda: meshes and primitives; panda-spheres: 67 spheres).
std::vector<std::string> shelfProblem(const std::string& urdf = "panda") {
  const std::string set = kSource + "/tests/data/moveit/arm-sets/shelf/";
  return {"--urdf",    kSource + "/environments/robot/data/" + urdf + ".urdf",
          "--srdf",    kSource + "/tests/data/moveit/panda.srdf",
          "--group",   "panda_arm",
          "--scene",   set + "scene0004.yaml",
          "--request", set + "request0004.yaml"};
}

class ValidateCli : public ::testing::Test {
 protected:
  CliRun lesplan(const std::vector<std::string>& args) {
    std::string command = "/usr/bin/timeout 120 " + shellWord(kCli);
    for (const std::string& a : args) command += " " + shellWord(a);
    const fs::path err = tmp_ / "stderr";
    const lesplan::testing::CommandResult r =
        lesplan::testing::runCommand("{ " + command + " 2>" + shellWord(err.string()) + "; }");
    return {r.status, r.output, readTextFile(err)};
  }
  CliRun validate(const fs::path& path, const std::string& collision,
                  const std::vector<std::string>& extra = {}, const std::string& urdf = "panda") {
    std::vector<std::string> args{"validate", path.string()};
    for (const std::string& a : shelfProblem(urdf)) args.push_back(a);
    args.insert(args.end(), {"--collision", collision});
    args.insert(args.end(), extra.begin(), extra.end());
    return lesplan(args);
  }
  /// The path.csv of a plan with `collision` on the shelf problem (the plan must solve it).
  fs::path plannedPath(const std::string& collision, const std::string& urdf = "panda") {
    const fs::path out = tmp_ / ("plan-" + collision + "-" + urdf);
    std::vector<std::string> args{"plan"};
    for (const std::string& a : shelfProblem(urdf)) args.push_back(a);
    args.insert(args.end(),
                {"--collision", collision, "--growth", "lean-connect", "--iterations", "400",
                 "--time", "60", "--seed", "3", "--quiet", "--out", out.string()});
    const CliRun r = lesplan(args);
    EXPECT_EQ(r.status, 0) << r.err;
    return out / "path.csv";
  }
  /// Expects exit status 2 and one line on stderr holding every one of `parts`.
  void expectBadInput(const CliRun& r, const std::vector<std::string>& parts) {
    EXPECT_EQ(r.status, 2) << r.out << r.err;
    EXPECT_EQ(lines(r.err).size(), 1u) << r.err;
    for (const std::string& p : parts) EXPECT_NE(r.err.find(p), std::string::npos) << r.err;
  }
  fs::path file(const std::string& name, const std::string& text) {
    writeFile(tmp_ / name, text);
    return tmp_ / name;
  }
  TempDir tmp_{"validate_cli"};
};

const std::string kHeader =
    "panda_joint1,panda_joint2,panda_joint3,panda_joint4,panda_joint5,panda_joint6,"
    "panda_joint7\n";
/// The start state of the shelf problem.
const std::string kStart = "-2.202107,0.302623,2.303878,-0.59146,2.490455,0.989034,-2.445772\n";

// A path planned with one backend is valid under the other at the same resolution (and under
// its own) where the other's robot is no larger: both check the same states of every edge, the
// spheres of panda.urdf cover its link volumes, and panda-spheres.urdf is the same spheres for
// both. (A path `bullet` plans for panda.urdf's meshes may pass closer than the covering
// spheres allow.)
TEST_F(ValidateCli, PlannedPathIsValidUnderBothBackends) {
  for (const auto& [planned, urdf] : std::vector<std::pair<std::string, std::string>>{
           {"spheres", "panda"}, {"bullet", "panda-spheres"}, {"spheres", "panda-spheres"}}) {
    const fs::path path = plannedPath(planned, urdf);
    for (const std::string checked : {"spheres", "bullet"}) {
      const CliRun r = validate(path, checked, {}, urdf);
      EXPECT_EQ(r.status, 0) << urdf << " planned with " << planned << ", checked with " << checked
                             << ":\n"
                             << r.out << r.err;
      const std::size_t states = lines(readTextFile(path)).size() - 1;
      EXPECT_EQ(r.out, "valid: " + std::to_string(states) + " states, " +
                           std::to_string(states - 1) + " edges at resolution 0.01 (backend " +
                           checked + ")\n");
    }
  }
  // `bullet` accepts its own path on the meshes.
  EXPECT_EQ(validate(plannedPath("bullet"), "bullet").status, 0);
}

// The planned path with its interior states removed: the one edge from start to goal passes
// through the shelf. Every state in the file is free, so the collision is inside the edge; the
// configuration reported collides on its own, with the same pair named; the spheres, which
// cover the links, meet the shelf no later along the edge than the links do.
TEST_F(ValidateCli, EdgeThroughAnObstacleIsInvalidAndNamesTheContact) {
  const std::vector<std::string> rows = lines(readTextFile(plannedPath("spheres")));
  ASSERT_GE(rows.size(), 4u);
  const fs::path edited =
      file("edited.csv", rows.front() + "\n" + rows[1] + "\n" + rows.back() + "\n");
  std::map<std::string, double> at;  // backend -> t of the first collision
  for (const std::string backend : {"spheres", "bullet"}) {
    const CliRun r = validate(edited, backend);
    EXPECT_EQ(r.status, 1) << backend << ":\n" << r.out << r.err;
    const std::vector<std::string> out = lines(r.out);
    ASSERT_EQ(out.size(), 2u) << r.out;
    EXPECT_EQ(
        out[0].rfind(
            "invalid: edge 0 (states 0 to 1, " + edited.string() + ":2 to 3) collides at t = ", 0),
        0u)
        << out[0];
    const std::size_t meets = out[0].find("' meets '");
    ASSERT_NE(meets, std::string::npos) << out[0];
    const std::string pair = out[0].substr(out[0].rfind(": '") + 2);
    EXPECT_EQ(pair.rfind("'panda_", 0), 0u) << "the first body is a Panda link: " << pair;
    EXPECT_NE(pair.find(" meets 'shelf"), std::string::npos) << "the second is the shelf: " << pair;
    at[backend] = std::stod(out[0].substr(out[0].find("t = ") + 4));
    EXPECT_GT(at[backend], 0.0);
    EXPECT_LT(at[backend], 1.0);
    // The reported configuration, as a path of one state: it collides, with the same bodies.
    std::string values;
    std::istringstream in(out[1].substr(out[1].find("at ") + 3));
    for (std::string item; std::getline(in, item, ',');) {
      values += (values.empty() ? "" : ",") + item.substr(item.find('=') + 1);
    }
    const CliRun state = validate(file("state.csv", kHeader + values + "\n"), backend);
    EXPECT_EQ(state.status, 1) << state.out << state.err;
    EXPECT_NE(state.out.find("invalid: state 0 ("), std::string::npos) << state.out;
    EXPECT_NE(state.out.find(pair), std::string::npos) << state.out << "\nexpected " << pair;
  }
  EXPECT_LE(at["spheres"], at["bullet"]);
}

// Columns are matched by name: a header in another order gives the same verdict.
TEST_F(ValidateCli, ColumnsAreMatchedByTheirHeaderNames) {
  const fs::path swapped =
      file("swapped.csv",
           "panda_joint2,panda_joint1,panda_joint3,panda_joint4,panda_joint5,panda_joint6,"
           "panda_joint7\n0.302623,-2.202107,2.303878,-0.59146,2.490455,0.989034,-2.445772\n");
  const CliRun r = validate(swapped, "spheres");
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.out, "valid: 1 states, 0 edges at resolution 0.01 (backend spheres)\n");
  // Without a header, the columns are the joints in order.
  EXPECT_EQ(validate(file("bare.csv", kStart), "bullet").status, 0);
}

TEST_F(ValidateCli, StateOutsideTheJointLimitsIsInvalid) {
  const CliRun r = validate(file("limits.csv", kHeader + kStart + "0,0,0,0.5,0,1.5,0\n"), "bullet");
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("invalid: state 1 ("), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("limits.csv:3): panda_joint4 = 0.5 is outside its limits"),
            std::string::npos)
      << r.out;
}

TEST_F(ValidateCli, MalformedCsvIsBadInputNamingFileAndLine) {
  const fs::path shortRow = file("short.csv", kHeader + kStart + "0,0,0,-1.5,0,1.5\n");
  expectBadInput(validate(shortRow, "bullet"), {shortRow.string() + ":3:", "6 values, expected 7"});
  const fs::path word = file("word.csv", kHeader + kStart + "0,0,zero,-1.5,0,1.5,0\n");
  expectBadInput(validate(word, "bullet"), {word.string() + ":3:", "panda_joint3", "'zero'"});
  const fs::path open = file("open.csv", kHeader + kStart + "\"0,0,0,-1.5,0,1.5,0\n");
  expectBadInput(validate(open, "bullet"), {open.string() + ":3:", "not closed"});
  const fs::path empty = file("empty.csv", kHeader);
  expectBadInput(validate(empty, "bullet"), {empty.string(), "no states"});
  expectBadInput(validate(tmp_ / "missing.csv", "bullet"), {"missing.csv"});
}

TEST_F(ValidateCli, HeaderNamingAnUnknownJointIsBadInput) {
  const fs::path unknown =
      file("unknown.csv",
           "panda_joint1,panda_joint2,panda_joint3,elbow,panda_joint5,panda_joint6,panda_joint7\n" +
               kStart);
  expectBadInput(validate(unknown, "bullet"), {unknown.string() + ":1:", "'elbow'"});
  const fs::path twice = file("twice.csv",
                              "panda_joint1,panda_joint1,panda_joint3,panda_joint4,"
                              "panda_joint5,panda_joint6,panda_joint7\n" +
                                  kStart);
  expectBadInput(validate(twice, "bullet"),
                 {twice.string() + ":1:", "'panda_joint1' appears twice"});
}

TEST_F(ValidateCli, UsageErrorsExit2) {
  expectBadInput(lesplan({"validate"}), {"path"});
  expectBadInput(validate(file("p.csv", kStart), "bullet", {"--resolution", "0"}),
                 {"--resolution"});
  expectBadInput(validate(file("q.csv", kStart), "no-such-backend"), {"no-such-backend"});
}

}  // namespace
