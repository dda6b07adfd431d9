#include "bench_lib/bench_runner.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "bench_lib/benchmark_database.h"
#include "bench_lib/ompl_trial.h"
#include "bench_lib/trial_runner.h"

namespace lesplan::bench {
namespace {

std::atomic<int> gInterrupts{0};

extern "C" void onSigint(int) {
  if (gInterrupts.fetch_add(1) >= 1) {
    const char msg[] = "\nlesplan bench: abandoned the running trials (committed ones are kept)\n";
    [[maybe_unused]] const auto n = write(STDERR_FILENO, msg, sizeof msg - 1);
    std::_Exit(130);
  }
}

/// One trial to run.
struct Task {
  std::size_t environment;
  std::size_t pipeline;
  int trial;
  std::int64_t experimentId;
  std::int64_t plannerId;
};

struct EnvironmentPlan {
  std::int64_t experimentId = 0;
  double defaultEta = 1.0;
};

std::string hostName() {
  char buf[256] = {0};
  if (gethostname(buf, sizeof buf - 1) != 0) return "unknown";
  return buf;
}

std::string cpuInfo() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  std::string model;
  int cores = 0;
  while (std::getline(f, line)) {
    if (line.rfind("model name", 0) == 0) {
      ++cores;
      if (model.empty()) model = line.substr(line.find(':') + 2);
    }
  }
  return model + " (" + std::to_string(cores) + " logical cores)";
}

std::string nowText() {
  const std::time_t t = std::time(nullptr);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S", std::localtime(&t));
  return buf;
}

std::string formatSeconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

std::string setupText(const ExperimentConfig& c, const EnvironmentConfig& e) {
  std::string s = "lesplan bench " + c.file + "\nexperiment " + c.name + ", environment " + e.name +
                  "\n" + std::to_string(c.trials) + " trials, " + formatSeconds(e.seconds) +
                  " s each, seed of trial i = " + std::to_string(c.seed) + " + i\npipelines:";
  for (const PipelineConfig& p : c.pipelines) s += " " + p.name;
  return s;
}

/// Creates the experiments and plannerConfigs rows and lists the missing trials.
std::vector<Task> planTasks(const ExperimentConfig& c, const Registries& registries,
                            BenchmarkDatabase& db, BenchSummary& summary) {
  std::vector<Task> tasks;
  const std::string host = hostName();
  const std::string cpu = cpuInfo();
  for (std::size_t e = 0; e < c.environments.size(); ++e) {
    const EnvironmentConfig& env = c.environments[e];
    const auto made = registries.environments.create(env.name, env.params);
    ExperimentRecord r;
    r.name = c.name + "/" + env.name;
    r.benchName = c.name;
    r.environment = env.name;
    r.config = resolvedConfigJson(c, env, registries);
    r.configHash = configHash(r.config);
    r.timeLimit = env.seconds;
    r.runCount = c.trials;
    r.version = "lesplan 0.1.0";
    r.hostname = host;
    r.cpuinfo = cpu;
    r.date = nowText();
    r.seed = std::to_string(c.seed);
    r.setup = setupText(c, env);
    r.period = c.period;
    r.dimension = made->problem.space.dimension();
    const std::int64_t experimentId = db.findOrCreateExperiment(r);
    for (std::size_t p = 0; p < c.pipelines.size(); ++p) {
      const PipelineConfig& pipe = c.pipelines[p];
      const double eta = resolvedEta(pipe, env, made->defaultEta);
      const std::int64_t plannerId = db.findOrCreatePlanner(
          pipe.name,
          plannerSettingsText(pipe.isOmpl() ? omplPipelineSettings(registries, *made, pipe, eta)
                                            : pipelineSettings(pipe, registries, eta)));
      const std::set<int> done = db.completedTrials(experimentId, plannerId);
      for (int t = 0; t < c.trials; ++t) {
        ++summary.planned;
        if (done.count(t)) {
          ++summary.skipped;
        } else {
          tasks.push_back({e, p, t, experimentId, plannerId});
        }
      }
    }
  }
  return tasks;
}

/// Finished trials, handed from the workers to the writer (the calling thread).
class ResultQueue final {
 public:
  void push(Task task, TrialResult result) {
    {
      std::lock_guard lock(mutex_);
      items_.emplace_back(task, std::move(result));
    }
    cv_.notify_one();
  }
  /// Waits up to `timeout` for a result.
  bool pop(std::pair<Task, TrialResult>& out, std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    if (!cv_.wait_for(lock, timeout, [this] { return !items_.empty(); })) return false;
    out = std::move(items_.front());
    items_.pop_front();
    return true;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::pair<Task, TrialResult>> items_;
};

/// The workers: each takes the next task, runs it single-threaded, and queues its result. Each
/// worker creates its own environments, so that no planner shares mutable state with another.
class WorkerPool final {
 public:
  WorkerPool(const ExperimentConfig& c, const Registries& registries,
             const std::vector<Task>& tasks, ResultQueue& results)
      : config_(c), registries_(registries), tasks_(tasks), results_(results) {}

