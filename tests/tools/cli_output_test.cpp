// The `lesplan` binary's machine-readable output: `plan --json` and `bench --json` (stdout is
// one JSON document, the same as summary.json and the report's summary.csv), the bash completion
// script of `lesplan completion bash` (run in a real bash), and the help text of flags.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "lesplan/lesplan.h"
#include "test_util.h"

namespace {

namespace fs = std::filesystem;
using lesplan::testing::readTextFile;
using lesplan::testing::runCommand;
using lesplan::testing::shellWord;
using lesplan::testing::TempDir;
using lesplan::testing::writeFile;

/// The binary under test; LESPLAN_CLI overrides it (to see these tests fail on another build).
const std::string kCli = std::getenv("LESPLAN_CLI") ? std::getenv("LESPLAN_CLI") : LESPLAN_CLI_PATH;

struct CliRun {
  int status = -1;
  std::string out;
  std::string err;
};

class CliOutput : public ::testing::Test {
 protected:
  /// Runs `lesplan ARGS` (words of a shell command line) in the temporary folder.
  CliRun lesplan(const std::string& args) {
    const fs::path out = tmp_ / "stdout";
    const fs::path err = tmp_ / "stderr";
    const std::string command = "(cd " + shellWord(tmp_.path().string()) + " && timeout 120 " +
                                shellWord(kCli) + " " + args + " > " + shellWord(out.string()) +
                                " 2> " + shellWord(err.string()) + ")";
    CliRun r;
    r.status = runCommand(command).status;
    r.out = readTextFile(out);
    r.err = readTextFile(err);
    return r;
  }
  TempDir tmp_{"cli_output"};
};

// ---- --json ----

TEST_F(CliOutput, PlanJsonIsTheSummaryFileAlone) {
  const CliRun r =
      lesplan("plan --env potential-2d --iterations 400 --time inf --seed 3 --out o --json");
  ASSERT_EQ(r.status, 0) << r.err;
  nlohmann::json printed;
  ASSERT_NO_THROW(printed = nlohmann::json::parse(r.out)) << r.out;  // nothing but the document
  const nlohmann::json file = nlohmann::json::parse(readTextFile(tmp_ / "o" / "summary.json"));
  EXPECT_EQ(printed, file);
  EXPECT_EQ(printed["iterations"], 400);
  EXPECT_TRUE(printed["best_cost"].is_number());
  EXPECT_EQ(r.err, "");
}

TEST_F(CliOutput, PlanJsonWithoutSolutionExits1WithNullCost) {
  const CliRun r = lesplan("plan --env potential-2d --iterations 3 --json");
  EXPECT_EQ(r.status, 1) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["best_cost"].is_null()) << j.dump();
}

/// summary.csv's rows at checkpoint fraction 1 by "environment/pipeline".
std::map<std::string, std::vector<std::string>> finalRows(const std::string& csv) {
  std::map<std::string, std::vector<std::string>> rows;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::istringstream fields(line);
    for (std::string x; std::getline(fields, x, ',');) f.push_back(x);
    if (f.size() >= 10 && std::stod(f[7]) == 1.0) rows[f[1] + "/" + f[2]] = f;
  }
  return rows;
}

/// The number of a JSON field against a CSV field ("inf" for null), to the CSV's digits.
void expectSame(const nlohmann::json& j, const std::string& csv, const std::string& what) {
  if (j.is_null()) {
    EXPECT_TRUE(csv == "inf" || csv == "n/a") << what << ": " << csv;
    return;
  }
  EXPECT_NEAR(j.get<double>(), std::stod(csv), 1e-5 * std::abs(std::stod(csv)) + 1e-12) << what;
}

