#pragma once
/// @file database_merger.h
/// `lesplan merge A.db B.db ... -o ALL.db`: joins the databases of shards of one experiment
/// (`lesplan bench --shard I/N`) into one.

#include <cstddef>
#include <string>
#include <vector>

#include "bench_lib/benchmark_database.h"

namespace lesplan::bench {

/// What a merge did.
struct MergeSummary {
  std::size_t inputs = 0;
  std::size_t runs = 0;        ///< runs copied into the output
  std::size_t duplicates = 0;  ///< runs of trials the output held already, skipped
  /// One line per input with duplicates (also printed to stderr as warnings).
  std::vector<std::string> warnings;
};

/// Copies the experiments, planner configurations, runs and progress of benchmark databases into
/// one (created when missing; runs it holds stay). An experiment is one row per (name,
/// config_hash) as in `lesplan bench`, and a planner configuration one per (name, settings), so
/// the rows of shards of one experiment meet. A run of a trial the output holds already is
/// skipped (the first one merged is kept) and counted in a warning. Trial claims are not copied.
///
/// Before anything is written, every input is checked: it must be a benchmark database, and an
/// experiment it shares by name with another input (or the output) must come from the same
/// experiment file (experiments.file_hash of its latest row, when both have one); otherwise
/// Error names both files; so does an input that is the output file (also through a link). The
/// output is written in one transaction per input. Inputs are opened read-only and never
/// written: one of an older schema version is read as it is (not migrated), and of its runs of
/// one trial the first that is not a crash is copied, the others are counted as duplicates.
class DatabaseMerger final {
 public:
  explicit DatabaseMerger(std::string output) : output_(std::move(output)) {}
  MergeSummary merge(const std::vector<std::string>& inputs);

 private:
  void checkInputs(const std::vector<std::string>& inputs);
  void mergeOne(BenchmarkDatabase& out, const std::string& input, MergeSummary& summary);

  std::string output_;
};

}  // namespace lesplan::bench
