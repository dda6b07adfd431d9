#include "bench_lib/worker_pool.h"

#include <algorithm>
#include <chrono>
#include <exception>

#include "bench_lib/ompl_trial.h"
#include "lesplan/core/process_memory.h"

namespace lesplan::bench {

WorkerPool::~WorkerPool() {
  (void)stop();
  join();
}

void WorkerPool::start(unsigned jobs) {
  for (unsigned i = 0; i < jobs; ++i) threads_.emplace_back([this] { work(); });
}

void WorkerPool::submit(const BenchTask& task) {
  {
    std::lock_guard lock(mutex_);
    queue_.push_back(task);
  }
  cv_.notify_one();
}

std::vector<BenchTask> WorkerPool::stop() {
  std::vector<BenchTask> left;
  {
    std::lock_guard lock(mutex_);
    stopped_ = true;
    left.assign(queue_.begin(), queue_.end());
    queue_.clear();
  }
  cv_.notify_all();
  return left;
}

void WorkerPool::join() {
  for (std::thread& t : threads_) t.join();
  threads_.clear();
}

bool WorkerPool::take(BenchTask& task) {
  std::unique_lock lock(mutex_);
  for (;;) {
    // The interrupt counter is raised by a signal handler, which cannot notify: poll it.
    if (stopped_ || interrupts_.load() > 0) return false;
    if (!queue_.empty()) break;
    cv_.wait_for(lock, std::chrono::milliseconds(100));
  }
  task = queue_.front();
  queue_.pop_front();
  ++running_;
  return true;
}

void WorkerPool::work() {
  prefaultHeap();  // every trial then starts on mapped memory, whatever ran before it
  std::map<std::size_t, std::unique_ptr<Environment>> environments;
  BenchTask task{};
  while (take(task)) {
    results_.push(task, runTask(task, environments));
    --running_;
  }
}

TrialResult WorkerPool::runTask(const BenchTask& task,
                                std::map<std::size_t, std::unique_ptr<Environment>>& made) {
  const EnvironmentConfig& env = config_.environments[task.environment];
  const PipelineConfig& pipe = config_.pipelines[task.pipeline];
  PipelineSpec spec = pipe.spec;
  spec.seed = config_.seed + static_cast<std::uint64_t>(task.trial);
  TrialResult r;
  try {
    auto& environment = made[task.environment];
    if (!environment) environment = registries_.environments.create(env.registryName(), env.params);
    spec.eta = resolvedEta(pipe, env, environment->defaultEta);
    r = pipe.isOmpl() ? runOmplTrial(registries_, *environment, pipe, spec.seed, *spec.eta,
                                     env.seconds, config_.period)
                      : runTrial(registries_, *environment, spec, env.seconds, env.iterations,
                                 config_.period);
  } catch (const std::exception& e) {
    r.status = RunStatus::kCrash;
    r.seed = spec.seed;
    r.error = e.what();
  }
  r.pipeline = task.pipeline;
  r.trial = task.trial;
  return r;
}

}  // namespace lesplan::bench
