#include "bench_lib/bench_runner.h"

#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "bench_lib/benchmark_database.h"
#include "bench_lib/ompl_trial.h"
#include "bench_lib/progress_display.h"
#include "lesplan/core/nearest_name.h"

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
  std::string budget = formatSeconds(e.seconds) + " s";
  if (e.iterations > 0) budget += " or " + std::to_string(e.iterations) + " iterations";
  std::string s = "lesplan bench " + c.file + "\nexperiment " + c.name + ", environment " + e.name +
                  "\n" + std::to_string(c.trials) + " trials, " + budget +
                  " each, seed of trial i = " + std::to_string(c.seed) + " + i\npipelines:";
  for (const PipelineConfig& p : c.pipelines) s += " " + p.name;
  return s;
}

/// The experiments row of environment `env` of the experiment `c`, of identity `id`.
ExperimentRecord experimentRecord(const ExperimentConfig& c, const EnvironmentConfig& env,
                                  const ExperimentIdentity& id, const std::string& host,
                                  const std::string& cpu) {
  const Environment* made = id.environment.get();
  ExperimentRecord r;
  r.name = c.name + "/" + env.name;
  r.benchName = c.name;
  r.environment = env.name;
  r.config = id.config;
  r.configHash = id.hash;
  r.fileHash = c.fileHash;
  r.timeLimit = env.seconds;
  r.runCount = c.trials;
  r.version = "lesplan 0.1.0";
  r.hostname = host;
  r.cpuinfo = cpu;
  r.date = nowText();
  r.seed = std::to_string(c.seed);
  r.setup = setupText(c, env);
  r.period = c.period;
  r.dimension = made ? made->problem.space.dimension() : 0;
  r.invalid = env.invalid;
  if (!env.invalid.empty()) r.runCount = 0;  // no trial runs on an invalid problem
  return r;
}

/// The (experiment, planner) rows of the run and the trials to run, in order.
struct BenchPlan {
  std::vector<std::pair<std::int64_t, std::int64_t>> rows;
  std::vector<BenchTask> tasks;
};

/// Whether a stored run of a trial is final (not a crash to run again under `policy`).
bool isFinal(const StoredTrial& t, const ClaimPolicy& policy) {
  return t.status != RunStatus::kCrash || t.retries >= policy.maxRetries;
}

/// Before resuming the experiment of `r` in `db`: throws Error when a stored row of its name has
/// the same settings but was run with other contents of a file the environment reads (naming
/// the file); a row stored before file contents were part of the identity takes the new one.
void requireSameFiles(BenchmarkDatabase& db, const ExperimentRecord& r, const std::string& file,
                      const std::string& database) {
  const std::vector<ExperimentRecord> stored = db.experiments(r.name);
  for (const ExperimentRecord& s : stored) {
    if (s.name == r.name && s.configHash == r.configHash) return;
  }
  for (const ExperimentRecord& s : stored) {
    if (s.name != r.name) continue;
    const IdentityMatch m = compareIdentities(s.config, r.config);
    if (m.kind == IdentityMatch::Kind::kChangedFile) {
      throw Error(file + ": environment '" + r.environment + "': the contents of '" + m.file +
                  "' differ from those its trials in " + database +
                  " were run with; restore the file, or write to another database");
    }
    if (m.kind == IdentityMatch::Kind::kWithoutFiles) {
      db.updateExperimentIdentity(s.id, r.config, r.configHash);
      return;
    }
  }
}

