// `lesplan plot DB -o DIR`: Figure-4-like plots per environment, and trees of 2-D environments.
#include <cstdio>
#include <filesystem>

#include "bench_lib/plot_runner.h"
#include "cli_common.h"

namespace lesplan::cli {
namespace {

/// Loads the user's plugins (never one a database names), then plots; a database whose stored
/// settings are refused (bench_lib/stored_pipeline.h) is an Error: exit status 2.
void runPlot(bench::PlotOptions o, const std::vector<std::string>& plugins) {
  loadPlugins(plugins);
  o.plugins = plugins;
  if (o.lesplan.empty()) o.lesplan = std::filesystem::read_symlink("/proc/self/exe").string();
  for (const std::string& f : bench::makePlots(o, registries())) {
    std::printf("wrote %s\n", f.c_str());
  }
}

}  // namespace

void addPlotCommand(CLI::App& app) {
  auto o = std::make_shared<bench::PlotOptions>();
  auto plugins = std::make_shared<std::vector<std::string>>();
  auto* cmd = app.add_subcommand("plot",
                                 "figures like the LES paper's Fig. 4 (best cost, "
                                 "rewirings, iterations vs time) and Fig. 2 (2-D trees). "
                                 "A database's settings are checked before anything runs: "
                                 "one naming a key that is not a pipeline setting (plugin, "
                                 "...), an unregistered module or a free-text parameter is "
                                 "refused with exit status 2; nothing it names is loaded");
  cmd->add_option("database", o->database, "results database")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--out", o->directory, "output directory")->required();
  cmd->add_option("--experiment", o->experiment, "only this experiment (NAME/ENV, NAME or ENV)");
  cmd->add_option("--python", o->python, "Python interpreter with matplotlib")
      ->capture_default_str();
  cmd->add_option("--script-dir", o->scriptDir, "folder of plot_bench.py and plot_plan.py");
  cmd->add_option("--tree-time", o->treeSeconds,
                  "seconds of the representative 2-D trials "
                  "(default: the experiment's budget)")
      ->check(realIn(0.0, kMaxFlagMagnitude, true));
  cmd->add_flag("!--no-trees", o->trees, "skip the representative 2-D trials and tree pictures");
  cmd->add_option("--plugin", *plugins, "plugin shared library (for the representative trials)");
  cmd->callback([o, plugins] { runPlot(*o, *plugins); });
}

}  // namespace lesplan::cli
