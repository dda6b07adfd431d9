// `lesplan report DB -o DIR`: Markdown and CSV summary tables with Mann-Whitney U tests.
#include <cstdio>

#include "bench_lib/benchmark_database.h"
#include "bench_lib/report_writer.h"
#include "cli_common.h"

namespace lesplan::cli {
namespace {

struct ReportCommandOptions {
  std::string database;
  std::string out;
  bench::ReportOptions report;
  bool quiet = false;
};

void runReport(const ReportCommandOptions& o) {
  for (double f : o.report.fractions) {
    if (!(f > 0.0 && f <= 1.0)) throw Error("--checkpoints: fractions must be in (0, 1]");
  }
  bench::BenchmarkDatabase db(o.database, false);
  const std::string md = bench::writeReport(db, o.out, o.report);
  if (!o.quiet) std::printf("%s", md.c_str());
  const bool sets = md.find("\n## Problem set ") != std::string::npos;
  std::printf("wrote %s/{report.md,summary.csv,mann_whitney.csv%s}\n", o.out.c_str(),
              sets ? ",problem_sets.csv,problems.csv" : "");
}

}  // namespace

void addReportCommand(CLI::App& app) {
  auto o = std::make_shared<ReportCommandOptions>();
  auto* cmd = app.add_subcommand("report",
                                 "summary tables: cost at time checkpoints (median, "
                                 "IQR), success, first-solution time, iterations/s, "
                                 "Mann-Whitney U tests between pipelines");
  cmd->add_option("database", o->database, "results database")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", o->out, "output directory")->required();
  cmd->add_option("--experiment", o->report.experiment,
                  "only this experiment (NAME/ENV, NAME or ENV)");
  cmd->add_option("--checkpoints", o->report.fractions, "checkpoints as fractions of the budget")
      ->capture_default_str()
      ->check(realIn(0.0, 1.0, true));
  cmd->add_flag("--quiet", o->quiet, "do not print the Markdown");
  cmd->callback([o] { runReport(*o); });
}

}  // namespace lesplan::cli
