#pragma once
/// @file plot_runner.h
/// `lesplan plot`: Figure-4-like plots by tools/plot_bench.py (matplotlib), and for 2-D
/// environments one representative trial per pipeline drawn by tools/plot_plan.py (Fig. 2).

#include <string>
#include <vector>

#include "lesplan/lesplan.h"

namespace lesplan::bench {

struct PlotOptions {
  std::string database;
  std::string directory;
  std::string experiment;  // filter (empty: all)
  std::string python = "/usr/bin/python3";
  /// Folder holding plot_bench.py and plot_plan.py (default: the source tree's tools/).
  std::string scriptDir;
  /// The `lesplan` executable for the representative trials (default: /proc/self/exe).
  std::string lesplan;
  bool trees = true;
  /// Seconds of the representative trials (0: the experiment's budget).
  double treeSeconds = 0.0;
  /// Plugins the representative trials load (`--plugin`, from the command line only).
  std::vector<std::string> plugins;
};

/// The folder of the plotting scripts: $LESPLAN_TOOLS_DIR, else the source tree's tools/.
[[nodiscard]] std::string defaultScriptDir();

/// Makes the figures; returns the files written. Before anything runs, every stored pipeline of
/// the plotted experiments (and, with trees, every 2-D experiment's environment) is checked
/// against `registries` (stored_pipeline.h): a database naming a key that is not a pipeline
/// setting (`plugin`, ...) is refused with an Error naming it, and nothing is run or written.
/// Every file is named by safePathComponent() and checked to lie inside options.directory.
/// OMPL pipelines get no tree picture (`lesplan plan` does not run them). Throws Error when a
/// script or a trial fails.
std::vector<std::string> makePlots(const PlotOptions& options, const Registries& registries);

/// "--plugin P" for each of `plugins`: what a `lesplan plan` child needs to see the modules the
/// user loaded.
[[nodiscard]] std::vector<std::string> pluginArguments(const std::vector<std::string>& plugins);
/// Runs `argv` (shell-quoted); throws Error naming `what` and the command when it fails: unless
/// it exits with 0 or, with `noSolutionIsFine`, 1 (`lesplan plan`'s status for a run without a
/// solution, which is still worth drawing).
void runCommand(const std::vector<std::string>& argv, const std::string& what,
                bool noSolutionIsFine = false);

}  // namespace lesplan::bench