/// Creates the experiments and plannerConfigs rows and lists the missing trials of `shard` (and
/// the crashed ones to retry), longest budgets first.
BenchPlan planTasks(const ExperimentConfig& c, const Registries& registries, BenchmarkDatabase& db,
                    const std::string& database, const ClaimPolicy& policy, const Shard& shard,
                    BenchSummary& summary) {
  BenchPlan plan;
  const std::string host = hostName();
  const std::string cpu = cpuInfo();
  std::size_t ordinal = 0;  // the trial's number in the experiment's order (Shard)
  for (std::size_t e = 0; e < c.environments.size(); ++e) {
    const EnvironmentConfig& env = c.environments[e];
    const ExperimentIdentity id = experimentIdentity(c, env, registries);
    const Environment* made = id.environment.get();
    const ExperimentRecord record = experimentRecord(c, env, id, host, cpu);
    requireSameFiles(db, record, c.file, database);
    const std::int64_t experimentId = db.findOrCreateExperiment(record);
    if (!env.invalid.empty()) {
      ++summary.invalid;
      ordinal += c.pipelines.size() * static_cast<std::size_t>(c.trials);  // shards stay aligned
      continue;
    }
    for (std::size_t p = 0; p < c.pipelines.size(); ++p) {
      const PipelineConfig& pipe = c.pipelines[p];
      const double eta = resolvedEta(pipe, env, made->defaultEta);
      const std::int64_t plannerId = db.findOrCreatePlanner(
          pipe.name,
          plannerSettingsText(pipe.isOmpl() ? omplPipelineSettings(registries, *made, pipe, eta)
                                            : pipelineSettings(pipe, registries, eta)));
      plan.rows.emplace_back(experimentId, plannerId);
      std::map<int, bool> final;
      for (const StoredTrial& t : db.storedTrials(experimentId, plannerId))
        final[t.trial] = isFinal(t, policy);
      for (int t = 0; t < c.trials; ++t) {
        if (!shard.contains(ordinal++)) continue;
        ++summary.planned;
        if (final.count(t) && final[t]) {
          ++summary.skipped;
        } else {
          plan.tasks.push_back({e, p, t, experimentId, plannerId});
        }
      }
    }
  }
  orderLongestFirst(plan.tasks, c);
  return plan;
}

void printPlan(const ExperimentConfig& c, const BenchSummary& s, const BenchOptions& o) {
  const std::string share = o.shard.whole() ? std::string()
                                            : ", share " + std::to_string(o.shard.index) + "/" +
                                                  std::to_string(o.shard.count) + " of them";
  std::fprintf(stderr,
               "lesplan bench: %s: %zu environment(s) x %zu pipeline(s) x %d trial(s)%s; "
               "%zu already in the database, %zu to run on %u thread(s)%s\n",
               c.name.c_str(), c.environments.size(), c.pipelines.size(), c.trials, share.c_str(),
               s.skipped, s.planned - s.skipped, workersFor(o, s.planned - s.skipped),
               o.ranks > 1 ? (" per rank, " + std::to_string(o.ranks) + " ranks").c_str() : "");
}

/// 'a', 'b', ... of `names`.
std::string quotedNames(const std::set<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "'" : ", '") + n + "'";
  return s;
}

/// What checkExperiment() found of one problem set's problems.
struct ProblemSetNotes {
  std::size_t problems = 0;
  std::vector<const EnvironmentConfig*> invalid;
  std::set<std::string> ignoredJoints;
  std::size_t withIgnoredJoints = 0;
  std::size_t withWarnings = 0;
  std::string firstWarning;
};

/// One warning line for a problem set whose problems have warnings (how many, and the first).
void warnAboutFiles(const std::string& set, const ProblemSetNotes& n) {
  if (n.withWarnings == 0) return;
  std::fprintf(stderr, "lesplan: warning: problem set '%s': %zu of %zu problems: %s%s\n",
               set.c_str(), n.withWarnings, n.problems, n.firstWarning.c_str(),
               n.withWarnings > 1 ? " (and similar)" : "");
}

/// One warning line per problem set with invalid problems (their ids and the first reason), and
/// one per problem set whose problems' start states gave values of URDF-fixed joints, one per
/// problem set with warnings and one per warning of an environment outside a problem set.
void warnAboutProblems(const ExperimentConfig& c) {
  std::map<std::string, ProblemSetNotes> sets;
  for (const EnvironmentConfig& e : c.environments) {
    if (e.problemSet.empty()) {
      for (const std::string& w : e.warnings)
        std::fprintf(stderr, "lesplan: warning: %s\n", w.c_str());
      continue;
    }
    ProblemSetNotes& n = sets[e.problemSet];
    if (!e.warnings.empty() && n.withWarnings++ == 0) n.firstWarning = e.warnings.front();
    ++n.problems;
    if (!e.invalid.empty()) n.invalid.push_back(&e);
    n.ignoredJoints.insert(e.ignoredJoints.begin(), e.ignoredJoints.end());
    n.withIgnoredJoints += !e.ignoredJoints.empty();
  }
  for (const auto& [set, n] : sets) {
    warnAboutFiles(set, n);
    if (n.withIgnoredJoints > 0) {
      std::fprintf(stderr,
                   "lesplan: warning: problem set '%s': ignored the start state's values of fixed "
                   "joints %s (%zu of %zu problems)\n",
                   set.c_str(), quotedNames(n.ignoredJoints).c_str(), n.withIgnoredJoints,
                   n.problems);
    }
    if (n.invalid.empty()) continue;
    std::string ids;
    for (const EnvironmentConfig* e : n.invalid) ids += (ids.empty() ? "" : ", ") + e->problemId;
    std::fprintf(stderr,
                 "lesplan: warning: problem set '%s': %zu of %zu problems invalid, not run (%s; "
                 "first: %s)\n",
                 set.c_str(), n.invalid.size(), n.problems, ids.c_str(),
                 n.invalid.front()->invalid.c_str());
  }
}

