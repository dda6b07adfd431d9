#include "bench_lib/report_writer.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>

#include "bench_lib/csv_text.h"
#include "bench_lib/problem_set_report.h"
#include "bench_lib/statistics.h"
#include "bench_lib/write_file_atomically.h"
#include "lesplan/lesplan.h"

namespace lesplan::bench {

std::vector<RunRecord> loadRuns(BenchmarkDatabase& db, std::int64_t experimentId,
                                std::int64_t plannerId) {
  SqliteConnection& c = db.connection();
  SqliteStatement runs = c.prepare(
      "SELECT id, trial, solved, best_cost, first_solution_time, iterations, time FROM runs "
      "WHERE experimentid = ? AND plannerid = ? ORDER BY trial, id");
  runs.bind(1, experimentId).bind(2, plannerId);
  SqliteStatement progress =
      c.prepare("SELECT time, best_cost FROM progress WHERE runid = ? ORDER BY time");
  std::vector<RunRecord> out;
  while (runs.step()) {
    RunRecord r;
    r.trial = static_cast<int>(runs.columnInt(1));
    r.solved = runs.columnInt(2) != 0;
    r.bestCost = runs.columnDouble(3);
    r.firstSolutionTime = runs.columnDouble(4);
    r.iterations = runs.isNull(5) ? std::nan("") : runs.columnDouble(5);  // NULL: not reported
    r.time = runs.isNull(6) ? 0.0 : runs.columnDouble(6);
    progress.bind(1, runs.columnInt(0));
    while (progress.step())
      r.progress.emplace_back(progress.columnDouble(0), progress.columnDouble(1));
    progress.reset();
    out.push_back(std::move(r));
  }
  return out;
}

double costAt(const RunRecord& run, double t, double period, double budget) {
  if (t >= budget * (1.0 - 1e-9)) return run.solved ? run.bestCost : kInfinity;
  double cost = kInfinity;
  for (const auto& [time, c] : run.progress) {
    if (time > t + period / 2.0) break;
    cost = c;
  }
  return cost;
}

double referenceCostOf(const ExperimentRecord& e, const ReportOptions& options) {
  const double none = std::nan("");
  const auto it = options.referenceCosts.find(e.environment);
  const auto& environments = builtinRegistries().environments;
  if (it == options.referenceCosts.end() || !environments.contains(e.environment)) return none;
  const nlohmann::json config = nlohmann::json::parse(e.config, nullptr, false);
  if (!config.is_object() || !config.contains("environment_params")) return none;
  nlohmann::json defaults = nlohmann::json::object();
  const Params resolved =
      resolveParams(environments.entry(e.environment).params, {}, "environment");
  for (const auto& [key, value] : resolved.values()) defaults[key] = formatParamValue(value);
  return config["environment_params"] == defaults ? it->second : none;
}

namespace {

struct PlannerData {
  PlannerRecord planner;
  std::vector<RunRecord> runs;
};

struct Checkpoint {
  double fraction;
  double time;
};

std::string num(double v, const char* fmt = "%.4g") {
  if (std::isnan(v)) return "n/a";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

std::vector<double> costsAt(const PlannerData& p, const Checkpoint& c, const ExperimentRecord& e) {
  std::vector<double> out;
  for (const RunRecord& r : p.runs) out.push_back(costAt(r, c.time, e.period, e.timeLimit));
  return out;
}

/// Mean over runs of iterations / planning time; NaN when the planner reports no iterations.
double meanIterationRate(const PlannerData& p) {
  if (p.runs.empty()) return 0.0;
  double rate = 0.0;
  for (const RunRecord& r : p.runs) rate += r.time > 0.0 ? r.iterations / r.time : 0.0;
  return rate / static_cast<double>(p.runs.size());
}

/// The pipeline that iteration rates are compared against when the experiment has it: OMPL's
/// RRT# run in the same experiment.
constexpr const char* kRateReference = "ompl:RRTsharp";

/// "a / b" as "1.23x", or "n/a".
std::string ratio(double a, double b) {
  if (!(b > 0.0) || std::isnan(a)) return "n/a";
  return num(a / b, "%.2f") + "x";
}

/// The rows of one experiment: one per pipeline; appends to the Markdown and the CSV.
void summarise(const ExperimentRecord& e, const std::vector<PlannerData>& planners,
               const std::vector<Checkpoint>& checkpoints, double reference, std::string& md,
               std::string& csv) {
  const bool withReference = !std::isnan(reference);
  md += "\n## " + e.name + "\n\nEnvironment `" + e.environment + "`, budget " + num(e.timeLimit) +
        " s, progress every " + num(e.period) + " s.";
  if (withReference) {
    md += " Reference cost " + num(reference, "%.6f") +
          " (an upper bound of the optimum, `lesplan reference-cost`).";
  }
  md += "\n\n";
  double referenceRate = std::nan("");
  for (const PlannerData& p : planners) {
    if (p.planner.name == kRateReference) referenceRate = meanIterationRate(p);
  }
  const bool withRatio = !std::isnan(referenceRate);
  md += "| pipeline | runs | success | first solution [s] (median) | iterations/s |";
  if (withRatio) md += std::string(" iterations/s vs ") + kRateReference + " |";
  for (const Checkpoint& c : checkpoints) md += " cost @ " + num(c.time) + " s: median [Q1, Q3] |";
  if (withReference) md += " cost / reference |";
  md += withRatio ? "\n|---|---|---|---|---|---|" : "\n|---|---|---|---|---|";
  for (std::size_t i = 0; i < checkpoints.size() + (withReference ? 1 : 0); ++i) md += "---|";
  md += "\n";
  for (const PlannerData& p : planners) {
    std::vector<double> first;
    double solved = 0.0;
    for (const RunRecord& r : p.runs) {
      first.push_back(r.firstSolutionTime);
      solved += r.solved ? 1.0 : 0.0;
    }
    const double n = static_cast<double>(p.runs.size());
    const double success = n > 0 ? solved / n : 0.0;
    const double rate = meanIterationRate(p);
    const double firstMedian = median(first);
    md += "| " + markdownCell(p.planner.name) + " | " + std::to_string(p.runs.size()) + " | " +
          num(100.0 * success, "%.0f") + " % | " + num(firstMedian) + " | " + num(rate, "%.0f") +
          " |";
    if (withRatio) md += " " + ratio(rate, referenceRate) + " |";
    for (const Checkpoint& c : checkpoints) {
      const std::vector<double> costs = costsAt(p, c, e);
      const double q1 = quantile(costs, 0.25);
      const double q2 = median(costs);
      const double q3 = quantile(costs, 0.75);
      md += " " + num(q2, "%.5g") + " [" + num(q1, "%.5g") + ", " + num(q3, "%.5g") + "] |";
      csv += csvField(e.name) + "," + csvField(e.environment) + "," + csvField(p.planner.name) +
             "," + std::to_string(p.runs.size()) + "," + num(success, "%.6g") + "," +
             num(firstMedian, "%.6g") + "," + num(rate, "%.6g") + "," + num(c.fraction, "%.6g") +
             "," + num(c.time, "%.6g") + "," + num(q2, "%.8g") + "," + num(q1, "%.8g") + "," +
             num(q3, "%.8g") + "," + (withReference ? num(q2 / reference, "%.8g") : "") + "\n";
    }
    if (withReference) {
      const Checkpoint end{1.0, e.timeLimit};
      md += " " + num(median(costsAt(p, end, e)) / reference, "%.4f") + " |";
    }
    md += "\n";
  }
}

void compare(const ExperimentRecord& e, const std::vector<PlannerData>& planners,
             const std::vector<Checkpoint>& checkpoints, std::string& md, std::string& csv) {
  if (planners.size() < 2) return;
  md +=
      "\nMann-Whitney U (two-sided; unsolved runs rank as +inf cost; U counts pairs where A's "
      "cost > B's, so a small U means A is better):\n\n";
  md += "| checkpoint [s] | A | B | n_A | n_B | U_A | z | p |\n|---|---|---|---|---|---|---|---|\n";
  for (const Checkpoint& c : checkpoints) {
    for (std::size_t i = 0; i < planners.size(); ++i) {
      const std::vector<double> a = costsAt(planners[i], c, e);
      for (std::size_t j = i + 1; j < planners.size(); ++j) {
        const std::vector<double> b = costsAt(planners[j], c, e);
        const MannWhitneyResult t = mannWhitneyU(a, b);
        md += "| " + num(c.time) + " | " + markdownCell(planners[i].planner.name) + " | " +
              markdownCell(planners[j].planner.name) + " | " + std::to_string(a.size()) + " | " +
              std::to_string(b.size()) + " | " + num(t.u1, "%.1f") + " | " +
              (t.exact ? std::string("exact") : num(t.z, "%.3f")) + " | " + num(t.p, "%.3g") +
              " |\n";
        csv += csvField(e.name) + "," + csvField(e.environment) + "," + num(c.fraction, "%.6g") +
               "," + num(c.time, "%.6g") + "," + csvField(planners[i].planner.name) + "," +
               csvField(planners[j].planner.name) + "," + std::to_string(a.size()) + "," +
               std::to_string(b.size()) + "," + num(t.u1, "%.6g") + "," + num(t.z, "%.6g") + "," +
               num(t.p, "%.6g") + "," + (t.exact ? "1" : "0") + "," + num(median(a), "%.8g") + "," +
               num(median(b), "%.8g") + "\n";
      }
    }
  }
}

/// The latest row of each experiment name matching the filter.
std::vector<ExperimentRecord> latestExperiments(BenchmarkDatabase& db, const std::string& filter) {
  std::map<std::string, ExperimentRecord> latest;
  for (ExperimentRecord& e : db.experiments(filter)) latest[e.name] = std::move(e);
  std::vector<ExperimentRecord> out;
  for (auto& [name, e] : latest) out.push_back(std::move(e));
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.id < b.id; });
  if (out.empty()) {
    throw Error("no experiment" + (filter.empty() ? std::string() : " named '" + filter + "'") +
                " in '" + db.connection().path() + "'");
  }
  return out;
}

/// `v`, or null when it is not finite (JSON has no infinity or NaN).
nlohmann::json finiteOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }

/// One pipeline's row of the summary table at the end of the budget.
nlohmann::json pipelineJson(const ExperimentRecord& e, const PlannerData& p, double reference) {
  std::vector<double> first;
  std::size_t solved = 0;
  for (const RunRecord& r : p.runs) {
    first.push_back(r.firstSolutionTime);
    solved += r.solved ? 1 : 0;
  }
  const double n = static_cast<double>(p.runs.size());
  const std::vector<double> costs = costsAt(p, {1.0, e.timeLimit}, e);
  const double costMedian = median(costs);
  return {{"pipeline", p.planner.name},
          {"runs", p.runs.size()},
          {"solved", solved},
          {"success_rate", n > 0 ? finiteOrNull(static_cast<double>(solved) / n) : nullptr},
          {"first_solution_time_median", finiteOrNull(median(first))},
          {"cost_median", finiteOrNull(costMedian)},
          {"cost_q1", finiteOrNull(quantile(costs, 0.25))},
          {"cost_q3", finiteOrNull(quantile(costs, 0.75))},
          {"iterations_per_second", finiteOrNull(meanIterationRate(p))},
          {"cost_median_over_reference", finiteOrNull(costMedian / reference)}};
}

}  // namespace

nlohmann::json reportSummaryJson(BenchmarkDatabase& db, const ReportOptions& options) {
  nlohmann::json out = nlohmann::json::array();
  for (const ExperimentRecord& e : latestExperiments(db, options.experiment)) {
    const double reference = referenceCostOf(e, options);
    nlohmann::json pipelines = nlohmann::json::array();
    for (PlannerRecord& p : db.planners(e.id)) {
      const PlannerData data{p, loadRuns(db, e.id, p.id)};
      pipelines.push_back(pipelineJson(e, data, reference));
    }
    out.push_back({{"name", e.name},
                   {"environment", e.environment},
                   {"time_limit", e.timeLimit},
                   {"invalid", e.invalid.empty() ? nlohmann::json() : nlohmann::json(e.invalid)},
                   {"pipelines", pipelines}});
  }
  return out;
}

