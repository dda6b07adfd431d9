// `lesplan bench EXPERIMENT.yaml`: runs an experiment file into an OMPL-format SQLite database.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <optional>

#include "bench_lib/bench_launch.h"
#include "bench_lib/bench_runner.h"
#include "bench_lib/benchmark_database.h"
#include "bench_lib/plot_runner.h"
#include "bench_lib/report_writer.h"
#include "bench_lib/stored_pipeline.h"
#include "cli_common.h"
#include "view/bench_views.h"
#include "view/view_page.h"

namespace lesplan::cli {
namespace {

struct BenchCommandOptions {
  std::string experiment;
  bench::BenchOptions bench;
  std::string out;
  std::vector<std::string> plugins;
  std::string shard;  // --shard I/N, parsed by bench::Shard::parse
  bool views = true;
  bool json = false;  // --json: the summary as JSON on stdout, the rest on stderr
  /// The environment arguments of the experiment's problems (view::BenchViewOptions).
  std::map<std::string, std::vector<std::string>> problems;
};

/// configEnvironmentArguments() of each problem of a problem set of `config`.
std::map<std::string, std::vector<std::string>> problemArguments(
    const bench::ExperimentConfig& config) {
  std::map<std::string, std::vector<std::string>> out;
  for (const bench::EnvironmentConfig& e : config.environments) {
    if (!e.problemSet.empty()) out[e.name] = bench::configEnvironmentArguments(e);
  }
  return out;
}

/// After the run: figures and the report in `out`.
void plotAndReport(const BenchCommandOptions& o, const std::string& experimentName) {
  bench::PlotOptions plot;
  plot.database = o.bench.database;
  plot.directory = o.out;
  plot.experiment = experimentName;
  plot.lesplan = std::filesystem::read_symlink("/proc/self/exe").string();
  plot.plugins = o.plugins;
  const std::vector<std::string> files = bench::makePlots(plot, registries());
  bench::BenchmarkDatabase db(o.bench.database, false);
  bench::ReportOptions report;
  report.experiment = experimentName;
  bench::writeReport(db, o.out, report);
  std::printf("figures:\n");
  for (const std::string& f : files) std::printf("  %s\n", f.c_str());
  std::printf("report: %s/report.md (tables: summary.csv, mann_whitney.csv)\n", o.out.c_str());
  if (!o.views) return;
  const std::filesystem::path three =
      std::filesystem::path(view::defaultThreeDir()) / "three.min.js";
  if (!std::filesystem::is_regular_file(three)) {
    std::printf("views skipped: three.js not found at %s (install libjs-three)\n",
                three.string().c_str());
    return;
  }
  view::BenchViewOptions views;
  views.database = o.bench.database;
  views.directory = o.out;
  views.experiment = experimentName;
  views.lesplan = plot.lesplan;
  views.plugins = o.plugins;
  views.environments = o.problems;
  std::printf("views (the best trial of each pipeline, re-run):\n");
  for (const std::string& f : view::writeBenchViews(views, registries()))
    std::printf("  %s\n", f.c_str());
}

/// --json: the run's counts and the report's summary table (reportSummaryJson) on stdout.
void printJson(const BenchCommandOptions& o, const std::string& name,
               const bench::BenchSummary& s) {
  bench::BenchmarkDatabase db(o.bench.database, false);
  bench::ReportOptions report;
  report.experiment = name;
  const nlohmann::json j = {{"experiment", name},
                            {"database", o.bench.database},
                            {"trials",
                             {{"planned", s.planned},
                              {"completed", s.completed},
                              {"skipped", s.skipped},
                              {"elsewhere", s.elsewhere},
                              {"crashed", s.crashed}}},
                            {"wall_seconds", s.wallSeconds},
                            {"results", bench::reportSummaryJson(db, report)}};
  std::cout << j.dump(2) << std::endl;
}

/// A warning line when --jobs asks for more workers than the CPUs this process may use.
void warnAboutJobs(unsigned jobs) {
  const unsigned cpus = bench::availableCpus();
  if (jobs <= cpus) return;
  std::fprintf(stderr,
               "lesplan bench: warning: --jobs %u is more than the %u CPU(s) this process may "
               "use: trials share CPUs and their times grow\n",
               jobs, cpus);
}

void runBench(BenchCommandOptions o) {
  if (o.json && o.bench.dryRun) throw Error("--json reports a run's results: not with --dry-run");
  std::optional<StdoutToStderr> text;  // with --json, the text goes to stderr
  if (o.json) text.emplace();
  o.bench.quiet = o.bench.quiet || o.json;
  loadPlugins(o.plugins);
  if (o.bench.jobs > 0) warnAboutJobs(o.bench.jobs);
  if (!o.shard.empty()) o.bench.shard = bench::Shard::parse(o.shard);
  bench::ExperimentConfig config = bench::loadExperimentFile(o.experiment);
  if (o.bench.database.empty()) o.bench.database = "results/" + config.name + ".db";
  // Alone, or a rank of an MPI launch: only the leader (rank 0) touches files and reports.
  const std::unique_ptr<bench::BenchLaunch> launch = bench::detectLaunch();
  const std::filesystem::path parent = std::filesystem::path(o.bench.database).parent_path();
  const bool writes = launch->leads() && !o.bench.dryRun;
  if (!parent.empty() && writes) std::filesystem::create_directories(parent);
  if (!o.out.empty() && writes) prepareOutputDirectory(o.out, "--out");
  const std::string name = config.name;
  o.problems = problemArguments(config);
  const bench::BenchSummary s = launch->run(std::move(config), registries(), o.bench);
  if (!writes) return;
  std::printf("%s: %zu trial(s) run now, %zu were already stored, ", name.c_str(), s.completed,
              s.skipped);
  if (s.elsewhere > 0) std::printf("%zu stored or run by another process, ", s.elsewhere);
  std::printf("%zu of %zu in %s (%.1f s)\n", s.completed + s.skipped, s.planned,
              o.bench.database.c_str(), s.wallSeconds);
  if (s.interrupted) {
    std::fflush(stdout);
    std::fprintf(stderr,
                 "lesplan: interrupted: re-run the same command to run the %zu missing trial(s)\n",
                 s.planned - s.completed - s.skipped - s.elsewhere);
    throw ExitStatus{130};
  }
  if (!o.out.empty()) plotAndReport(o, name);
  text.reset();
  if (o.json) printJson(o, name, s);
  if (s.crashed > 0) {
    // Exit status 1: the bench ran, but trials of the experiment crashed (see the help text).
    std::fprintf(stderr,
                 "lesplan bench: %zu trial(s) stored as Crash (first: %s); their errors are in "
                 "runs.error%s\n",
                 s.crashed, s.firstCrash.c_str(),
                 o.bench.retryCrashes ? "" : "; re-run without --no-retry to run them again");
    std::fflush(stdout);
    std::fflush(stderr);
    std::exit(1);
  }
}

}  // namespace

void addBenchCommand(CLI::App& app) {
  auto o = std::make_shared<BenchCommandOptions>();
  auto* cmd = app.add_subcommand("bench",
                                 "run an experiment file (trials in parallel) into a "
                                 "SQLite database with OMPL's benchmark schema; "
                                 "re-running resumes an interrupted experiment, and "
                                 "benches started on one database split its trials. "
                                 "Exit status: 0 when every trial is stored without a crash "
                                 "(problems of a problem set that are invalid are recorded "
                                 "as such, with a warning, and do not change it), "
                                 "1 when some trial is stored as Crash (retried once on "
                                 "resume), 2 for a bad experiment or option or a database "
                                 "error (trials committed before it are kept)");
  cmd->add_option("experiment", o->experiment, "experiment file (YAML)")->required();
  cmd->add_option("--db", o->bench.database, "results database (default: results/NAME.db)");
  cmd->add_option(
         "-j,--jobs", o->bench.jobs,
         "parallel trials (default: the CPUs this process may use: affinity, cgroup quota)")
      ->check(integerIn(1, bench::kMaxJobs));
  cmd->add_option("--trials", o->bench.trials, "override the file's trial count (>= 1)")
      ->check(integerIn(1, 1000000));
  cmd->add_option("--pipeline", o->bench.pipelines,
                  "run only this pipeline (repeatable; a "
                  "swept pipeline's base name selects all)");
  cmd->add_option("--environment", o->bench.environments, "run only this environment (repeatable)");
  cmd->add_option("--shard", o->shard,
                  "run only share I of N of the trials (I/N, 0 <= I < N; trial k of the "
                  "experiment's order is in share k mod N), e.g. into a database per share "
                  "joined by `lesplan merge`");
  cmd->add_option("-o,--out", o->out, "afterwards, write the figures and the report here");
  cmd->add_option("--plugin", o->plugins, "plugin shared library to load (repeatable)");
  cmd->add_flag("!--no-views", o->views,
                "with -o: skip the 3-D views (they re-run the best trial of each pipeline)");
  cmd->add_flag("--dry-run", o->bench.dryRun, "validate and print what would run");
  cmd->add_flag("--strict", o->bench.strict,
                "a problem whose start state gives values of joints the URDF declares fixed is "
                "an error (default: they are ignored, with a warning per problem set)");
  cmd->add_flag("--quiet", o->bench.quiet, "no progress output");
  cmd->add_flag("--json", o->json,
                "print the summary (trial counts; per environment and pipeline the success "
                "rate, median first-solution time and final cost) as JSON on stdout; the "
                "other output goes to stderr, no progress");
  cmd->add_flag(
      "--no-retry", [o](std::int64_t) { o->bench.retryCrashes = false; },
      "do not run again the trials stored as Crash (by default each is run once more)");
  cmd->callback([o] { runBench(*o); });
}

}  // namespace lesplan::cli