  void start(unsigned jobs) {
    for (unsigned i = 0; i < jobs; ++i) threads_.emplace_back([this] { work(); });
  }
  void join() {
    for (std::thread& t : threads_) t.join();
    threads_.clear();
  }
  [[nodiscard]] std::size_t dispatched() const { return std::min(next_.load(), tasks_.size()); }
  [[nodiscard]] int running() const { return running_.load(); }

 private:
  void work() {
    std::map<std::size_t, std::unique_ptr<Environment>> environments;
    for (;;) {
      if (gInterrupts.load() > 0) return;
      const std::size_t i = next_.fetch_add(1);
      if (i >= tasks_.size()) return;
      ++running_;
      const Task& task = tasks_[i];
      const EnvironmentConfig& env = config_.environments[task.environment];
      const PipelineConfig& pipe = config_.pipelines[task.pipeline];
      PipelineSpec spec = pipe.spec;
      spec.seed = config_.seed + static_cast<std::uint64_t>(task.trial);
      TrialResult r;
      try {
        auto& made = environments[task.environment];
        if (!made) made = registries_.environments.create(env.name, env.params);
        spec.eta = resolvedEta(pipe, env, made->defaultEta);
        r = pipe.isOmpl() ? runOmplTrial(registries_, *made, pipe, spec.seed, *spec.eta,
                                         env.seconds, config_.period)
                          : runTrial(registries_, *made, spec, env.seconds, config_.period);
      } catch (const std::exception& e) {
        r.status = RunStatus::kCrash;
        r.seed = spec.seed;
        r.error = e.what();
      }
      r.pipeline = task.pipeline;
      r.trial = task.trial;
      results_.push(task, std::move(r));
      --running_;
    }
  }

  const ExperimentConfig& config_;
  const Registries& registries_;
  const std::vector<Task>& tasks_;
  ResultQueue& results_;
  std::vector<std::thread> threads_;
  std::atomic<std::size_t> next_{0};
  std::atomic<int> running_{0};
};

std::string formatDuration(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  }
  return buf;
}

/// The progress display: a bar with ETA on a terminal, one plain line per trial otherwise.
class ProgressDisplay final {
 public:
  ProgressDisplay(std::size_t total, bool quiet)
      : total_(total),
        quiet_(quiet),
        tty_(isatty(STDERR_FILENO) == 1),
        start_(std::chrono::steady_clock::now()) {}

  void trialDone(const ExperimentConfig& c, const Task& task, const TrialResult& r) {
    ++done_;
    if (quiet_) return;
    if (tty_) return draw();
    const double eta = etaSeconds();
    std::fprintf(stderr,
                 "[%zu/%zu] %s %s trial %d (seed %llu): %s, cost %.6g, first solution "
                 "%.3g s, %llu iterations; ETA %s\n",
                 done_, total_, c.environments[task.environment].name.c_str(),
                 c.pipelines[task.pipeline].name.c_str(), task.trial,
                 static_cast<unsigned long long>(r.seed),
                 statusEnumDescriptions()[static_cast<std::size_t>(r.status)].c_str(),
                 r.stats.bestCost, r.stats.firstSolutionTime,
                 static_cast<unsigned long long>(r.stats.iterations), formatDuration(eta).c_str());
  }
  void tick() {
    if (!quiet_ && tty_) draw();
  }
  void finish() {
    if (!quiet_ && tty_) std::fprintf(stderr, "\n");
  }
  [[nodiscard]] double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  [[nodiscard]] double etaSeconds() const {
    if (done_ == 0) return 0.0;
    return elapsed() / static_cast<double>(done_) * static_cast<double>(total_ - done_);
  }
  void draw() {
    const int width = 40;
    const int filled = total_ ? static_cast<int>(width * done_ / total_) : width;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r[%s] %zu/%zu trials  elapsed %s  ETA %s%s ", bar.c_str(), done_, total_,
                 formatDuration(elapsed()).c_str(),
                 done_ ? formatDuration(etaSeconds()).c_str() : "?",
                 gInterrupts.load() ? "  (interrupted: finishing running trials)" : "");
    std::fflush(stderr);
  }

