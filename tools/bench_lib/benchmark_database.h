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
  std::string config;    // resolved JSON
  std::string fileHash;  // experimentFileHash() of the experiment file that last ran into it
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
  std::int64_t dimension = 0;  // 0 for an invalid problem that does not load
  /// Column `invalid`: empty (NULL) for an environment whose trials run; for a problem of a
  /// problem set that is invalid (it does not load, or its start or goal is in collision), the
  /// reason: the row records the problem, and no trial runs on it (it has no runs rows).
  std::string invalid;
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

/// One trial of one planner configuration in one experiments row (a row is one environment, or
/// one problem of a problem set): the unit of work that is claimed, run and stored once (`runs`
/// is UNIQUE on it).
struct TrialKey {
  std::int64_t experimentId = 0;
  std::int64_t plannerId = 0;
  int trial = 0;
};

/// What resume needs of a stored run.
struct StoredTrial {
  int trial = 0;
  RunStatus status = RunStatus::kUnknown;
  int retries = 0;  ///< earlier runs of the trial that crashed and were replaced by this one
  std::string error;
};

/// A process that claims trials: its host, pid and start time (to tell a dead owner on the same
/// host, also when its pid was reused) and a token unique to this owner (a claim's owner).
struct ClaimOwner {
  std::string host;
  std::int64_t pid = 0;
  std::int64_t started = 0;  ///< clock ticks after boot (/proc/PID/stat field 22); 0: unknown
  std::string token;
  /// The calling process: gethostname(), getpid() and a token "host:pid:start time in ns".
  [[nodiscard]] static ClaimOwner thisProcess();
};

/// When a claim stops holding, and which stored runs are run again.
struct ClaimPolicy {
  /// A claim whose heartbeat is older than this many seconds is abandoned (its owner died or
  /// hangs, on any host). On the claimer's own host, a claim whose pid is gone is abandoned at
  /// once. Owners refresh their heartbeat well within this (bench: every kHeartbeatSeconds).
  double staleSeconds = 120.0;
  /// A stored Crash run with fewer retries than this is claimed (and run) again; 0: never.
  int maxRetries = 1;
};

/// What claimTrial() found.
enum class ClaimOutcome {
  kClaimed,  ///< the trial is now the owner's to run (renewed when it already was)
  kStored,   ///< a run of the trial is stored (and is not a crash to retry): nothing to do
  kTaken,    ///< a live claim of another owner holds it
};

/// The results database. Every write is one transaction; any number of processes may share one
/// database file: they split the trials through claims (table `trialClaims`: one row per claimed
/// trial with its owner's token, host, pid and heartbeat, removed in the transaction that stores
/// the trial's run).
class BenchmarkDatabase final {
 public:
  /// The schema version this code writes (PRAGMA user_version). 0: the schema before `runs` was
  /// UNIQUE per trial, before `retries` and `trialClaims`; 1: before experiments.file_hash (NULL
  /// in migrated rows until a bench of the experiment runs); 2: before experiments.invalid (NULL
  /// in migrated rows). Opening such a database migrates it.
  static constexpr int kSchemaVersion = 3;

  /// Opens the database; with `create`, creates the file and the schema when missing. A writable
  /// database of an older schema version is migrated (duplicate runs of one trial: the first one
  /// that is not a crash is kept, the others are removed, and a warning saying how many goes to
  /// stderr and migrationWarnings()).
  /// Throws Error for a file that is not a benchmark database or is of a newer version.
  /// With `copyOf` (and `path` ":memory:"), the database starts as a copy of that file, which is
  /// not changed (a dry run plans on it).
  BenchmarkDatabase(const std::string& path, bool create, const std::string& copyOf = "");

  /// The tag of the read-only constructor.
  struct ReadOnly {};
  /// Opens the database file for reading only (SQLITE_OPEN_READONLY): nothing done through this
  /// object writes the file, whatever its permissions. A database of an older schema version is
  /// read as it is (not migrated: duplicate runs of a trial stay, columns added since are
  /// missing; experiments() reads them as empty). Throws Error as the other constructor does.
  BenchmarkDatabase(const std::string& path, ReadOnly);

  /// The experiment named `record.name` with `record.configHash`, created when missing (its id
  /// is returned; runcount is raised to record.runCount, file_hash set to a non-empty
  /// record.fileHash, invalid set to record.invalid). Atomic: concurrent callers get one row.
  std::int64_t findOrCreateExperiment(const ExperimentRecord& record);
  std::int64_t findOrCreatePlanner(const std::string& name, const std::string& settings);
  /// The stored runs of (experiment, planner), ordered by trial.
  [[nodiscard]] std::vector<StoredTrial> storedTrials(std::int64_t experimentId,
                                                      std::int64_t plannerId);
  /// Trial indices stored for (experiment, planner), crashed ones included.
  [[nodiscard]] std::set<int> completedTrials(std::int64_t experimentId, std::int64_t plannerId);

  /// Stores a finished trial (result.trial), its progress and counters, removes the trial's
  /// claims and adds `totalTime` to the experiment's totaltime, in one transaction. The schema's
  /// counter columns are read inside the transaction (another process may have added some). A
  /// stored Crash run of the trial is replaced (retries = its retries + 1); any other stored run
  /// is kept and nothing is written (returns false: another process stored the trial first).
  bool insertRun(std::int64_t experimentId, std::int64_t plannerId, const TrialResult& result,
                 double totalTime = 0.0);

  /// Claims `key` for `owner` at time `now` (seconds since the epoch), unless a run of it is
  /// stored (kStored; a Crash run with fewer than policy.maxRetries retries does not count) or
  /// another owner's claim holds it and is not stale under `policy` (kTaken). One transaction.
  ClaimOutcome claimTrial(const TrialKey& key, const ClaimOwner& owner, const ClaimPolicy& policy,
                          double now);
  /// Sets the heartbeat of every claim of `owner` to `now`.
  void heartbeat(const ClaimOwner& owner, double now);
  /// Removes every claim of `owner` (its unfinished trials become free at once).
  void releaseClaims(const ClaimOwner& owner);

  /// Replaces the stored identity (config text and hash) of experiments row `id`.
  void updateExperimentIdentity(std::int64_t id, const std::string& config,
                                const std::string& configHash);
  /// Experiments, ordered by id; with a filter, those whose name, bench name or environment is it.
  [[nodiscard]] std::vector<ExperimentRecord> experiments(const std::string& filter = "");
  /// Planner configurations with runs in the experiment, ordered by id.
  [[nodiscard]] std::vector<PlannerRecord> planners(std::int64_t experimentId);

  /// What the migration at open did that the user should know (one line each, also printed).
  [[nodiscard]] const std::vector<std::string>& migrationWarnings() const { return warnings_; }

  [[nodiscard]] SqliteConnection& connection() { return db_; }

 private:
  void checkVersion(const std::string& path, bool create);
  void createSchema();
  void migrate();
  void ensureRunColumns(const TrialResult& result);

  SqliteConnection db_;
  std::string label_;  // the file named in warnings
  std::vector<std::string> warnings_;
};

/// Seconds since the epoch (the clock of claims and heartbeats).
[[nodiscard]] double unixNow();

/// The run-column name of a module counter ("informed_rejections" stays as it is; characters
/// other than [A-Za-z0-9_] become '_').
[[nodiscard]] std::string counterColumn(const std::string& counter);

}  // namespace lesplan::bench
