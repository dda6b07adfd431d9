// `lesplan export DB -o DIR`: OMPL benchmark log files, one per experiment;
// `lesplan export DB --planner-arena FILE`: a copy of the database for Planner Arena.
#include <cstdio>

#include "bench_lib/benchmark_database.h"
#include "bench_lib/ompl_log_writer.h"
#include "bench_lib/planner_arena_export.h"
#include "cli_common.h"

namespace lesplan::cli {
namespace {

struct ExportOptions {
  std::string database;
  std::string experiment;
  std::string out;
  std::string plannerArena;
};

void runExport(const ExportOptions& o) {
  if (o.out.empty() && o.plannerArena.empty()) {
    throw Error("export: nothing to write: give -o DIR (OMPL logs) or --planner-arena FILE");
  }
  if (!o.out.empty()) {
    bench::BenchmarkDatabase db(o.database, false);
    for (const std::string& path : bench::exportOmplLogs(db, o.experiment, o.out)) {
      std::printf("wrote %s\n", path.c_str());
    }
  }
  if (!o.plannerArena.empty()) {
    const std::size_t n = bench::exportPlannerArena(o.database, o.experiment, o.plannerArena);
    std::printf("wrote %s (%zu experiment(s), for Planner Arena)\n", o.plannerArena.c_str(), n);
  }
}

}  // namespace

void addExportCommand(CLI::App& app) {
  auto o = std::make_shared<ExportOptions>();
  auto* cmd = app.add_subcommand("export",
                                 "write OMPL benchmark logs (for "
                                 "ompl_benchmark_statistics / Planner Arena) or a database copy "
                                 "for Planner Arena");
  cmd->add_option("database", o->database, "results database")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--experiment", o->experiment, "only this experiment (NAME/ENV, NAME or ENV)");
  cmd->add_option("-o,--out", o->out, "output directory of the OMPL logs");
  cmd->add_option("--planner-arena", o->plannerArena,
                  "write a new SQLite file for Planner Arena: OMPL's experiments columns and the "
                  "dimension (its problem parameter), without lesplan's bookkeeping columns");
  cmd->callback([o] { runExport(*o); });
}

}  // namespace lesplan::cli
