#include "bench_lib/worker_pool.h"

#include <algorithm>
#include <exception>

#include "bench_lib/ompl_trial.h"

namespace lesplan::bench {

void WorkerPool::start(unsigned jobs) {
  for (unsigned i = 0; i < jobs; ++i) threads_.emplace_back([this] { work(); });
}

void WorkerPool::join() {
  for (std::thread& t : threads_) t.join();
  threads_.clear();
}

std::size_t WorkerPool::dispatched() const { return std::min(next_.load(), tasks_.size()); }

void WorkerPool::work() {
  std::map<std::size_t, std::unique_ptr<Environment>> environments;
  for (;;) {
    if (interrupts_.load() > 0) return;
    const std::size_t i = next_.fetch_add(1);
    if (i >= tasks_.size()) return;
    ++running_;
    const BenchTask& task = tasks_[i];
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
                      : runTrial(registries_, *environment, spec, env.seconds, config_.period);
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
