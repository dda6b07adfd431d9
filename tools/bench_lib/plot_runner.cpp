#include "bench_lib/plot_runner.h"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bench_lib/benchmark_database.h"

namespace lesplan::bench {
namespace {

std::string shellQuote(const std::string& s) {
  std::string q = "'";
  for (char c : s) {
    if (c == '\'') {
      q.append("'\\''");
    } else {
      q.push_back(c);
    }
  }
  q.push_back('\'');
  return q;
}

/// Runs the representative trial (seed = the experiment's base seed) of each pipeline of a 2-D
/// experiment and draws it; returns the tree pictures.
std::vector<std::string> plotTrees(BenchmarkDatabase& db, const ExperimentRecord& e,
                                   const PlotOptions& o, const std::string& scriptDir) {
  std::vector<std::string> out;
  std::string dirName = e.name;
  std::replace(dirName.begin(), dirName.end(), '/', '_');
  const std::filesystem::path base = std::filesystem::path(o.directory) / "trees" / dirName;
  for (const PlannerRecord& p : db.planners(e.id)) {
    const std::filesystem::path runDir = base / p.name;
    std::vector<std::string> argv{o.lesplan, "plan", "--quiet"};
    for (const std::string& a : environmentArguments(e)) argv.push_back(a);
    for (const std::string& a : planArguments(p)) argv.push_back(a);
    const double seconds = o.treeSeconds > 0 ? o.treeSeconds : e.timeLimit;
    for (const std::string& a : {std::string("--seed"), e.seed, std::string("--time"),
                                 std::to_string(seconds), std::string("--out"), runDir.string()}) {
      argv.push_back(a);
    }
    runCommand(argv, "representative trial of " + p.name + " on " + e.environment, true);
    runCommand(
        {o.python, scriptDir + "/plot_plan.py", runDir.string(), "--output", runDir.string()},
        "plot_plan.py");
    out.push_back((runDir / "tree.png").string());
  }
  return out;
}

}  // namespace

void runCommand(const std::vector<std::string>& argv, const std::string& what,
                bool noSolutionIsFine) {
  std::string cmd;
  for (const std::string& a : argv) {
    if (!cmd.empty()) cmd.push_back(' ');
    cmd.append(shellQuote(a));
  }
  const int rc = std::system(cmd.c_str());
  if (rc != 0 && !(noSolutionIsFine && WIFEXITED(rc) && WEXITSTATUS(rc) == 1)) {
    throw Error(what + " failed (exit status " +
                std::to_string(WIFEXITED(rc) ? WEXITSTATUS(rc) : rc) + "): " + cmd);
  }
}

std::vector<std::string> planArguments(const PlannerRecord& planner) {
  std::vector<std::string> args;
  for (const auto& [key, value] : parsePlannerSettings(planner.settings)) {
    const auto dot = key.find('.');
    if (dot == std::string::npos) {
      if (key == "collision" && value == "default") continue;
      // Settings are snake_case, options kebab-case (goal_bias: --goal-bias); range is --eta.
      std::string option = "--" + (key == "range" ? std::string("eta") : key);
      std::replace(option.begin(), option.end(), '_', '-');
      args.push_back(option);
      args.push_back(value);
    } else {
      std::string option = "--";
      option.append(key, 0, dot).append("-param");
      args.push_back(option);
      args.push_back(key.substr(dot + 1) + "=" + value);
    }
  }
  return args;
}

std::vector<std::string> environmentArguments(const ExperimentRecord& e) {
  std::vector<std::string> argv{"--env", e.environment};
  const nlohmann::json config = nlohmann::json::parse(e.config);
  for (const auto& [k, v] : config["environment_params"].items()) {
    argv.push_back("--env-param");
    argv.push_back(k + "=" + v.get<std::string>());
  }
  return argv;
}

std::string defaultScriptDir() {
  if (const char* env = std::getenv("LESPLAN_TOOLS_DIR")) return env;
  return LESPLAN_TOOLS_DIR;
}

std::vector<std::string> makePlots(const PlotOptions& o) {
  const std::string scriptDir = o.scriptDir.empty() ? defaultScriptDir() : o.scriptDir;
  BenchmarkDatabase db(o.database, false);
  const std::vector<ExperimentRecord> experiments = db.experiments(o.experiment);
  if (experiments.empty()) throw Error("no experiment to plot in '" + o.database + "'");
  std::filesystem::create_directories(o.directory);
  const std::string listFile = (std::filesystem::path(o.directory) / "figures.txt").string();
  std::vector<std::string> argv{
      o.python, scriptDir + "/plot_bench.py", o.database, "--output", o.directory, "--list",
      listFile};
  if (!o.experiment.empty()) {
    argv.push_back("--experiment");
    argv.push_back(o.experiment);
  }
  runCommand(argv, "plot_bench.py");
  std::vector<std::string> files;
  std::ifstream list(listFile);
  for (std::string line; std::getline(list, line);) files.push_back(line);
  if (!o.trees) return files;
  std::map<std::string, ExperimentRecord> latest;
  for (const ExperimentRecord& e : experiments) latest[e.name] = e;
  for (const auto& [name, e] : latest) {
    if (e.dimension != 2) continue;
    for (const std::string& f : plotTrees(db, e, o, scriptDir)) files.push_back(f);
  }
  return files;
}

}  // namespace lesplan::bench
