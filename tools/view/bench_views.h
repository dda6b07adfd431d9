#pragma once
/// @file bench_views.h
/// The views of `lesplan bench -o`: one page per experiment (environment or problem) showing the
/// best trial of each pipeline.
///
/// The database keeps each trial's statistics and progress but not its path, so the best trial
/// (the solved one with the lowest best cost, the lowest trial number among equals) is run again
/// by `lesplan plan` with its seed and, when the database knows its iteration count, with that
/// many iterations as the budget (and a time budget of 4 x the experiment's plus 10 s so that the
/// iterations, not the clock, end it). lesplan is deterministic under an iteration budget, so the
/// re-run repeats the trial unless the pipeline depends on the clock (a refinement's time share,
/// or a re-run that hits the time budget); each run's note says whether the re-run's best cost
/// equals the stored one. OMPL pipelines (`ompl:*`) are not re-run: `lesplan plan` does not run
/// them; the page lists them as not shown.

#include <map>
#include <string>
#include <vector>

#include "lesplan/lesplan.h"

namespace lesplan::view {

struct BenchViewOptions {
  std::string database;
  /// The output directory: pages go to DIRECTORY/views/<experiment>.html, the re-runs to
  /// DIRECTORY/views/<experiment>/<pipeline>/ (names mapped by bench::safePathComponent()).
  std::string directory;
  /// Only this experiment (NAME/ENV, NAME or ENV; empty: all).
  std::string experiment;
  /// The `lesplan` executable that re-runs the trials.
  std::string lesplan;
  /// three.js folder (empty: the default).
  std::string threeDir;
  /// Plugins the re-runs load (`--plugin`, from the command line only).
  std::vector<std::string> plugins;
  /// `lesplan plan` environment arguments by environment name (experiments.environment) that
  /// replace the ones read from the database: those of the problems of a problem set, from the
  /// experiment file that was just run (bench::configEnvironmentArguments()). A problem is not
  /// a registered environment, and its parameters name files, which a database may not.
  std::map<std::string, std::vector<std::string>> environments;
};

/// Writes the pages; returns their paths. Before the first re-run, every stored pipeline and
/// environment it re-runs (but those of options.environments) is checked against `registries`
/// (bench_lib/stored_pipeline.h): a database naming a key that is not a pipeline setting (`plugin`,
/// ...), an unregistered module or environment, or a free-text parameter is refused with an Error
/// naming it, and nothing runs. Directories and pages are named by safePathComponent() and checked
/// to lie inside options.directory. A problem of a problem set (bench::problemSetOf()) without
/// arguments in options.environments has no page (a line on stdout counts them). Throws Error when
/// a re-run fails or three.js is missing.
std::vector<std::string> writeBenchViews(const BenchViewOptions& options,
                                         const Registries& registries);

}  // namespace lesplan::view
