#pragma once
/// @file worker_pool.h
/// The worker threads of `lesplan bench`.

#include <atomic>
#include <cstddef>
#include <map>
#include <memory>
#include <thread>
#include <vector>

#include "bench_lib/bench_task.h"
#include "bench_lib/experiment_config.h"

namespace lesplan::bench {

/// The workers: each takes the next task, runs it single-threaded, and queues its result (a
/// crash of the trial is queued as a kCrash result). Each worker creates its own environments,
/// so that no planner shares mutable state with another. Workers stop taking tasks once
/// `interrupts` is positive. The config, registries, tasks, queue and counter must outlive the
/// pool.
class WorkerPool final {
 public:
  WorkerPool(const ExperimentConfig& config, const Registries& registries,
             const std::vector<BenchTask>& tasks, ResultQueue& results,
             const std::atomic<int>& interrupts)
      : config_(config),
        registries_(registries),
        tasks_(tasks),
        results_(results),
        interrupts_(interrupts) {}

  /// Starts `jobs` worker threads.
  void start(unsigned jobs);
  /// Waits for every worker to return.
  void join();
  /// Tasks taken by a worker so far.
  [[nodiscard]] std::size_t dispatched() const;
  /// Tasks being run now.
  [[nodiscard]] int running() const { return running_.load(); }

 private:
  void work();
  [[nodiscard]] TrialResult runTask(const BenchTask& task,
                                    std::map<std::size_t, std::unique_ptr<Environment>>& made);

  const ExperimentConfig& config_;
  const Registries& registries_;
  const std::vector<BenchTask>& tasks_;
  ResultQueue& results_;
  const std::atomic<int>& interrupts_;
  std::vector<std::thread> threads_;
  std::atomic<std::size_t> next_{0};
  std::atomic<int> running_{0};
};

}  // namespace lesplan::bench
