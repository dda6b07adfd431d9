#include "bench_lib/database_merger.h"

#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <set>

namespace lesplan::bench {
namespace {

/// Per experiment (bench) name, the file hash of its latest row that has one.
std::map<std::string, std::string> fileHashes(BenchmarkDatabase& db) {
  std::map<std::string, std::string> out;
  for (const ExperimentRecord& r : db.experiments()) {  // ordered by id: the latest wins
    if (!r.fileHash.empty()) out[r.benchName] = r.fileHash;
  }
  return out;
}

/// True when `a` and `b` name one file (also through links), or would (`b` missing).
bool sameFile(const std::string& a, const std::string& b) {
  if (std::filesystem::exists(b)) return std::filesystem::equivalent(a, b);
  return std::filesystem::weakly_canonical(a) == std::filesystem::weakly_canonical(b);
}

std::string quoted(const std::string& identifier) { return "\"" + identifier + "\""; }

/// The column names of `table` in `db` without `skip`, and "?, ?, ..." for as many.
struct ColumnList {
  std::vector<std::string> names;
  std::string joined;
  std::string placeholders;
  [[nodiscard]] int indexOf(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (names[i] == name) return static_cast<int>(i);
    }
    throw Error("merge: the input's table has no column '" + name + "'");
  }
};

ColumnList columnList(SqliteConnection& db, const std::string& table, const std::string& skip) {
  ColumnList c;
  for (const auto& [name, type] : db.columns(table)) {
    if (name == skip) continue;
    c.joined += (c.names.empty() ? "" : ", ") + quoted(name);
    c.placeholders += c.names.empty() ? "?" : ", ?";
    c.names.push_back(name);
  }
  return c;
}

/// Adds to `out`'s table the columns of `in`'s that it lacks (module counters of runs).
void addMissingColumns(SqliteConnection& out, SqliteConnection& in, const std::string& table) {
  std::set<std::string> have;
  for (const auto& [name, type] : out.columns(table)) have.insert(name);
  for (const auto& [name, type] : in.columns(table)) {
    if (have.insert(name).second) {
      out.exec("ALTER TABLE " + table + " ADD " + quoted(name) + " " + type);
    }
  }
}

/// Copies the progress rows of run `from` of `in` as those of run `to` of `out`.
void copyProgress(SqliteConnection& in, SqliteConnection& out, std::int64_t from, std::int64_t to) {
  const ColumnList c = columnList(in, "progress", "");
  const int runid = c.indexOf("runid");
  SqliteStatement read = in.prepare("SELECT " + c.joined + " FROM progress WHERE runid = ?");
  read.bind(1, from);
  SqliteStatement write = out.prepare("INSERT OR IGNORE INTO progress (" + c.joined + ") VALUES (" +
                                      c.placeholders + ")");
  while (read.step()) {
    for (int i = 0; i < static_cast<int>(c.names.size()); ++i) {
      write.bind(i + 1, i == runid ? SqlValue{to} : read.column(i));
    }
    write.run();
  }
}

/// Copies the runs of `in` (and their progress) into `out` with the experiment and planner ids
/// mapped; skips trials `out` holds and counts them in `duplicates` (`first`: the first one).
/// Runs are read in id order, crashes last: of an input of an older schema that stores a trial
/// more than once, the first run that is not a crash is the one copied (as its migration keeps).
std::size_t copyRuns(SqliteConnection& in, SqliteConnection& out,
                     const std::map<std::int64_t, std::int64_t>& experiments,
                     const std::map<std::int64_t, std::int64_t>& planners, std::size_t& duplicates,
                     std::string& first) {
  const ColumnList c = columnList(in, "runs", "id");
  const int e = c.indexOf("experimentid");
  const int p = c.indexOf("plannerid");
  const int t = c.indexOf("trial");
  SqliteStatement read = in.prepare("SELECT id, " + c.joined + " FROM runs ORDER BY status IS " +
                                    std::to_string(static_cast<int>(RunStatus::kCrash)) + ", id");
  SqliteStatement held =
      out.prepare("SELECT 1 FROM runs WHERE experimentid = ? AND plannerid = ? AND trial = ?");
  SqliteStatement write =
      out.prepare("INSERT INTO runs (" + c.joined + ") VALUES (" + c.placeholders + ")");
  std::size_t copied = 0;
  while (read.step()) {
    const auto ei = experiments.find(read.columnInt(e + 1));
    const auto pi = planners.find(read.columnInt(p + 1));
    if (ei == experiments.end() || pi == planners.end()) continue;  // a dangling run
    held.bind(1, ei->second).bind(2, pi->second).bind(3, read.column(t + 1));
    const bool duplicate = held.step();
    held.reset();
    if (duplicate) {
      if (duplicates++ == 0) first = std::to_string(read.columnInt(t + 1));
      continue;
    }
    for (int i = 0; i < static_cast<int>(c.names.size()); ++i) {
      const SqlValue v = i == e   ? SqlValue{ei->second}
                         : i == p ? SqlValue{pi->second}
                                  : read.column(i + 1);
      write.bind(i + 1, v);
    }
    write.run();
    copyProgress(in, out, read.columnInt(0), out.lastInsertId());
    ++copied;
  }
  return copied;
}

}  // namespace