/// The crashed trials of the run's rows (trials below the experiment's count) into `s`.
void countCrashes(const ExperimentConfig& c, BenchmarkDatabase& db, const BenchPlan& plan,
                  BenchSummary& s) {
  for (const auto& [experimentId, plannerId] : plan.rows) {
    for (const StoredTrial& t : db.storedTrials(experimentId, plannerId)) {
      if (t.status != RunStatus::kCrash || t.trial >= c.trials) continue;
      if (s.crashed++ == 0) s.firstCrash = t.error;
    }
  }
}

/// The writer (the calling thread, the only one that uses the database): claims each trial just
/// before the executor can start it, commits results as they arrive, refreshes the claims'
/// heartbeat, and on Ctrl-C stops dispatching and waits for the running trials.
class ResultWriter final {
 public:
  ResultWriter(const ExperimentConfig& c, BenchmarkDatabase& db, TrialExecutor& executor,
               ProgressDisplay& display, const ClaimOwner& owner, const ClaimPolicy& policy,
               BenchSummary& summary)
      : c_(c),
        db_(db),
        executor_(executor),
        display_(display),
        owner_(owner),
        policy_(policy),
        summary_(summary) {}

  void run(std::vector<BenchTask> tasks) {
    pending_ = std::move(tasks);
    lastBeat_ = unixNow();
    for (;;) {
      if (gInterrupts.load() == 0) claimUpToFreeSlots();
      const bool drained = executor_.inFlight() == 0;
      if (drained && (gInterrupts.load() > 0 || next_ >= pending_.size())) break;
      std::pair<BenchTask, TrialResult> item;
      if (executor_.poll(item, std::chrono::milliseconds(250))) {
        store(item);
      } else {
        display_.tick();
      }
      if (unixNow() - lastBeat_ > kHeartbeatSeconds) beat();
      if (gInterrupts.load() > 0) onInterrupt();
    }
    summary_.elsewhere += taken_.size();
    for (std::size_t i = 0; i < taken_.size(); ++i) display_.notRun();
  }

 private:
  /// Claims and submits tasks while the executor has free slots; trials another live process
  /// holds are tried once more when everything else is done (their process may have died).
  void claimUpToFreeSlots() {
    while (executor_.freeSlots() > 0) {
      if (next_ >= pending_.size()) {
        if (executor_.inFlight() > 0 || taken_.empty() || retriedTaken_) return;
        pending_.insert(pending_.end(), taken_.begin(), taken_.end());
        taken_.clear();
        retriedTaken_ = true;
      }
      const BenchTask& t = pending_[next_++];
      switch (db_.claimTrial({t.experimentId, t.plannerId, t.trial}, owner_, policy_, unixNow())) {
        case ClaimOutcome::kClaimed:
          executor_.submit(t);
          break;
        case ClaimOutcome::kStored:
          ++summary_.elsewhere;
          display_.notRun();
          break;
        case ClaimOutcome::kTaken:
          taken_.push_back(t);
          break;
      }
    }
  }

  void store(const std::pair<BenchTask, TrialResult>& item) {
    const BenchTask& t = item.first;
    const double share = item.second.wallTime / std::max(1u, executor_.capacity());
    if (db_.insertRun(t.experimentId, t.plannerId, item.second, share)) {
      ++summary_.completed;
    } else {
      ++summary_.elsewhere;  // another process stored it first (after our claim went stale)
    }
    display_.trialDone(c_, t, item.second);
  }