  std::size_t total_;
  std::size_t done_ = 0;
  bool quiet_;
  bool tty_;
  std::chrono::steady_clock::time_point start_;
};

void printPlan(const ExperimentConfig& c, const BenchSummary& s, unsigned jobs) {
  std::fprintf(stderr,
               "lesplan bench: %s: %zu environment(s) x %zu pipeline(s) x %d trial(s); "
               "%zu already in the database, %zu to run on %u thread(s)\n",
               c.name.c_str(), c.environments.size(), c.pipelines.size(), c.trials, s.skipped,
               s.planned - s.skipped, jobs);
}

/// The writer loop: commits results as they arrive until every dispatched trial is stored.
void writeResults(const ExperimentConfig& c, BenchmarkDatabase& db, WorkerPool& pool,
                  ResultQueue& queue, ProgressDisplay& display, unsigned jobs,
                  BenchSummary& summary, std::size_t total) {
  bool announced = false;
  while (summary.completed < total) {
    std::pair<Task, TrialResult> item;
    if (queue.pop(item, std::chrono::milliseconds(250))) {
      db.insertRun(item.first.experimentId, item.first.plannerId, item.second);
      db.addTotalTime(item.first.experimentId, item.second.wallTime / jobs);
      ++summary.completed;
      display.trialDone(c, item.first, item.second);
      continue;
    }
    display.tick();
    if (gInterrupts.load() > 0) {
      if (!announced) {
        std::fprintf(stderr,
                     "\nlesplan bench: interrupted; finishing %d running trial(s) "
                     "(Ctrl-C again to abandon them)\n",
                     pool.running());
        announced = true;
      }
      if (pool.running() == 0 && summary.completed >= pool.dispatched()) break;
    }
  }
}

}  // namespace

void filterExperiment(ExperimentConfig& config, const std::vector<std::string>& pipelines,
                      const std::vector<std::string>& environments) {
  auto keep = [](auto& items, const std::vector<std::string>& names, const char* what) {
    if (names.empty()) return;
    for (const std::string& n : names) {
      const bool found = std::any_of(items.begin(), items.end(), [&](const auto& i) {
        return i.name == n || i.name.rfind(n + "[", 0) == 0;
      });
      if (!found) throw Error(std::string("no ") + what + " named '" + n + "' in the experiment");
    }
    std::erase_if(items, [&](const auto& i) {
      return std::none_of(names.begin(), names.end(), [&](const std::string& n) {
        return i.name == n || i.name.rfind(n + "[", 0) == 0;
      });
    });
  };
  keep(config.pipelines, pipelines, "pipeline");
  keep(config.environments, environments, "environment");
}

BenchSummary runBenchmark(ExperimentConfig config, const Registries& registries,
                          const BenchOptions& options) {
  filterExperiment(config, options.pipelines, options.environments);
  if (options.trials > 0) config.trials = options.trials;
  validateExperiment(config, registries);
  const unsigned jobs =
      options.jobs > 0 ? options.jobs : std::max(1u, std::thread::hardware_concurrency());
  BenchSummary summary;
  // A dry run leaves no database behind when there is none yet.
  const bool scratch = options.dryRun && !std::filesystem::exists(options.database);
  BenchmarkDatabase db(scratch ? std::string(":memory:") : options.database, true);
  const std::vector<Task> tasks = planTasks(config, registries, db, summary);
  if (!options.quiet || options.dryRun) printPlan(config, summary, jobs);
  if (options.dryRun || tasks.empty()) return summary;

  gInterrupts.store(0);
  const auto previous = std::signal(SIGINT, onSigint);
  ResultQueue queue;
  WorkerPool pool(config, registries, tasks, queue);
  ProgressDisplay display(tasks.size(), options.quiet);
  pool.start(std::min<unsigned>(jobs, static_cast<unsigned>(tasks.size())));
  writeResults(config, db, pool, queue, display, jobs, summary, tasks.size());
  pool.join();
  display.finish();
  std::signal(SIGINT, previous);
  summary.interrupted = gInterrupts.load() > 0;
  summary.wallSeconds = display.elapsed();
  return summary;
}

}  // namespace lesplan::bench
