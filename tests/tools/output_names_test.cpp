// Names that hold commas, quotes or line breaks in the files the tools write: CSV fields are
// quoted per RFC 4180 (read back by Python's csv module and by lesplan's reader), YAML scalars
// are quoted where a plain one would not read back (read back by yaml-cpp), and URDF names with
// control characters are refused at load.
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench_lib/csv_text.h"
#include "test_util.h"

namespace lesplan {
namespace {

namespace fs = std::filesystem;
using lesplan::testing::readTextFile;
using lesplan::testing::shellWord;
using testing::TempDir;
using testing::writeFile;

const std::string kCli = std::getenv("LESPLAN_CLI") ? std::getenv("LESPLAN_CLI") : LESPLAN_CLI_PATH;
const std::string kSource = LESPLAN_SOURCE_DIR;

/// Strings a name may be: separators and quotes of CSV and YAML, YAML's special words and
/// indicators, numbers, spaces, control characters, UTF-8.
const std::vector<std::string> kAwkward = {
    "a,\"b", "plain", "",    "\"",   "\"\"", ",",    "a\nb", "a\r\nb",      "\r",
    "null",  "True",  "no",  "~",    "1",    "-1.5", "0x1f", "a: b",        "#c",
    "- x",   "[a]",   "{a}", "&a",   "*a",   "!a",   "|",    ">",           "%a",
    "@a",    "`a",    " a ", "a\tb", "\x01", "a\\b", "'a'",  "caf\xc3\xa9", "x-y/z.w_1"};

/// The first record of the CSV file at `path` as Python's csv module (RFC 4180) reads it.
std::vector<std::string> pythonCsvHeader(const fs::path& path) {
  const testing::CommandResult r = testing::runCommand(
      "/usr/bin/python3 -c 'import csv, json, sys; "
      "print(json.dumps(next(csv.reader(open(sys.argv[1], newline=\"\")))))' " +
      shellWord(path.string()));
  EXPECT_EQ(r.status, 0) << r.output;
  return nlohmann::json::parse(r.output).get<std::vector<std::string>>();
}

// csvRecord's fields read back as themselves, through lesplan's reader and Python's.
TEST(CsvText, RecordsReadBackThroughBothReaders) {
  const std::string csv = bench::csvRecord(kAwkward) + bench::csvRecord({"second", "row"});
  const std::vector<bench::CsvRecord> records = bench::parseCsv(csv, "t.csv");
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].fields, kAwkward);
  EXPECT_EQ(records[0].line, 1u);
  EXPECT_EQ(records[1].line, 4u);  // the quoted line breaks of "a\nb" and "a\r\nb" end lines
  TempDir tmp("csv_text");
  writeFile(tmp / "t.csv", csv);
  EXPECT_EQ(pythonCsvHeader(tmp / "t.csv"), kAwkward);
  EXPECT_EQ(bench::csvField("plain"), "plain");
}

TEST(CsvText, MalformedRecordsNameTheLine) {
  EXPECT_EQ(testing::errorOf([] { (void)bench::parseCsv("a,b\n\"c,d\n", "f.csv"); }),
            "f.csv:2: a quoted field is not closed");
  EXPECT_EQ(testing::errorOf([] { (void)bench::parseCsv("a\n\"c\"x\n", "f.csv"); }),
            "f.csv:2: text after the closing quote of a field");
  EXPECT_EQ(testing::errorOf([] { (void)bench::parseCsv("a\n\nb\"c\n", "f.csv"); }),
            "f.csv:3: a double quote inside an unquoted field (quote the field)");
}

// yamlScalar reads back as the string, alone, in a flow sequence and in a flow mapping.
TEST(YamlText, ScalarsReadBackAsTheString) {
  for (const std::string& s : kAwkward) {
    const std::string scalar = bench::yamlScalar(s);
    EXPECT_EQ(YAML::Load("key: " + scalar)["key"].as<std::string>(), s) << scalar;
    EXPECT_EQ(YAML::Load("{key: " + scalar + ", other: 1}")["key"].as<std::string>(), s) << scalar;
  }
  EXPECT_EQ(
      YAML::Load("names: " + bench::yamlList(kAwkward))["names"].as<std::vector<std::string>>(),
      kAwkward);
  EXPECT_EQ(bench::yamlScalar("panda_joint1"), "panda_joint1");  // plain words stay plain
  EXPECT_EQ(bench::yamlScalar("table-pick_0001"), "table-pick_0001");
}

/// The test arm's URDF with joint2 named `joint2` (XML-escaped) and an environment file
/// planning it around its post; returns the environment file.
fs::path armWithJoint2Named(const TempDir& tmp, const std::string& xmlName,
                            const std::string& yamlName) {
  const std::string data = kSource + "/tests/data";
  std::string urdf = readTextFile(data + "/lesplan_test_description/urdf/lesplan_test_arm.urdf");
  const std::string from = "<joint name=\"joint2\"";
  const std::size_t at = urdf.find(from);
  EXPECT_NE(at, std::string::npos);
  urdf.replace(at, from.size(), "<joint name=\"" + xmlName + "\"");
  writeFile(tmp / "arm.urdf", urdf);
  std::string env = readTextFile(data + "/lesplan_test_arm_env.yaml");
  const std::string oldUrdf = "package://lesplan_test_description/urdf/lesplan_test_arm.urdf";
  env.replace(env.find(oldUrdf), oldUrdf.size(), (tmp / "arm.urdf").string());
  env.replace(env.find("package_paths: [.]"), 18, "package_paths: [" + data + "]");
  env.replace(env.find("joint2"), 6, yamlName);
  writeFile(tmp / "arm.yaml", env);
  return tmp / "arm.yaml";
}