  void beat() {
    db_.heartbeat(owner_, unixNow());
    lastBeat_ = unixNow();
  }

  void onInterrupt() {
    if (!announced_) {
      std::fprintf(stderr,
                   "\nlesplan bench: interrupted; finishing %d running trial(s) "
                   "(Ctrl-C again to abandon them)\n",
                   executor_.running());
      announced_ = true;
    }
    (void)executor_.stop();  // claimed, never started: released at the end
  }

  const ExperimentConfig& c_;
  BenchmarkDatabase& db_;
  TrialExecutor& executor_;
  ProgressDisplay& display_;
  const ClaimOwner& owner_;
  const ClaimPolicy& policy_;
  BenchSummary& summary_;
  std::vector<BenchTask> pending_;
  std::vector<BenchTask> taken_;
  std::size_t next_ = 0;
  bool retriedTaken_ = false;
  bool announced_ = false;
  double lastBeat_ = 0.0;
};

/// Installs the SIGINT handler for its lifetime.
class SigintGuard final {
 public:
  SigintGuard() : previous_(std::signal(SIGINT, onSigint)) { gInterrupts.store(0); }
  ~SigintGuard() { std::signal(SIGINT, previous_); }
  SigintGuard(const SigintGuard&) = delete;
  SigintGuard& operator=(const SigintGuard&) = delete;

 private:
  void (*previous_)(int);
};

/// Removes this process's claims without waiting long for a lock (should it fail, the claims of
/// a process that is gone are abandoned by the next claimer anyway).
void releaseClaimsQuietly(BenchmarkDatabase& db, const ClaimOwner& owner) {
  db.connection().setBusyTimeout(500);
  try {
    db.releaseClaims(owner);
  } catch (const Error&) {
  }
  db.connection().setBusyTimeout(SqliteConnection::kBusyTimeoutMs);
}

/// Runs the tasks on the executor `factory` makes; on a database error, stops it, waits for the
/// running trials and throws Error quoting it.
void runTasks(const ExperimentConfig& config, const Registries& registries, BenchmarkDatabase& db,
              const ClaimPolicy& policy, std::vector<BenchTask> tasks,
              const ExecutorFactory& factory, const BenchOptions& options, BenchSummary& summary) {
  const SigintGuard sigint;
  const ClaimOwner owner = ClaimOwner::thisProcess();
  ProgressDisplay display(tasks.size(), options.quiet, gInterrupts);
  {
    const std::unique_ptr<TrialExecutor> executor =
        factory(config, registries, workersFor(options, tasks.size()), gInterrupts);
    ResultWriter writer(config, db, *executor, display, owner, policy, summary);
    try {
      writer.run(std::move(tasks));
    } catch (const Error& e) {
      (void)executor->stop();
      display.finish();
      releaseClaimsQuietly(db, owner);
      throw Error(std::string("bench stopped by a database error: ") + e.what() + "; the " +
                  std::to_string(summary.completed) +
                  " trial(s) committed by this run are kept, re-run to resume");
    }
  }  // the executor's workers are joined here
  display.finish();
  summary.interrupted = gInterrupts.load() > 0;
  summary.wallSeconds = display.elapsed();
  releaseClaimsQuietly(db, owner);  // what is left: trials claimed, not started (interrupt)
}

/// The names `--pipeline` or `--environment` select among `items`: each name, and each problem
/// set's name.
template <class Items>
std::vector<std::string> itemNames(const Items& items) {
  std::vector<std::string> names;
  for (const auto& i : items) {
    names.push_back(i.name);
    if constexpr (requires { i.problemSet; }) {
      if (!i.problemSet.empty()) names.push_back(i.problemSet);
    }
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

/// "; did you mean 'x'? (known: a, b)" about the unknown name `n` among `names`.
std::string unknownNameHint(const std::string& n, const std::vector<std::string>& names) {
  std::string known;
  for (const std::string& name : names) known += (known.empty() ? "" : ", ") + name;
  return didYouMean(n, names) + " (known: " + known + ")";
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
      if (!found)
        throw Error(std::string("no ") + what + " named '" + n + "' in the experiment" +
                    unknownNameHint(n, itemNames(items)));
    }
    std::erase_if(items, [&](const auto& i) {
      return std::none_of(names.begin(), names.end(),
                          [&](const std::string& n) { return matches(i, n); });
    });
  };
  keep(config.pipelines, pipelines, "pipeline");
  keep(config.environments, environments, "environment");
}

