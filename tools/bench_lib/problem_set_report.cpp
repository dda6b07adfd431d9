#include "bench_lib/problem_set_report.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>

#include "bench_lib/csv_text.h"
#include "bench_lib/statistics.h"

namespace lesplan::bench {
namespace {

/// One run of one pipeline on one problem.
struct ProblemRun {
  std::string problem, scene, request;
  int trial = 0;
  bool solved = false;
  double firstSolutionTime = kInfinity;
  double firstSolutionCost = kInfinity;
  double bestCost = kInfinity;
};

/// Runs of one pipeline over a problem set, and the set's budget.
struct PipelineRuns {
  std::vector<ProblemRun> runs;
  double budget = 0.0;
};

nlohmann::json configOf(const ExperimentRecord& e) {
  try {
    return nlohmann::json::parse(e.config);
  } catch (const nlohmann::json::exception&) {
    return nlohmann::json::object();
  }
}

std::string text(const nlohmann::json& j, const char* key) {
  return j.contains(key) && j[key].is_string() ? j[key].get<std::string>() : std::string();
}

double orInfinity(const SqliteStatement& s, int column) {
  return s.isNull(column) ? kInfinity : s.columnDouble(column);
}

void loadProblemRuns(BenchmarkDatabase& db, const ExperimentRecord& e, const PlannerRecord& p,
                     PipelineRuns& into) {
  const nlohmann::json config = configOf(e);
  const nlohmann::json params = config.value("environment_params", nlohmann::json::object());
  SqliteStatement s = db.connection().prepare(
      "SELECT trial, solved, first_solution_time, first_solution_cost, best_cost FROM runs "
      "WHERE experimentid = ? AND plannerid = ? ORDER BY trial, id");
  s.bind(1, e.id).bind(2, p.id);
  while (s.step()) {
    ProblemRun r{text(config, "problem"), text(params, "scene"), text(params, "request")};
    r.trial = static_cast<int>(s.columnInt(0));
    r.firstSolutionTime = orInfinity(s, 2);
    r.solved = s.columnInt(1) != 0 && r.firstSolutionTime <= e.timeLimit;
    r.firstSolutionCost = orInfinity(s, 3);
    r.bestCost = orInfinity(s, 4);
    into.runs.push_back(std::move(r));
  }
  into.budget = e.timeLimit;
}

std::string num(double v) {
  if (!std::isfinite(v)) return "inf";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.4g", v);
  return buf;
}

/// (solved fraction, TTFS median, TTFS p95, initial cost median, final cost median, problems).
struct SetSummary {
  double solved = 0, ttfsMedian = 0, ttfsP95 = 0, initialCost = kInfinity, finalCost = kInfinity;
  std::size_t problems = 0;
};

SetSummary summarise(const PipelineRuns& p) {
  std::vector<double> ttfs, initial, final;
  std::map<std::string, int> problems;
  std::size_t solved = 0;
  for (const ProblemRun& r : p.runs) {
    ++problems[r.problem];
    ttfs.push_back(r.solved ? r.firstSolutionTime : p.budget);
    if (!r.solved) continue;
    ++solved;
    initial.push_back(r.firstSolutionCost);
    final.push_back(r.bestCost);
  }
  SetSummary s;
  s.problems = problems.size();
  if (p.runs.empty()) return s;
  s.solved = static_cast<double>(solved) / static_cast<double>(p.runs.size());
  s.ttfsMedian = median(ttfs);
  s.ttfsP95 = quantile(ttfs, 0.95);
  if (!initial.empty()) s.initialCost = median(initial);
  if (!final.empty()) s.finalCost = median(final);
  return s;
}

}  // namespace

std::string problemSetOf(const ExperimentRecord& experiment) {
  return text(configOf(experiment), "problem_set");
}

std::string problemSetsCsvHeader() {
  return "problem_set,pipeline,problems,runs,solved_fraction,first_solution_time_median,"
         "first_solution_time_p95,initial_cost_median,final_cost_median,invalid_problems\n";
}

std::string problemsCsvHeader() {
  return "problem_set,problem,scene,request,pipeline,trial,solved,first_solution_time,"
         "first_solution_cost,final_cost\n";
}

namespace {

/// The Markdown of a set's invalid problems: how many, and each id with its reason.
std::string invalidProblemsMd(const std::vector<const ExperimentRecord*>& invalid) {
  if (invalid.empty()) return {};
  std::string md = "\nInvalid problems (recorded, not run; not in the table): " +
                   std::to_string(invalid.size()) + "\n\n| problem | reason |\n|---|---|\n";
  for (const ExperimentRecord* e : invalid) {
    md += "| " + markdownCell(text(configOf(*e), "problem")) + " | " + markdownCell(e->invalid) +
          " |\n";
  }
  return md;
}

}  // namespace

void summariseProblemSets(BenchmarkDatabase& db, const std::vector<ExperimentRecord>& experiments,
                          std::string& md, std::string& sets, std::string& problems) {
  std::map<std::string, std::map<std::string, PipelineRuns>> bySet;
  std::map<std::string, std::vector<const ExperimentRecord*>> invalidBySet;
  for (const ExperimentRecord& e : experiments) {
    const std::string set = problemSetOf(e);
    if (set.empty()) continue;
    bySet[set];  // a set of invalid problems only still gets its section
    if (!e.invalid.empty()) {
      invalidBySet[set].push_back(&e);
      continue;
    }
    for (const PlannerRecord& p : db.planners(e.id)) loadProblemRuns(db, e, p, bySet[set][p.name]);
  }
  for (const auto& [set, pipelines] : bySet) {
    const std::vector<const ExperimentRecord*>& invalid = invalidBySet[set];
    md += "\n## Problem set " + set +
          "\n\nSolved: runs with a solution within the budget. Time to first solution over all "
          "runs, an unsolved run counted as the budget; costs: medians over the solved runs.\n\n"
          "| pipeline | problems | runs | solved | first solution median (s) | 95th percentile "
          "(s) | initial cost | final cost |\n|---|---|---|---|---|---|---|---|\n";
    for (const auto& [name, runs] : pipelines) {
      const SetSummary s = summarise(runs);
      md += "| " + markdownCell(name) + " | " + std::to_string(s.problems) + " | " +
            std::to_string(runs.runs.size()) + " | " + num(100.0 * s.solved) + " % | " +
            num(s.ttfsMedian) + " | " + num(s.ttfsP95) + " | " + num(s.initialCost) + " | " +
            num(s.finalCost) + " |\n";
      sets += csvQuoted(set) + "," + csvQuoted(name) + "," + std::to_string(s.problems) + "," +
              std::to_string(runs.runs.size()) + "," + num(s.solved) + "," + num(s.ttfsMedian) +
              "," + num(s.ttfsP95) + "," + num(s.initialCost) + "," + num(s.finalCost) + "," +
              std::to_string(invalid.size()) + "\n";
      for (const ProblemRun& r : runs.runs) {
        problems += csvQuoted(set) + "," + csvQuoted(r.problem) + "," + csvQuoted(r.scene) + "," +
                    csvQuoted(r.request) + "," + csvQuoted(name) + "," + std::to_string(r.trial) +
                    "," + (r.solved ? "1" : "0") + "," + num(r.firstSolutionTime) + "," +
                    num(r.firstSolutionCost) + "," + num(r.bestCost) + "\n";
      }
    }
    md += invalidProblemsMd(invalid);
  }
}

}  // namespace lesplan::bench
