#pragma once
/// @file worker_pool.h
/// The worker threads of `lesplan bench`.

#include <atomic>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

#include "bench_lib/bench_task.h"
#include "bench_lib/experiment_config.h"

namespace lesplan::bench {

/// The workers: each takes the next submitted task, runs it single-threaded, and queues its result
/// (a crash of the trial is queued as a kCrash result). Each worker creates its own environments,
/// so that no planner shares mutable state with another. Workers take no task once `interrupts`
/// is positive or stop() was called; no thread outlives the pool (the destructor stops and joins,
/// whatever the owner throws). The config, registries, queue and counter must outlive the pool.
class WorkerPool final {
 public:
  WorkerPool(const ExperimentConfig& config, const Registries& registries, ResultQueue& results,
             const std::atomic<int>& interrupts)
      : config_(config), registries_(registries), results_(results), interrupts_(interrupts) {}
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Starts `jobs` worker threads.
  void start(unsigned jobs);
  /// Queues a task for the next free worker.
  void submit(const BenchTask& task);
  /// Workers take no more tasks (running ones finish); returns the queued tasks none took.
  std::vector<BenchTask> stop();
  /// Waits for every worker to return (after stop(), or on an interrupt).
  void join();
  /// Tasks being run now.
  [[nodiscard]] int running() const { return running_.load(); }

 private:
  void work();
  /// The next task (counted as running); false when the worker should return.
  bool take(BenchTask& task);
  [[nodiscard]] TrialResult runTask(const BenchTask& task,
                                    std::map<std::size_t, std::unique_ptr<Environment>>& made);

  const ExperimentConfig& config_;
  const Registries& registries_;
  ResultQueue& results_;
  const std::atomic<int>& interrupts_;
  std::vector<std::thread> threads_;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<BenchTask> queue_;
  bool stopped_ = false;
  std::atomic<int> running_{0};
};

}  // namespace lesplan::bench