unsigned jobsOf(const BenchOptions& options) {
  return options.jobs > 0 ? options.jobs : std::clamp(availableCpus(), 1u, kMaxJobs);
}

unsigned workersFor(const BenchOptions& options, std::size_t trials) {
  return static_cast<unsigned>(std::clamp<std::size_t>(trials, 1, std::max(1u, jobsOf(options))));
}

namespace {

/// The CPUs of a cgroup v2 `cpu.max` line ("QUOTA PERIOD", or "max PERIOD": no limit),
/// rounded up; 0 for no limit or an unreadable file.
unsigned cgroupQuotaCpus(const std::filesystem::path& cpuMax) {
  std::ifstream in(cpuMax);
  std::string quota;
  double period = 0.0;
  if (!(in >> quota >> period) || quota == "max" || !(period > 0.0)) return 0;
  char* end = nullptr;
  const double q = std::strtod(quota.c_str(), &end);
  if (end == quota.c_str() || !(q > 0.0)) return 0;
  return static_cast<unsigned>(std::max(1.0, std::ceil(q / period)));
}

/// The smallest CPU quota of this process's cgroup v2 and its ancestors (/proc/self/cgroup's
/// "0::PATH" under /sys/fs/cgroup); 0 when none is set or the files are missing.
unsigned cgroupCpuLimit() {
  std::ifstream in("/proc/self/cgroup");
  std::string line, path;
  while (std::getline(in, line)) {
    if (line.rfind("0::", 0) == 0) path = line.substr(3);
  }
  if (path.empty()) return 0;
  unsigned limit = 0;
  for (std::filesystem::path dir = std::filesystem::path("/sys/fs/cgroup") / path.substr(1);;
       dir = dir.parent_path()) {
    const unsigned cpus = cgroupQuotaCpus(dir / "cpu.max");
    if (cpus > 0 && (limit == 0 || cpus < limit)) limit = cpus;
    if (dir == "/sys/fs/cgroup" || !dir.has_parent_path() || dir == dir.parent_path()) break;
  }
  return limit;
}

}  // namespace

unsigned availableCpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  unsigned cpus = ::sched_getaffinity(0, sizeof set, &set) == 0
                      ? static_cast<unsigned>(std::max(1, CPU_COUNT(&set)))
                      : std::max(1u, std::thread::hardware_concurrency());
  const unsigned quota = cgroupCpuLimit();
  if (quota > 0) cpus = std::min(cpus, quota);
  return cpus;
}

void prepareExperiment(ExperimentConfig& config, const Registries& registries,
                       const BenchOptions& options) {
  filterExperiment(config, options.pipelines, options.environments);
  if (options.trials > 0) config.trials = options.trials;
  checkTrialCount(config);
  if (options.strict) config.strict = true;
  checkExperiment(config, registries);
}

BenchSummary runBenchmark(ExperimentConfig config, const Registries& registries,
                          const BenchOptions& options, const ExecutorFactory& executor) {
  prepareExperiment(config, registries, options);
  return runPreparedBenchmark(config, registries, options, executor);
}

BenchSummary runPreparedBenchmark(const ExperimentConfig& config, const Registries& registries,
                                  const BenchOptions& options, const ExecutorFactory& executor) {
  BenchSummary summary;
  // A dry run plans on a copy in memory: it creates no file and changes no existing one.
  const bool copy = options.dryRun && std::filesystem::exists(options.database);
  BenchmarkDatabase db(options.dryRun ? std::string(":memory:") : options.database, true,
                       copy ? options.database : std::string());
  ClaimPolicy policy;
  policy.maxRetries = options.retryCrashes ? 1 : 0;
  BenchPlan plan =
      planTasks(config, registries, db, options.database, policy, options.shard, summary);
  warnAboutProblems(config);
  if (!options.quiet || options.dryRun) printPlan(config, summary, options);
  if (options.dryRun) return summary;
  if (!plan.tasks.empty()) {
    runTasks(config, registries, db, policy, std::move(plan.tasks), executor, options, summary);
  }
  countCrashes(config, db, plan, summary);
  return summary;
}

}  // namespace lesplan::bench
