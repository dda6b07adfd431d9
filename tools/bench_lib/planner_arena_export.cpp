#include "bench_lib/planner_arena_export.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <filesystem>

#include "bench_lib/benchmark_database.h"

namespace lesplan::bench {
namespace {

namespace fs = std::filesystem;

/// OMPL's experiments table (ompl_benchmark_statistics, OMPL 1.5.2) and the problem parameter.
constexpr const char* kExperiments = R"sql(
CREATE TABLE experiments
(id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512),
totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER,
version VARCHAR(128), hostname VARCHAR(1024), cpuinfo TEXT,
date DATETIME, seed VARCHAR(24), setup TEXT,
dimension INTEGER);
)sql";

constexpr const char* kColumns =
    "id, name, totaltime, timelimit, memorylimit, runcount, version, hostname, cpuinfo, date, "
    "seed, setup, dimension";

/// A new empty file beside `out`, created exclusively (never through a planted file or link).
fs::path createTemporary(const fs::path& out) {
  const auto clock = std::chrono::steady_clock::now().time_since_epoch().count();
  for (int n = 0; n < 100; ++n) {
    fs::path tmp = out;
    tmp += ".tmp." + std::to_string(::getpid()) + "." + std::to_string(clock) + "." +
           std::to_string(n);
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW, 0644);
    if (fd >= 0) {
      ::close(fd);
      return tmp;
    }
    if (errno != EEXIST) break;
  }
  throw Error("cannot write '" + out.string() + "': no temporary file can be created beside it");
}

/// Creates table `table` of the attached source in the copy (its own CREATE statement: the same
/// columns and declared types) and copies the rows that `where` selects.
void copyTable(SqliteConnection& db, const std::string& table, const std::string& where) {
  SqliteStatement s = db.prepare(
      "SELECT sql FROM src.sqlite_master WHERE type = 'table' AND "
      "name = ?");
  s.bind(1, table);
  if (!s.step()) throw Error("SQLite (" + db.path() + "): the source has no table " + table);
  const std::string create = s.columnText(0);
  s.reset();
  db.exec(create);
  db.exec("INSERT INTO main." + table + " SELECT * FROM src." + table + " WHERE " + where);
}

void copyViews(SqliteConnection& db) {
  std::vector<std::string> views;
  SqliteStatement s = db.prepare("SELECT sql FROM src.sqlite_master WHERE type = 'view'");
  while (s.step()) views.push_back(s.columnText(0));
  s.reset();
  for (const std::string& v : views) db.exec(v);
}

void writeCopy(const std::string& database, const std::vector<ExperimentRecord>& experiments,
               const fs::path& tmp) {
  SqliteConnection db(tmp.string(), SqliteConnection::Mode::kReadWrite);
  db.prepare("ATTACH DATABASE ? AS src").bind(1, database).run();
  SqliteTransaction transaction(db);
  db.exec("CREATE TEMP TABLE chosen (id INTEGER PRIMARY KEY)");
  SqliteStatement add = db.prepare("INSERT INTO temp.chosen VALUES (?)");
  for (const ExperimentRecord& e : experiments) add.bind(1, e.id).run();
  db.exec(kExperiments);
  db.exec(std::string("INSERT INTO main.experiments (") + kColumns + ") SELECT " + kColumns +
          " FROM src.experiments WHERE id IN (SELECT id FROM temp.chosen)");
  // Parents before children: the connection enforces the foreign keys.
  copyTable(db, "plannerConfigs",
            "id IN (SELECT plannerid FROM src.runs WHERE experimentid IN "
            "(SELECT id FROM temp.chosen))");
  copyTable(db, "runs", "experimentid IN (SELECT id FROM temp.chosen)");
  copyTable(db, "progress", "runid IN (SELECT id FROM main.runs)");
  copyTable(db, "enums", "1");
  copyViews(db);
  transaction.commit();
  db.exec("DETACH DATABASE src");
}

}  // namespace

const char* plannerArenaExperimentColumns() { return kColumns; }

std::size_t exportPlannerArena(const std::string& database, const std::string& filter,
                               const std::string& out) {
  const fs::path target(out);
  std::error_code ec;
  if (fs::symlink_status(target, ec).type() != fs::file_type::not_found) {
    throw Error("'" + out + "' exists: --planner-arena writes a new file (name another one)");
  }
  std::vector<ExperimentRecord> experiments;
  {
    BenchmarkDatabase source(database, BenchmarkDatabase::ReadOnly{});
    experiments = source.experiments(filter);
  }
  if (experiments.empty()) {
    throw Error("no experiment" + (filter.empty() ? std::string() : " named '" + filter + "'") +
                " in '" + database + "'");
  }
  const fs::path tmp = createTemporary(target);
  try {
    writeCopy(database, experiments, tmp);
    if (fs::symlink_status(target, ec).type() != fs::file_type::not_found) {
      throw Error("'" + out + "' appeared while the copy was written; it is left as it is");
    }
    fs::rename(tmp, target);
  } catch (...) {
    fs::remove(tmp, ec);
    throw;
  }
  return experiments.size();
}

}  // namespace lesplan::bench