// bench --json: stdout is one document whose rows are those of `lesplan report`'s summary.csv
// at the end of the budget (the same numbers computed by the two commands).
TEST_F(CliOutput, BenchJsonMatchesTheReport) {
  writeFile(tmp_ / "tiny.yaml", R"(name: tiny
time: 0.2
trials: 3
seed: 5
environments: [potential-2d, boxes-2d]
pipelines:
  - {name: uniform, sampler: uniform, processing: rrt-sharp}
  - {name: informed, sampler: informed, processing: rrt-sharp}
)");
  const CliRun r = lesplan("bench tiny.yaml --db t.db -j 2 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  nlohmann::json j;
  ASSERT_NO_THROW(j = nlohmann::json::parse(r.out)) << r.out;
  EXPECT_EQ(j["experiment"], "tiny");
  EXPECT_EQ(j["trials"]["planned"], 12);
  EXPECT_EQ(j["trials"]["completed"], 12);
  EXPECT_NE(r.err.find("12 trial(s) run now"), std::string::npos) << r.err;  // text on stderr
  ASSERT_EQ(lesplan("report t.db -o rep --quiet").status, 0);
  const auto rows = finalRows(readTextFile(tmp_ / "rep" / "summary.csv"));
  ASSERT_EQ(j["results"].size(), 2u) << j.dump(2);
  std::size_t compared = 0;
  for (const nlohmann::json& e : j["results"]) {
    ASSERT_EQ(e["pipelines"].size(), 2u);
    for (const nlohmann::json& p : e["pipelines"]) {
      const std::string key =
          e["environment"].get<std::string>() + "/" + p["pipeline"].get<std::string>();
      ASSERT_TRUE(rows.count(key)) << key;
      const std::vector<std::string>& row = rows.at(key);
      EXPECT_EQ(p["runs"], std::stoi(row[3])) << key;
      expectSame(p["success_rate"], row[4], key + " success_rate");
      expectSame(p["first_solution_time_median"], row[5], key + " first solution");
      expectSame(p["cost_median"], row[9], key + " cost");
      ++compared;
    }
  }
  EXPECT_EQ(compared, 4u);
}

TEST_F(CliOutput, BenchJsonRefusesDryRun) {
  writeFile(tmp_ / "e.yaml",
            "name: e\ntime: 0.1\ntrials: 1\nenvironments: [potential-2d]\npipelines:\n"
            "  - {name: u, sampler: uniform}\n");
  const CliRun r = lesplan("bench e.yaml --dry-run --json");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--dry-run"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");
}

// ---- bash completion ----

class Completion : public CliOutput {
 protected:
  void SetUp() override {
    const CliRun r = lesplan("completion bash");
    ASSERT_EQ(r.status, 0) << r.err;
    script_ = tmp_ / "lesplan.bash";
    writeFile(script_, r.out);
  }
  /// COMPREPLY, sorted, after completing the last of `words` (the command line split as bash
  /// splits it: "--sampler=l" is "--sampler", "=", "l") in a real bash that sourced the script.
  std::vector<std::string> complete(const std::vector<std::string>& words) {
    std::string array;
    for (const std::string& w : words) array += " " + shellWord(w);
    const std::string program = "source " + shellWord(script_.string()) +
                                " && complete -p lesplan >/dev/null && COMP_WORDS=(" + array +
                                ") && COMP_CWORD=" + std::to_string(words.size() - 1) +
                                " && _lesplan && printf '%s\\n' \"${COMPREPLY[@]}\"";
    const lesplan::testing::CommandResult r = runCommand(
        "cd " + shellWord(tmp_.path().string()) + " && bash --norc -c " + shellWord(program));
    EXPECT_EQ(r.status, 0) << r.output;
    std::vector<std::string> out;
    std::istringstream in(r.output);
    for (std::string line; std::getline(in, line);) {
      if (!line.empty()) out.push_back(line);
    }
    std::sort(out.begin(), out.end());
    return out;
  }
  fs::path script_;
};

/// The names of `names` that start with `prefix`, each with `head` before it, sorted.
std::vector<std::string> withPrefix(const std::vector<std::string>& names,
                                    const std::string& prefix, const std::string& head = "") {
  std::vector<std::string> out;
  for (const std::string& n : names) {
    if (n.rfind(prefix, 0) == 0) out.push_back(head + n);
  }
  std::sort(out.begin(), out.end());
  return out;
}