void DatabaseMerger::checkInputs(const std::vector<std::string>& inputs) {
  if (inputs.empty()) throw Error("merge: no input database");
  std::map<std::string, std::pair<std::string, std::string>> seen;  // bench -> (hash, file)
  auto check = [&seen](BenchmarkDatabase& db, const std::string& file) {
    for (const auto& [bench, hash] : fileHashes(db)) {
      const auto [it, fresh] = seen.emplace(bench, std::make_pair(hash, file));
      if (!fresh && it->second.first != hash) {
        throw Error("'" + file + "' and '" + it->second.second + "' hold experiment '" + bench +
                    "' from different experiment files (file hash " + hash + " vs " +
                    it->second.first + "); merge only databases of one experiment file");
      }
    }
  };
  for (const std::string& in : inputs) {
    if (!std::filesystem::is_regular_file(in)) throw Error("merge: no database file '" + in + "'");
    if (sameFile(in, output_)) throw Error("merge: '" + in + "' is the output too");
    std::optional<BenchmarkDatabase> db;
    try {
      db.emplace(in, BenchmarkDatabase::ReadOnly{});
    } catch (const Error& e) {
      throw Error("merge: '" + in + "' is not a lesplan benchmark database (" + e.what() + ")");
    }
    check(*db, in);
  }
  if (std::filesystem::exists(output_)) {
    BenchmarkDatabase db(output_, BenchmarkDatabase::ReadOnly{});
    check(db, output_);
  }
}

void DatabaseMerger::mergeOne(BenchmarkDatabase& out, const std::string& input,
                              MergeSummary& summary) {
  BenchmarkDatabase in(input, BenchmarkDatabase::ReadOnly{});
  std::map<std::int64_t, std::int64_t> experiments;
  for (const ExperimentRecord& r : in.experiments()) {
    experiments[r.id] = out.findOrCreateExperiment(r);
  }
  std::map<std::int64_t, std::int64_t> planners;
  {
    SqliteStatement s = in.connection().prepare("SELECT id, name, settings FROM plannerConfigs");
    while (s.step())
      planners[s.columnInt(0)] = out.findOrCreatePlanner(s.columnText(1), s.columnText(2));
  }
  SqliteTransaction transaction(out.connection());
  addMissingColumns(out.connection(), in.connection(), "runs");
  std::size_t duplicates = 0;
  std::string first;
  summary.runs +=
      copyRuns(in.connection(), out.connection(), experiments, planners, duplicates, first);
  transaction.commit();
  if (duplicates == 0) return;
  summary.duplicates += duplicates;
  summary.warnings.push_back("'" + input + "': skipped " + std::to_string(duplicates) +
                             " run(s) of trials merged already (the first merged is kept; first "
                             "skipped: trial " +
                             first + ")");
  std::fprintf(stderr, "lesplan merge: warning: %s\n", summary.warnings.back().c_str());
}

MergeSummary DatabaseMerger::merge(const std::vector<std::string>& inputs) {
  checkInputs(inputs);
  BenchmarkDatabase out(output_, true);
  MergeSummary summary;
  for (const std::string& in : inputs) {
    mergeOne(out, in, summary);
    ++summary.inputs;
  }
  return summary;
}

}  // namespace lesplan::bench
