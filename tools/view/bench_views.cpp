#include "view/bench_views.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>

#include "bench_lib/benchmark_database.h"
#include "bench_lib/output_paths.h"
#include "bench_lib/plot_runner.h"
#include "bench_lib/problem_set_report.h"
#include "bench_lib/stored_pipeline.h"
#include "bench_lib/write_file_atomically.h"
#include "view/view_page.h"

namespace lesplan::view {
namespace {

namespace fs = std::filesystem;

/// The trial a view shows: the best solved one, else the first.
struct BestTrial {
  std::int64_t trial = 0;
  std::int64_t seed = 0;
  bool solved = false;
  double bestCost = kInfinity;
  std::optional<std::int64_t> iterations;
};

std::optional<BestTrial> bestTrial(bench::BenchmarkDatabase& db, std::int64_t experiment,
                                   std::int64_t planner) {
  bench::SqliteStatement s = db.connection().prepare(
      "SELECT trial, seed, solved, best_cost, iterations FROM runs "
      "WHERE experimentid = ? AND plannerid = ? "
      "ORDER BY solved DESC, CASE WHEN solved THEN best_cost END, trial LIMIT 1");
  s.bind(1, experiment).bind(2, planner);
  if (!s.step()) return std::nullopt;
  BestTrial b;
  b.trial = s.columnInt(0);
  b.seed = s.columnInt(1);
  b.solved = !s.isNull(2) && s.columnInt(2) != 0;
  if (!s.isNull(3)) b.bestCost = s.columnDouble(3);
  if (!s.isNull(4)) b.iterations = s.columnInt(4);
  return b;
}

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.9g", v);
  return buf;
}

/// The note of a re-run: what was run and whether it repeated the stored trial.
std::string rerunNote(const BestTrial& b, const fs::path& runDir) {
  std::string note =
      "trial " + std::to_string(b.trial) + " (seed " + std::to_string(b.seed) +
      (b.solved ? "), the best of the pipeline's trials, stored best cost " + number(b.bestCost)
                : "): no trial solved; the first trial is shown");
  std::ifstream in(runDir / "summary.json");
  const nlohmann::json summary = nlohmann::json::parse(in, nullptr, false);
  if (!summary.is_object() || !summary.contains("best_cost")) return note;
  const double rerun =
      summary["best_cost"].is_number() ? summary["best_cost"].get<double>() : kInfinity;
  note += "; re-run " + std::string(b.iterations
                                        ? "for its " + std::to_string(*b.iterations) + " iterations"
                                        : "for the time budget");
  if (rerun == b.bestCost || (!std::isfinite(rerun) && !b.solved)) {
    note += ": same best cost (the trial repeated)";
  } else {
    note += ": best cost " + number(rerun) + ", NOT the stored one (the re-run differs)";
  }
  return note;
}

/// One re-run of a best trial, its arguments checked before any runs.
struct Rerun {
  fs::path dir;
  std::vector<std::string> argv;
  std::string pipeline;
  BestTrial best;
};

/// The re-runs of one experiment, and the OMPL pipelines it does not show.
struct ExperimentReruns {
  std::vector<Rerun> runs;
  std::vector<std::string> skipped;
};

/// The environment arguments of experiment `e`: the given ones of its environment, else the
/// database's, checked.
std::vector<std::string> environment(const bench::ExperimentRecord& e, const BenchViewOptions& o,
                                     const Registries& registries) {
  const auto given = o.environments.find(e.environment);
  return given != o.environments.end() ? given->second : bench::environmentArguments(e, registries);
}

/// The re-runs of one experiment (one per lesplan pipeline with a trial); throws Error for a
/// stored setting that is refused (bench_lib/stored_pipeline.h) or a directory outside
/// o.directory.
ExperimentReruns reruns(bench::BenchmarkDatabase& db, const bench::ExperimentRecord& e,
                        const BenchViewOptions& o, const Registries& registries) {
  const fs::path base = fs::path(o.directory) / "views" / bench::safePathComponent(e.name);
  ExperimentReruns out;
  for (const bench::PlannerRecord& p : db.planners(e.id)) {
    if (bench::isOmplPlanner(p)) {
      out.skipped.push_back(p.name);
      continue;
    }
    const std::optional<BestTrial> b = bestTrial(db, e.id, p.id);
    if (!b) continue;
    Rerun r{bench::requireInside(o.directory, base / bench::safePathComponent(p.name)),
            {o.lesplan, "plan", "--quiet"},
            p.name,
            *b};
    for (const auto& part : {bench::pluginArguments(o.plugins), environment(e, o, registries),
                             bench::planArguments(p, registries)}) {
      r.argv.insert(r.argv.end(), part.begin(), part.end());
    }
    r.argv.insert(r.argv.end(), {"--seed", std::to_string(b->seed), "--time",
                                 number(4 * e.timeLimit + 10), "--out", r.dir.string()});
    if (b->iterations)
      r.argv.insert(r.argv.end(), {"--iterations", std::to_string(*b->iterations)});
    out.runs.push_back(std::move(r));
  }
  return out;
}

/// Checks every re-run of the experiments `latest` before the first runs; throws Error naming the
/// database and what is refused.
std::map<std::string, ExperimentReruns> allReruns(
    bench::BenchmarkDatabase& db, const std::map<std::string, bench::ExperimentRecord>& latest,
    const BenchViewOptions& o, const Registries& registries) {
  std::map<std::string, ExperimentReruns> out;
  for (const auto& [name, e] : latest) {
    try {
      out[name] = reruns(db, e, o, registries);
    } catch (const Error& err) {
      throw Error("database '" + o.database + "' refused: " + err.what());
    }
  }
  return out;
}

/// Runs the re-runs of one experiment and writes its page; nothing when no pipeline is shown.
std::optional<std::string> experimentView(const bench::ExperimentRecord& e,
                                          const ExperimentReruns& checked,
                                          const BenchViewOptions& o) {
  std::vector<ViewRun> runs;
  for (const Rerun& r : checked.runs) {
    bench::runCommand(r.argv, "re-run of the best trial of " + r.pipeline + " on " + e.name, true);
    runs.push_back({r.dir, r.pipeline, rerunNote(r.best, r.dir)});
  }
  if (runs.empty()) return std::nullopt;
  if (!checked.skipped.empty()) {
    std::string list;
    for (const std::string& s : checked.skipped) list += (list.empty() ? "" : ", ") + s;
    runs.front().note += "\nnot shown (OMPL pipelines, which lesplan plan does not run): " + list;
  }
  ViewPageOptions page;
  page.threeDir = o.threeDir;
  page.title = "lesplan bench: " + e.name + ", the best trial of each pipeline";
  const fs::path file = bench::requireInside(
      o.directory, fs::path(o.directory) / "views" / (bench::safePathComponent(e.name) + ".html"));
  bench::writeFileAtomically(file, viewPage(runs, page));
  return file.string();
}

/// Removes from `latest` the problems of problem sets without arguments in o.environments (their
/// files are not taken from the database), saying how many.
void skipUnknownProblems(std::map<std::string, bench::ExperimentRecord>& latest,
                         const BenchViewOptions& o) {
  const std::size_t skipped = std::erase_if(latest, [&o](const auto& entry) {
    return !bench::problemSetOf(entry.second).empty() &&
           !o.environments.contains(entry.second.environment);
  });
  if (skipped > 0) {
    std::printf("views: %zu problem(s) of problem sets not in the experiment file skipped\n",
                skipped);
  }
}

}  // namespace

std::vector<std::string> writeBenchViews(const BenchViewOptions& o, const Registries& registries) {
  bench::BenchmarkDatabase db(o.database, false);
  std::map<std::string, bench::ExperimentRecord> latest;
  for (const bench::ExperimentRecord& e : db.experiments(o.experiment)) latest[e.name] = e;
  skipUnknownProblems(latest, o);
  const auto checked = allReruns(db, latest, o, registries);
  std::vector<std::string> files;
  for (const auto& [name, e] : latest) {
    if (auto f = experimentView(e, checked.at(name), o)) files.push_back(*f);
  }
  return files;
}

}  // namespace lesplan::view
