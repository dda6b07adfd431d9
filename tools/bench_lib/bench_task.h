#pragma once
/// @file bench_task.h
/// One (environment, pipeline, trial) triple of `lesplan bench` and the queue of finished ones.

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <mutex>
#include <utility>

#include "bench_lib/trial_runner.h"

namespace lesplan::bench {

/// One trial to run: indices into the experiment's environments and pipelines, the trial number
/// (its seed is the experiment's seed + trial) and the database rows its run belongs to.
struct BenchTask {
  std::size_t environment;
  std::size_t pipeline;
  int trial;
  std::int64_t experimentId;
  std::int64_t plannerId;
};

/// Finished trials, handed from the workers to the writer (the calling thread). Thread-safe.
class ResultQueue final {
 public:
  void push(BenchTask task, TrialResult result) {
    {
      std::lock_guard lock(mutex_);
      items_.emplace_back(task, std::move(result));
    }
    cv_.notify_one();
  }
  /// Waits up to `timeout` for a result: true and the oldest result in `out`, or false.
  bool pop(std::pair<BenchTask, TrialResult>& out, std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    if (!cv_.wait_for(lock, timeout, [this] { return !items_.empty(); })) return false;
    out = std::move(items_.front());
    items_.pop_front();
    return true;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::pair<BenchTask, TrialResult>> items_;
};

}  // namespace lesplan::bench
