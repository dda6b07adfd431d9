#pragma once
/// @file problem_set_report.h
/// The report of problem sets (MotionBenchMaker-style directories of MoveIt problems): one table
/// per set and pipeline over all its problems, and a per-problem CSV.

#include <string>
#include <vector>

#include "bench_lib/benchmark_database.h"

namespace lesplan::bench {

/// The problem set an experiment row belongs to ("" for other environments), from its resolved
/// configuration.
[[nodiscard]] std::string problemSetOf(const ExperimentRecord& experiment);

/// Appends to `md` one table per problem set: per pipeline, the problems and runs, the fraction
/// of runs solved within the budget, the time to the first solution (median and 95th percentile
/// over runs, an unsolved run counted as the budget) and the median initial (first-solution) and
/// final costs over the solved runs. `sets` receives the same as CSV rows and `problems` one row
/// per run (problem, scene and request files, pipeline, trial, solved, times and costs).
/// Problems recorded as invalid (ExperimentRecord::invalid) are not in the statistics: below
/// the table, their count and each id with its reason; `sets` gives their count per set
/// (column invalid_problems).
void summariseProblemSets(BenchmarkDatabase& db, const std::vector<ExperimentRecord>& experiments,
                          std::string& md, std::string& sets, std::string& problems);

/// The header lines of the two CSV files.
[[nodiscard]] std::string problemSetsCsvHeader();
[[nodiscard]] std::string problemsCsvHeader();

}  // namespace lesplan::bench
