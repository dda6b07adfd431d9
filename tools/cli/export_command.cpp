// `lesplan export DB -o DIR`: OMPL benchmark log files, one per experiment.
#include <cstdio>

#include "bench_lib/benchmark_database.h"
#include "bench_lib/ompl_log_writer.h"
#include "cli_common.h"

namespace lesplan::cli {
namespace {

struct ExportOptions {
  std::string database;
  std::string experiment;
  std::string out;
};

void runExport(const ExportOptions& o) {
  bench::BenchmarkDatabase db(o.database, false);
  for (const std::string& path : bench::exportOmplLogs(db, o.experiment, o.out)) {
    std::printf("wrote %s\n", path.c_str());
  }
}

}  // namespace

void addExportCommand(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  auto* cmd = app.add_subcommand("export",
                                 "write OMPL benchmark logs (for "
                                 "ompl_benchmark_statistics / Planner Arena)");
  cmd->add_option("database", o->database, "results database")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--experiment", o->experiment, "only this experiment (NAME/ENV, NAME or ENV)");
  cmd->add_option("-o,--out", o->out, "output directory")->required();
  cmd->callback([o] { runExport(*o); });
}

}  // namespace lesplan::cli
