#pragma once
/// @file planner_arena_export.h
/// `lesplan export --planner-arena FILE`: a copy of a benchmark database for Planner Arena.
///
/// Planner Arena (the Python package ompl/plannerarena, database.py, and the R app that OMPL
/// shipped as scripts/plannerarena/server.R) lists every column of `experiments` after OMPL's
/// twelve (id, name, totaltime, timelimit, memorylimit, runcount, version, hostname, cpuinfo,
/// date, seed, setup) as a "problem parameter" of a parametrized benchmark (a selector that
/// filters and groups the runs), every column of `runs` after the third as a benchmark attribute
/// and every column of `progress` after the second as a progress attribute; `plannerConfigs` is
/// shown as its name and settings. lesplan keeps its bookkeeping (bench_name, environment,
/// config, config_hash, progress_period, file_hash, invalid) in `experiments`, where report,
/// merge and resume read it; the copy keeps only OMPL's columns and the problem's dimension
/// there.

#include <string>

namespace lesplan::bench {

/// The columns of `experiments` in the copy: OMPL's twelve, then the problem parameters.
[[nodiscard]] const char* plannerArenaExperimentColumns();

/// Writes a new SQLite file `out` with the experiments matching `filter` (all when empty; as
/// BenchmarkDatabase::experiments) of the benchmark database `database` (any schema version this
/// lesplan reads; opened read-only and left as it is): `experiments` with
/// plannerArenaExperimentColumns(), and their `runs`, `progress`, `plannerConfigs` and `enums`
/// with the source's columns, types and ids; OMPL's views. Claims of running trials are left out.
/// The file is written through an exclusively created temporary file beside it and renamed.
/// Returns the number of experiments written. Throws Error when `out` exists (it is never
/// replaced), when nothing matches, or when SQLite fails (the temporary file is removed).
std::size_t exportPlannerArena(const std::string& database, const std::string& filter,
                               const std::string& out);

}  // namespace lesplan::bench
