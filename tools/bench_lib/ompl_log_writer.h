#pragma once
/// @file ompl_log_writer.h
/// `lesplan export`: OMPL benchmark log files from the database, one per experiment, in the
/// format ompl_benchmark_statistics reads (OMPL 1.5.2).

#include <string>
#include <vector>

#include "bench_lib/benchmark_database.h"

namespace lesplan::bench {

/// The log text of one experiment.
[[nodiscard]] std::string omplLogText(BenchmarkDatabase& db, const ExperimentRecord& experiment);

/// Writes DIR/<safePathComponent(experiment name)>.log ('/' as '_': output_paths.h) for each
/// experiment matching `filter` (all when empty), each checked to lie inside DIR; returns the
/// paths. Throws Error when nothing matches.
std::vector<std::string> exportOmplLogs(BenchmarkDatabase& db, const std::string& filter,
                                        const std::string& directory);

}  // namespace lesplan::bench
