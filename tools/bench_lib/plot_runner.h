#pragma once
/// @file plot_runner.h
/// `lesplan plot`: Figure-4-like plots by tools/plot_bench.py (matplotlib), and for 2-D
/// environments one representative trial per pipeline drawn by tools/plot_plan.py (Fig. 2).

#include <string>
#include <vector>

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
};

/// The folder of the plotting scripts: $LESPLAN_TOOLS_DIR, else the source tree's tools/.
[[nodiscard]] std::string defaultScriptDir();

/// Makes the figures; returns the files written. Throws Error when a script fails.
std::vector<std::string> makePlots(const PlotOptions& options);

struct PlannerRecord;
struct ExperimentRecord;
/// `lesplan plan` arguments reproducing a pipeline from its stored settings.
[[nodiscard]] std::vector<std::string> planArguments(const PlannerRecord& planner);
/// `lesplan plan` arguments selecting the experiment's environment (--env, --env-param ...).
[[nodiscard]] std::vector<std::string> environmentArguments(const ExperimentRecord& experiment);
/// Runs `argv` (shell-quoted); throws Error naming `what` and the command when it fails: unless
/// it exits with 0 or, with `noSolutionIsFine`, 1 (`lesplan plan`'s status for a run without a
/// solution, which is still worth drawing).
void runCommand(const std::vector<std::string>& argv, const std::string& what,
                bool noSolutionIsFine = false);

}  // namespace lesplan::bench
