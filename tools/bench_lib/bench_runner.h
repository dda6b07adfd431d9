#pragma once
/// @file bench_runner.h
/// `lesplan bench`: runs the missing (environment, pipeline, trial) triples of an experiment on a
/// thread pool and commits each finished trial to the database as it ends. Processes that share
/// a database split the trials: each trial is claimed (BenchmarkDatabase::claimTrial) just before
/// a worker starts it, and a trial another live process claimed or stored is left to it.

#include <cstdint>
#include <string>
#include <vector>

#include "bench_lib/experiment_config.h"

namespace lesplan::bench {

struct BenchOptions {
  std::string database;
  unsigned jobs = 0;  // 0: std::thread::hardware_concurrency()
  /// Only these pipelines / environments (by name; empty: all).
  std::vector<std::string> pipelines;
  std::vector<std::string> environments;
  int trials = 0;  // > 0: overrides the file's trial count
  bool quiet = false;
  /// Print the plan (what would run) and stop.
  bool dryRun = false;
  /// Run a trial stored as Crash again, once (its run is replaced; runs.retries counts it).
  bool retryCrashes = true;
};

struct BenchSummary {
  std::size_t planned = 0;    // trials of the experiment
  std::size_t skipped = 0;    // already in the database
  std::size_t completed = 0;  // run and committed now
  std::size_t elsewhere = 0;  // stored, or being run, by another process meanwhile
  std::size_t crashed = 0;    // trials of the experiment stored as Crash at the end
  std::string firstCrash;     // the error of the first of them
  bool interrupted = false;
  double wallSeconds = 0.0;
};

/// How often a bench refreshes the heartbeat of its claims (ClaimPolicy::staleSeconds is 120).
constexpr double kHeartbeatSeconds = 10.0;

/// Validates the experiment through the registries, then runs it. SIGINT (Ctrl-C) stops
/// dispatching new trials and lets the running ones finish and commit; a second SIGINT exits at
/// once (committed trials stay in the database, the open transaction is rolled back by SQLite).
/// A database error while results are written (a lock held past the busy timeout, a full disk,
/// a read-only file) stops the workers, keeps every trial committed so far and throws Error with
/// SQLite's message.
BenchSummary runBenchmark(ExperimentConfig config, const Registries& registries,
                          const BenchOptions& options);

/// Keeps only the named pipelines and environments; throws Error for a name that matches nothing.
void filterExperiment(ExperimentConfig& config, const std::vector<std::string>& pipelines,
                      const std::vector<std::string>& environments);

}  // namespace lesplan::bench
