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
#include "bench_lib/trial_executor.h"
#include "bench_lib/trial_schedule.h"

namespace lesplan::bench {

struct BenchOptions {
  std::string database;
  unsigned jobs = 0;  // 0: availableCpus()
  /// Only these pipelines / environments (by name; empty: all).
  std::vector<std::string> pipelines;
  std::vector<std::string> environments;
  int trials = 0;  // > 0: overrides the file's trial count
  bool quiet = false;
  /// Print the plan (what would run) and stop.
  bool dryRun = false;
  /// Run a trial stored as Crash again, once (its run is replaced; runs.retries counts it).
  bool retryCrashes = true;
  /// Only this share of the trials (`--shard I/N`; default: all).
  Shard shard;
  /// The processes of an MPI launch that run the trials (set by the launch; messages only).
  unsigned ranks = 1;
  /// Values of URDF-fixed joints in a problem's start state are an error (`--strict`; the
  /// experiment file's `strict: true` too).
  bool strict = false;
};

struct BenchSummary {
  std::size_t planned = 0;    // trials of the experiment
  std::size_t skipped = 0;    // already in the database
  std::size_t completed = 0;  // run and committed now
  std::size_t elsewhere = 0;  // stored, or being run, by another process meanwhile
  std::size_t crashed = 0;    // trials of the experiment stored as Crash at the end
  std::string firstCrash;     // the error of the first of them
  std::size_t invalid = 0;    // problems of problem sets recorded as invalid (no trials run)
  bool interrupted = false;
  double wallSeconds = 0.0;
};

/// How often a bench refreshes the heartbeat of its claims (ClaimPolicy::staleSeconds is 120).
constexpr double kHeartbeatSeconds = 10.0;

/// Validates the experiment through the registries, then runs it: its missing trials in
/// `options.shard`, longest budgets first, on the executor `executor` makes. A problem of a
/// problem set that checkExperiment() found invalid gets its experiments row with the reason
/// (ExperimentRecord::invalid) and no trials; one warning line per problem set on stderr names
/// its invalid problems, and one the URDF-fixed joints its problems' start states gave values
/// for (ignored) and how many problems did. SIGINT (Ctrl-C) stops
/// dispatching new trials and lets the running ones finish and commit; a second SIGINT exits at
/// once (committed trials stay in the database, the open transaction is rolled back by SQLite).
/// A database error while results are written (a lock held past the busy timeout, a full disk,
/// a read-only file) stops the workers, keeps every trial committed so far and throws Error with
/// SQLite's message.
BenchSummary runBenchmark(ExperimentConfig config, const Registries& registries,
                          const BenchOptions& options,
                          const ExecutorFactory& executor = threadExecutorFactory());

/// runBenchmark() of an experiment prepareExperiment() has prepared with `options`.
BenchSummary runPreparedBenchmark(const ExperimentConfig& config, const Registries& registries,
                                  const BenchOptions& options, const ExecutorFactory& executor);

/// What runBenchmark() runs of `config`: the options' pipelines, environments, trial count and
/// strictness applied, checked through the registries (checkExperiment()) (every process of a
/// distributed bench prepares the experiment alike, so that task indices agree).
void prepareExperiment(ExperimentConfig& config, const Registries& registries,
                       const BenchOptions& options);

/// The cap of --jobs (worker threads per process); a run never starts more workers than it has
/// trials to run.
inline constexpr unsigned kMaxJobs = 256;

/// The worker threads per process `options` ask for (--jobs, default availableCpus(), at
/// most kMaxJobs).
[[nodiscard]] unsigned jobsOf(const BenchOptions& options);

/// The worker threads that run `trials` trials: jobsOf(options), but no more than the trials (and
/// at least 1).
[[nodiscard]] unsigned workersFor(const BenchOptions& options, std::size_t trials);

/// The CPUs this process may use, at least 1: those sched_getaffinity allows (taskset, Slurm's
/// binding), and no more than its cgroup v2 CPU quota (cpu.max of its cgroup and the ancestors,
/// rounded up) when one is set.
[[nodiscard]] unsigned availableCpus();

/// Keeps only the named pipelines and environments; throws Error for a name that matches nothing.
void filterExperiment(ExperimentConfig& config, const std::vector<std::string>& pipelines,
                      const std::vector<std::string>& environments);

}  // namespace lesplan::bench
