#include "bench_lib/bench_runner.h"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <thread>

#include "bench_lib/benchmark_database.h"
#include "bench_lib/ompl_trial.h"
#include "bench_lib/progress_display.h"
#include "bench_lib/worker_pool.h"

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

/// The experiments row of environment `env` of the experiment `c` (`made`: the environment).
ExperimentRecord experimentRecord(const ExperimentConfig& c, const EnvironmentConfig& env,
                                  const Environment& made, const Registries& registries,
                                  const std::string& host, const std::string& cpu) {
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
  r.dimension = made.problem.space.dimension();
  return r;
}

/// Creates the experiments and plannerConfigs rows and lists the missing trials.
std::vector<BenchTask> planTasks(const ExperimentConfig& c, const Registries& registries,
                                 BenchmarkDatabase& db, BenchSummary& summary) {
  std::vector<BenchTask> tasks;
  const std::string host = hostName();
  const std::string cpu = cpuInfo();
  for (std::size_t e = 0; e < c.environments.size(); ++e) {
    const EnvironmentConfig& env = c.environments[e];
    const auto made = registries.environments.create(env.registryName(), env.params);
    const std::int64_t experimentId =
        db.findOrCreateExperiment(experimentRecord(c, env, *made, registries, host, cpu));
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
    std::pair<BenchTask, TrialResult> item;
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
  // A name selects itself, a swept pipeline's variants NAME[...], and a problem set's problems.
  auto matches = [](const auto& item, const std::string& n) {
    if (item.name == n || item.name.rfind(n + "[", 0) == 0) return true;
    if constexpr (requires { item.problemSet; }) return item.problemSet == n;
    return false;
  };
  auto keep = [&matches](auto& items, const std::vector<std::string>& names, const char* what) {
    if (names.empty()) return;
    for (const std::string& n : names) {
      const bool found =
          std::any_of(items.begin(), items.end(), [&](const auto& i) { return matches(i, n); });
      if (!found) throw Error(std::string("no ") + what + " named '" + n + "' in the experiment");
    }
    std::erase_if(items, [&](const auto& i) {
      return std::none_of(names.begin(), names.end(),
                          [&](const std::string& n) { return matches(i, n); });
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
  const std::vector<BenchTask> tasks = planTasks(config, registries, db, summary);
  if (!options.quiet || options.dryRun) printPlan(config, summary, jobs);
  if (options.dryRun || tasks.empty()) return summary;

  gInterrupts.store(0);
  const auto previous = std::signal(SIGINT, onSigint);
  ResultQueue queue;
  WorkerPool pool(config, registries, tasks, queue, gInterrupts);
  ProgressDisplay display(tasks.size(), options.quiet, gInterrupts);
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