// A joint named a,"b: plan --out writes path.csv, tree.csv, trajectory.yaml, summary.json and
// robot.json that read back with the name; validate reads path.csv back.
/// The cells of one Markdown table row "| a | b |": split at each '|' not preceded by '\\',
/// each unescaped and trimmed.
std::vector<std::string> markdownRowCells(const std::string& row) {
  std::vector<std::string> cells;
  std::string cell;
  for (std::size_t i = 1; i < row.size(); ++i) {
    if (row[i] == '\\' && i + 1 < row.size() && row[i + 1] == '|') {
      cell += '|';
      ++i;
    } else if (row[i] == '|') {
      cells.push_back(cell.substr(1, cell.size() - 2));
      cell.clear();
    } else {
      cell += row[i];
    }
  }
  return cells;
}

// Reports (report.md) and OMPL's benchmark logs (`lesplan export`) are read by line and by cell:
// a name keeps its cell, and its line, whatever it holds.
TEST(MarkdownAndLogText, NamesKeepTheirCellAndTheirLine) {
  for (const std::string& name : kAwkward) {
    using bench::markdownCell, bench::oneLine;
    const std::string row = "| " + markdownCell(name) + " | " + markdownCell("x|y") + " |";
    EXPECT_EQ(row.find_first_of("\r\n"), std::string::npos) << name;
    const std::vector<std::string> cells = markdownRowCells(row);
    ASSERT_EQ(cells.size(), 2u) << row;
    EXPECT_EQ(cells[0], oneLine(name)) << name;
    EXPECT_EQ(cells[1], "x|y");
    const std::string line = oneLine(name);
    EXPECT_EQ(line.size(), name.size()) << name;
    for (const char c : line) EXPECT_GE(static_cast<unsigned char>(c), 0x20) << name;
  }
  EXPECT_EQ(bench::oneLine("a\nb\rc\td"), "a b c d");
}

TEST(OutputNames, JointNameWithCommaAndQuoteReadsBack) {
  TempDir tmp("output_names");
  const std::string name = "a,\"b";
  const fs::path env = armWithJoint2Named(tmp, "a,&quot;b", "\"a,\\\"b\"");
  const fs::path out = tmp / "out";
  const testing::CommandResult plan =
      testing::runCommand(shellWord(kCli) + " plan --env-file " + shellWord(env.string()) +
                          " --iterations 3000 --seed 1 --quiet --out " + shellWord(out.string()));
  ASSERT_EQ(plan.status, 0) << plan.output;
  const std::vector<std::string> joints{"joint1", name, "joint3"};
  EXPECT_EQ(pythonCsvHeader(out / "path.csv"), joints);
  std::vector<std::string> tree{"id", "parent", "g", "lmc"};
  tree.insert(tree.end(), joints.begin(), joints.end());
  EXPECT_EQ(pythonCsvHeader(out / "tree.csv"), tree);
  const YAML::Node trajectory = YAML::LoadFile((out / "trajectory.yaml").string());
  EXPECT_EQ(trajectory["joint_trajectory"]["joint_names"].as<std::vector<std::string>>(), joints);
  EXPECT_EQ(trajectory["joint_trajectory"]["points"][0]["positions"].size(), 3u);
  const auto summary = nlohmann::json::parse(readTextFile(out / "summary.json"));
  EXPECT_EQ(summary["coordinates"].get<std::vector<std::string>>(), joints);
  const auto robot = nlohmann::json::parse(readTextFile(out / "robot.json"));
  EXPECT_EQ(robot["joint_names"].get<std::vector<std::string>>(), joints);
  const testing::CommandResult validate =
      testing::runCommand(shellWord(kCli) + " validate " + shellWord((out / "path.csv").string()) +
                          " --env-file " + shellWord(env.string()));
  EXPECT_EQ(validate.status, 0) << validate.output;
}

// A line break in a joint name is refused at load, with one line naming the joint.
TEST(OutputNames, ControlCharacterInAJointNameIsAnError) {
  TempDir tmp("output_names_newline");
  const fs::path env = armWithJoint2Named(tmp, "a&#10;b", "\"a\\nb\"");
  const testing::CommandResult plan = testing::runCommand(
      shellWord(kCli) + " plan --env-file " + shellWord(env.string()) + " --iterations 10");
  EXPECT_EQ(plan.status, 2) << plan.output;
  EXPECT_EQ(plan.output.find('\n'), plan.output.size() - 1) << "one line: " << plan.output;
  EXPECT_NE(plan.output.find("joint name 'a\\x0ab' holds a control character"), std::string::npos)
      << plan.output;
  EXPECT_NE(plan.output.find("arm.urdf"), std::string::npos) << plan.output;
}

}  // namespace
}  // namespace lesplan
