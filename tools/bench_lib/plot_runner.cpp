#include "bench_lib/plot_runner.h"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "bench_lib/benchmark_database.h"
#include "bench_lib/output_paths.h"
#include "bench_lib/stored_pipeline.h"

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

/// One representative trial to run and draw, its arguments checked before any runs.
struct TreeRun {
  std::filesystem::path dir;
  std::vector<std::string> argv;
  std::string what;
};

/// The representative trials (seed = the experiment's base seed) of each lesplan pipeline of a
/// 2-D experiment, each in DIRECTORY/trees/<experiment>/<pipeline>/; throws Error for a stored
/// setting that is refused (stored_pipeline.h) or a directory outside o.directory.
std::vector<TreeRun> treeRuns(BenchmarkDatabase& db, const ExperimentRecord& e,
                              const PlotOptions& o, const Registries& registries) {
  const std::filesystem::path base =
      std::filesystem::path(o.directory) / "trees" / safePathComponent(e.name);
  const std::vector<std::string> environment = environmentArguments(e, registries);
  const double seconds = o.treeSeconds > 0 ? o.treeSeconds : e.timeLimit;
  std::vector<TreeRun> out;
  for (const PlannerRecord& p : db.planners(e.id)) {
    if (isOmplPlanner(p)) continue;
    TreeRun run{requireInside(o.directory, base / safePathComponent(p.name)),
                {o.lesplan, "plan", "--quiet"},
                "representative trial of " + p.name + " on " + e.environment};
    for (const auto& part :
         {pluginArguments(o.plugins), environment, planArguments(p, registries),
          std::vector<std::string>{"--seed", baseSeed(e), "--time", std::to_string(seconds),
                                   "--out", run.dir.string()}}) {
      run.argv.insert(run.argv.end(), part.begin(), part.end());
    }
    out.push_back(std::move(run));
  }
  return out;
}

/// Checks the stored settings of every lesplan pipeline of `experiments` (stored_pipeline.h);
/// throws Error naming the database and the first refused setting.
void checkStoredPipelines(BenchmarkDatabase& db, const std::vector<ExperimentRecord>& experiments,
                          const Registries& registries, const std::string& database) {
  for (const ExperimentRecord& e : experiments) {
    for (const PlannerRecord& p : db.planners(e.id)) {
      if (isOmplPlanner(p)) continue;
      try {
        (void)planArguments(p, registries);
      } catch (const Error& err) {
        throw Error("database '" + database + "' refused: " + err.what());
      }
    }
  }
}

/// The representative trials of every 2-D experiment (the latest row of each name), all checked
/// before the first runs; throws Error naming the database and what is refused.
std::vector<TreeRun> allTreeRuns(BenchmarkDatabase& db,
                                 const std::vector<ExperimentRecord>& experiments,
                                 const PlotOptions& o, const Registries& registries) {
  std::map<std::string, ExperimentRecord> latest;
  for (const ExperimentRecord& e : experiments) latest[e.name] = e;
  std::vector<TreeRun> runs;
  for (const auto& [name, e] : latest) {
    if (e.dimension != 2) continue;
    try {
      for (TreeRun& r : treeRuns(db, e, o, registries)) runs.push_back(std::move(r));
    } catch (const Error& err) {
      throw Error("database '" + o.database + "' refused: " + err.what());
    }
  }
  return runs;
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

std::vector<std::string> pluginArguments(const std::vector<std::string>& plugins) {
  std::vector<std::string> args;
  for (const std::string& p : plugins) args.insert(args.end(), {"--plugin", p});
  return args;
}

std::string defaultScriptDir() {
  if (const char* env = std::getenv("LESPLAN_TOOLS_DIR")) return env;
  return LESPLAN_TOOLS_DIR;
}

std::vector<std::string> makePlots(const PlotOptions& o, const Registries& registries) {
  const std::string scriptDir = o.scriptDir.empty() ? defaultScriptDir() : o.scriptDir;
  BenchmarkDatabase db(o.database, false);
  const std::vector<ExperimentRecord> experiments = db.experiments(o.experiment);
  if (experiments.empty()) throw Error("no experiment to plot in '" + o.database + "'");
  checkStoredPipelines(db, experiments, registries, o.database);
  const std::vector<TreeRun> trees =
      o.trees ? allTreeRuns(db, experiments, o, registries) : std::vector<TreeRun>{};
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
  for (const TreeRun& t : trees) {
    runCommand(t.argv, t.what, true);
    runCommand({o.python, scriptDir + "/plot_plan.py", t.dir.string(), "--output", t.dir.string()},
               "plot_plan.py");
    files.push_back((t.dir / "tree.png").string());
  }
  return files;
}

}  // namespace lesplan::bench