std::string writeReport(BenchmarkDatabase& db, const std::string& directory,
                        const ReportOptions& options) {
  std::string md = "# Benchmark report: " + db.connection().path() +
                   "\n\nCosts are the best solution cost at each checkpoint of planning time; a "
                   "run without a solution yet counts as +inf (in medians, quartiles and the "
                   "ranks of the Mann-Whitney test). First-solution time: median over all runs "
                   "(+inf when unsolved). Iterations/s: mean over runs.\n";
  std::string csv =
      "experiment,environment,pipeline,runs,success_rate,first_solution_time_median,"
      "iterations_per_second,checkpoint_fraction,checkpoint_time,cost_median,"
      "cost_q1,cost_q3,cost_median_over_reference\n";
  std::string mw =
      "experiment,environment,checkpoint_fraction,checkpoint_time,pipeline_a,"
      "pipeline_b,n_a,n_b,u_a,z,p,exact,median_a,median_b\n";
  const std::vector<ExperimentRecord> experiments = latestExperiments(db, options.experiment);
  std::string sets = problemSetsCsvHeader(), problems = problemsCsvHeader();
  summariseProblemSets(db, experiments, md, sets, problems);
  for (const ExperimentRecord& e : experiments) {
    // A problem of a set is summarised with its set (the CSV files keep every problem's rows).
    std::string perProblemMd;
    std::string& section = problemSetOf(e).empty() ? md : perProblemMd;
    std::vector<PlannerData> planners;
    for (PlannerRecord& p : db.planners(e.id)) {
      std::vector<RunRecord> runs = loadRuns(db, e.id, p.id);
      planners.push_back({std::move(p), std::move(runs)});
    }
    std::vector<Checkpoint> checkpoints;
    for (double f : options.fractions) checkpoints.push_back({f, f * e.timeLimit});
    summarise(e, planners, checkpoints, referenceCostOf(e, options), section, csv);
    compare(e, planners, checkpoints, section, mw);
  }
  std::filesystem::create_directories(directory);
  const std::filesystem::path dir(directory);
  writeFileAtomically(dir / "report.md", md);
  writeFileAtomically(dir / "summary.csv", csv);
  writeFileAtomically(dir / "mann_whitney.csv", mw);
  if (problems != problemsCsvHeader()) {
    writeFileAtomically(dir / "problem_sets.csv", sets);
    writeFileAtomically(dir / "problems.csv", problems);
  }
  return md;
}

}  // namespace lesplan::bench