using Words = std::vector<std::string>;

TEST_F(Completion, SubcommandsAndOptions) {
  EXPECT_EQ(complete({"lesplan", "pl"}), (Words{"plan", "plot"}));
  EXPECT_EQ(complete({"lesplan", "plan", "--sam"}), (Words{"--sampler", "--sampler-param"}));
  EXPECT_EQ(complete({"lesplan", "bench", "--d"}), (Words{"--db", "--dry-run"}));
  EXPECT_EQ(complete({"lesplan", "plan", "--sampler", "informed", "--jso"}), Words{"--json"});
  // After a flag, the next option.
  EXPECT_EQ(complete({"lesplan", "bench", "--quiet", "--dry"}), Words{"--dry-run"});
  EXPECT_EQ(complete({"lesplan", "plan", "--help", "--se"}), Words{"--seed"});
  EXPECT_EQ(complete({"lesplan", "completion", ""}), Words{"bash"});
}

TEST_F(Completion, ModuleNamesComeFromTheRegistries) {
  const lesplan::Registries& r = lesplan::builtinRegistries();
  const Words samplers = r.samplers.names();
  ASSERT_FALSE(withPrefix(samplers, "l").empty());
  EXPECT_EQ(complete({"lesplan", "plan", "--sampler", "l"}), withPrefix(samplers, "l"));
  EXPECT_EQ(complete({"lesplan", "plan", "--sampler", "=", "l"}), withPrefix(samplers, "l"));
  EXPECT_EQ(complete({"lesplan", "plan", "--processing", ""}),
            withPrefix(r.processing.names(), ""));
  EXPECT_EQ(complete({"lesplan", "validate", "--env", "potential-"}),
            withPrefix(r.environments.names(), "potential-"));
  EXPECT_EQ(complete({"lesplan", "reference-cost", "potential-"}),
            withPrefix(r.environments.names(), "potential-"));
  // A refinement chain: the stage after the '+'.
  EXPECT_EQ(complete({"lesplan", "plan", "--refinement", "shortcut+"}),
            withPrefix(r.refinement.names(), "", "shortcut+"));
}

TEST_F(Completion, ParameterKeysOfTheChosenModule) {
  const lesplan::Registries& r = lesplan::builtinRegistries();
  for (const std::string sampler : {"informed", "uniform"}) {
    Words keys;
    for (const lesplan::ParamSpec& p : r.samplers.entry(sampler).params)
      keys.push_back(p.name + "=");
    std::sort(keys.begin(), keys.end());
    EXPECT_EQ(complete({"lesplan", "plan", "--sampler", sampler, "--sampler-param", ""}), keys)
        << sampler;
  }
  // Without --env: the default environment's keys.
  Words envKeys;
  for (const lesplan::ParamSpec& p : r.environments.entry("potential-2d").params)
    envKeys.push_back(p.name + "=");
  std::sort(envKeys.begin(), envKeys.end());
  EXPECT_EQ(complete({"lesplan", "plan", "--env-param", ""}), envKeys);
}

TEST_F(Completion, PathOptionsCompleteFiles) {
  writeFile(tmp_ / "envs" / "boxes.yaml", "type: potential\n");
  EXPECT_EQ(complete({"lesplan", "plan", "--env-file", "envs/b"}), Words{"envs/boxes.yaml"});
  EXPECT_EQ(complete({"lesplan", "bench", "envs/"}), Words{"envs/boxes.yaml"});
  EXPECT_EQ(complete({"lesplan", "plan", "--seed", ""}), Words{});  // a number: nothing
}

// ---- help ----

TEST_F(CliOutput, HelpShowsNoFlagDefaults) {
  for (const std::string command : {"bench", "plot", "plan"}) {
    const CliRun r = lesplan(command + " --help");
    EXPECT_EQ(r.status, 0) << command;
    EXPECT_EQ(r.out.find("{false}"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("{true}"), std::string::npos) << r.out;
  }
  EXPECT_NE(lesplan("bench --help").out.find("--no-views"), std::string::npos);
}

}  // namespace
