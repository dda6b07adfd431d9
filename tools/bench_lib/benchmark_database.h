#pragma once
/// @file benchmark_database.h
/// The results database: OMPL's benchmark schema (experiments, plannerConfigs, runs, progress,
/// enums, and the views ompl_benchmark_statistics builds) plus this project's own columns.

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "bench_lib/sqlite_connection.h"
#include "bench_lib/trial_runner.h"

namespace lesplan::bench {

/// One row of `experiments` (one environment of one experiment file).
struct ExperimentRecord {
  std::int64_t id = 0;
  std::string name;  // "BENCH/ENVIRONMENT"
  std::string benchName;
  std::string environment;
  std::string configHash;
  std::string config;  // resolved JSON
  double totalTime = 0.0;
  double timeLimit = 0.0;
  std::int64_t runCount = 0;
  std::string version;
  std::string hostname;
  std::string cpuinfo;
  std::string date;
  std::string seed;
  std::string setup;
  double period = 0.05;
  std::int64_t dimension = 0;
};

struct PlannerRecord {
  std::int64_t id = 0;
  std::string name;
  std::string settings;  // "k = v\n;k = v\n;" exactly as ompl_benchmark_statistics stores it
};

/// OMPL's settings text of common properties: each "name = value" line with its newline and ';'.
[[nodiscard]] std::string plannerSettingsText(
    const std::vector<std::pair<std::string, std::string>>& properties);
/// The inverse: "name = value" pairs of a settings text.
[[nodiscard]] std::vector<std::pair<std::string, std::string>> parsePlannerSettings(
    const std::string& settings);

class BenchmarkDatabase final {
 public:
  /// Opens the database; with `create`, creates the file and the schema when missing.
  BenchmarkDatabase(const std::string& path, bool create);

  /// The experiment named `record.name` with `record.configHash`, created when missing (its id
  /// is returned; runcount is raised to record.runCount).
  std::int64_t findOrCreateExperiment(const ExperimentRecord& record);
  std::int64_t findOrCreatePlanner(const std::string& name, const std::string& settings);
  /// Trial indices already stored for (experiment, planner).
  [[nodiscard]] std::set<int> completedTrials(std::int64_t experimentId, std::int64_t plannerId);
  /// Stores a finished trial, its progress and counters, in one transaction.
  void insertRun(std::int64_t experimentId, std::int64_t plannerId, const TrialResult& result);
  void addTotalTime(std::int64_t experimentId, double seconds);

  /// Experiments, ordered by id; with a filter, those whose name, bench name or environment is it.
  [[nodiscard]] std::vector<ExperimentRecord> experiments(const std::string& filter = "");
  /// Planner configurations with runs in the experiment, ordered by id.
  [[nodiscard]] std::vector<PlannerRecord> planners(std::int64_t experimentId);

  [[nodiscard]] SqliteConnection& connection() { return db_; }

 private:
  void createSchema();
  void ensureCounterColumns(const CounterList& counters);

  SqliteConnection db_;
  std::set<std::string> runColumns_;
};

/// The run-column name of a module counter ("informed_rejections" stays as it is; characters
/// other than [A-Za-z0-9_] become '_').
[[nodiscard]] std::string counterColumn(const std::string& counter);

}  // namespace lesplan::bench
