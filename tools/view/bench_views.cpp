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
#include "bench_lib/plot_runner.h"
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
  if (summary.is_discarded()) return note;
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

std::string safeName(std::string s) {
  std::replace(s.begin(), s.end(), '/', '_');
  return s;
}

/// The page of one experiment, or nothing when no pipeline could be shown.
std::optional<std::string> experimentView(bench::BenchmarkDatabase& db,
                                          const bench::ExperimentRecord& e,
                                          const BenchViewOptions& o) {
  const fs::path base = fs::path(o.directory) / "views";
  std::vector<ViewRun> runs;
  std::vector<std::string> skipped;
  for (const bench::PlannerRecord& p : db.planners(e.id)) {
    if (p.name.rfind("ompl:", 0) == 0 || p.settings.find("planner = ompl:") != std::string::npos) {
      skipped.push_back(p.name);
      continue;
    }
    const std::optional<BestTrial> b = bestTrial(db, e.id, p.id);
    if (!b) continue;
    const fs::path runDir = base / safeName(e.name) / safeName(p.name);
    std::vector<std::string> argv{o.lesplan, "plan", "--quiet"};
    for (const std::string& a : bench::environmentArguments(e)) argv.push_back(a);
    for (const std::string& a : bench::planArguments(p)) argv.push_back(a);
    argv.insert(argv.end(), {"--seed", std::to_string(b->seed), "--time",
                             number(4 * e.timeLimit + 10), "--out", runDir.string()});
    if (b->iterations) argv.insert(argv.end(), {"--iterations", std::to_string(*b->iterations)});
    bench::runCommand(argv, "re-run of the best trial of " + p.name + " on " + e.name, true);
    runs.push_back({runDir, p.name, rerunNote(*b, runDir)});
  }
  if (runs.empty()) return std::nullopt;
  if (!skipped.empty()) {
    std::string list;
    for (const std::string& s : skipped) list += (list.empty() ? "" : ", ") + s;
    runs.front().note += "\nnot shown (OMPL pipelines, which lesplan plan does not run): " + list;
  }
  ViewPageOptions page;
  page.threeDir = o.threeDir;
  page.title = "lesplan bench: " + e.name + ", the best trial of each pipeline";
  const fs::path file = base / (safeName(e.name) + ".html");
  bench::writeFileAtomically(file, viewPage(runs, page));
  return file.string();
}

}  // namespace

std::vector<std::string> writeBenchViews(const BenchViewOptions& o) {
  bench::BenchmarkDatabase db(o.database, false);
  std::map<std::string, bench::ExperimentRecord> latest;
  for (const bench::ExperimentRecord& e : db.experiments(o.experiment)) latest[e.name] = e;
  std::vector<std::string> files;
  for (const auto& [name, e] : latest) {
    if (auto f = experimentView(db, e, o)) files.push_back(*f);
  }
  return files;
}

}  // namespace lesplan::view
