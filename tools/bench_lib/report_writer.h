#pragma once
/// @file report_writer.h
/// `lesplan report`: per environment and pipeline, cost at time checkpoints (median, IQR),
/// success rate, first-solution time, iterations/s, and pairwise Mann-Whitney U tests.

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench_lib/benchmark_database.h"
#include "lesplan/environments/potential_environments.h"

namespace lesplan::bench {

/// What the report needs of one run.
struct RunRecord {
  int trial = 0;
  bool solved = false;
  double bestCost = kInfinity;
  double firstSolutionTime = kInfinity;
  double iterations = 0.0;  ///< NaN when the planner did not report iterations (NULL)
  double time = 0.0;
  /// (time, best cost) samples in time order; +inf before the first solution.
  std::vector<std::pair<double, double>> progress;
};

/// Runs of one planner in one experiment, ordered by trial.
[[nodiscard]] std::vector<RunRecord> loadRuns(BenchmarkDatabase& db, std::int64_t experimentId,
                                              std::int64_t plannerId);

/// The best cost of a run at planning time `t`: the last progress sample at or before the
/// checkpoint (samples are taken just after each multiple of `period`, so a sample counts for
/// checkpoint t when its time is <= t + period / 2); the final cost when t >= the budget;
/// +inf without a solution by then.
[[nodiscard]] double costAt(const RunRecord& run, double t, double period, double budget);

struct ReportOptions {
  /// Checkpoints as fractions of the time budget.
  std::vector<double> fractions{0.1, 0.25, 0.5, 1.0};
  std::string experiment;  // filter (empty: all); the latest row per experiment name is used
  /// Reference costs by environment name (upper bounds of the optimal costs; by default the
  /// registered environments', referenceCosts()). An experiment whose environment has one and
  /// ran at the registered environment's default parameters gets the column "cost / reference":
  /// the median final cost over the reference (and summary.csv the median at each checkpoint
  /// over it, column cost_median_over_reference; empty otherwise).
  std::map<std::string, double> referenceCosts = ::lesplan::referenceCosts();
};

/// The reference cost that applies to experiment `e`: options.referenceCosts of its environment
/// when e's resolved configuration (ExperimentRecord::config, "environment_params") equals the
/// default parameters of the registered environment of that name; NaN otherwise (no reference,
/// other parameters, an unregistered name, or a configuration without environment_params).
[[nodiscard]] double referenceCostOf(const ExperimentRecord& e, const ReportOptions& options);

/// The report's summary table as JSON, one object per experiment row (the latest of each name
/// that matches options.experiment): {"name", "environment", "time_limit", "invalid" (the reason
/// a problem of a problem set did not run, else null), "pipelines": [{"pipeline", "runs",
/// "solved", "success_rate", "first_solution_time_median", "cost_median", "cost_q1", "cost_q3"
/// (final costs), "iterations_per_second", "cost_median_over_reference"}]}. Medians are over all
/// runs, unsolved ones counting as +inf; a number that is not finite (+inf, NaN) is null. Throws
/// Error when no experiment matches.
[[nodiscard]] nlohmann::json reportSummaryJson(BenchmarkDatabase& db, const ReportOptions& options);

/// Writes DIR/report.md, DIR/summary.csv and DIR/mann_whitney.csv; returns the Markdown.
std::string writeReport(BenchmarkDatabase& db, const std::string& directory,
                        const ReportOptions& options);

}  // namespace lesplan::bench
