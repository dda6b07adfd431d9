#include "bench_lib/benchmark_database.h"

#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

namespace lesplan::bench {
namespace {

// The tables exactly as ompl_benchmark_statistics (OMPL 1.5.2) creates them, with this project's
// columns appended (as the script's ALTER TABLE ADD would) in one statement each: schema version
// 0. migrate() brings it to kSchemaVersion (a fresh database takes the same path as an old one).
constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS experiments
(id INTEGER PRIMARY KEY AUTOINCREMENT, name VARCHAR(512),
totaltime REAL, timelimit REAL, memorylimit REAL, runcount INTEGER,
version VARCHAR(128), hostname VARCHAR(1024), cpuinfo TEXT,
date DATETIME, seed VARCHAR(24), setup TEXT,
bench_name TEXT, environment TEXT, config_hash TEXT, config TEXT, progress_period REAL,
dimension INTEGER);
CREATE TABLE IF NOT EXISTS plannerConfigs
(id INTEGER PRIMARY KEY AUTOINCREMENT,
name VARCHAR(512) NOT NULL, settings TEXT);
CREATE UNIQUE INDEX IF NOT EXISTS plannerConfigsNameSettings ON plannerConfigs(name, settings);
CREATE TABLE IF NOT EXISTS enums
(name VARCHAR(512), value INTEGER, description TEXT,
PRIMARY KEY (name, value));
CREATE TABLE IF NOT EXISTS runs
(id INTEGER PRIMARY KEY AUTOINCREMENT, experimentid INTEGER, plannerid INTEGER,
approximate_solution BOOLEAN, best_cost REAL, collision_checks INTEGER, edges INTEGER,
error TEXT, first_solution_cost REAL, first_solution_iteration INTEGER,
first_solution_time REAL, graph_motions INTEGER, graph_states INTEGER, iterations INTEGER,
memory REAL, motion_checks INTEGER, path_cost REAL, planning_time REAL, rewirings INTEGER,
seed INTEGER, solution_length REAL, solution_segments INTEGER, solved BOOLEAN, state_checks INTEGER,
status ENUM, time REAL, trial INTEGER, wall_time REAL,
FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE,
FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE);
CREATE TABLE IF NOT EXISTS progress
(runid INTEGER, time REAL,
best_cost REAL, collision_checks INTEGER, edges INTEGER, iterations INTEGER,
motion_checks INTEGER, rewirings INTEGER, state_checks INTEGER, vertices INTEGER,
PRIMARY KEY (runid, time),
FOREIGN KEY (runid) REFERENCES runs(id) ON DELETE CASCADE);
CREATE VIEW IF NOT EXISTS bestPlannerConfigsPerExperiment AS
SELECT plannerid, experimentid, MIN(avg_solved) AS avg_solved, avg_total_time
FROM (SELECT plannerid, plannerName, experimentid, AVG(solved) AS avg_solved,
AVG(total_time) AS avg_total_time
FROM (SELECT plannerid, plannerConfigs.name AS plannerName, experimentid,
solved, time AS total_time
FROM plannerConfigs INNER JOIN experiments INNER JOIN runs
ON plannerConfigs.id=runs.plannerid AND experiments.id=runs.experimentid)
GROUP BY plannerid, experimentid) GROUP BY plannerName, experimentid ORDER BY avg_solved DESC,
avg_total_time ASC;
CREATE VIEW IF NOT EXISTS bestPlannerConfigs AS
SELECT plannerid, MIN(avg_solved) AS avg_solved, avg_total_time
FROM (SELECT plannerid, plannerName, AVG(solved) AS avg_solved,
AVG(total_time) AS avg_total_time
FROM (SELECT plannerid, plannerConfigs.name AS plannerName, experimentid,
solved, time AS total_time
FROM plannerConfigs INNER JOIN experiments INNER JOIN runs
ON plannerConfigs.id=runs.plannerid AND experiments.id=runs.experimentid)
GROUP BY plannerid) GROUP BY plannerName ORDER BY avg_solved DESC, avg_total_time ASC;
)sql";

std::int64_t i64(std::uint64_t v) { return static_cast<std::int64_t>(v); }

}  // namespace

std::string plannerSettingsText(const std::vector<std::pair<std::string, std::string>>& props) {
  std::string s;
  for (const auto& [k, v] : props) s += k + " = " + v + "\n;";
  return s;
}

std::vector<std::pair<std::string, std::string>> parsePlannerSettings(const std::string& settings) {
  std::vector<std::pair<std::string, std::string>> out;
  std::size_t begin = 0;
  while (begin < settings.size()) {
    std::size_t end = settings.find("\n;", begin);
    if (end == std::string::npos) end = settings.size();
    const std::string line = settings.substr(begin, end - begin);
    const std::size_t eq = line.find(" = ");
    if (eq != std::string::npos) out.emplace_back(line.substr(0, eq), line.substr(eq + 3));
    begin = end + 2;
  }
  return out;
}

std::string counterColumn(const std::string& counter) {
  std::string c = counter;
  for (char& ch : c) {
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  }
  if (c.empty() || std::isdigit(static_cast<unsigned char>(c[0]))) c = "counter_" + c;
  return c;
}

namespace {

/// Version 0 -> 1: the retry count of a run, one run per trial, and the claims of running trials.
constexpr const char* kClaimsTable = R"sql(
CREATE TABLE IF NOT EXISTS trialClaims
(experimentid INTEGER NOT NULL, plannerid INTEGER NOT NULL, trial INTEGER NOT NULL,
owner TEXT NOT NULL, host TEXT NOT NULL, pid INTEGER NOT NULL, started INTEGER NOT NULL,
heartbeat REAL NOT NULL,
PRIMARY KEY (experimentid, plannerid, trial),
FOREIGN KEY (experimentid) REFERENCES experiments(id) ON DELETE CASCADE,
FOREIGN KEY (plannerid) REFERENCES plannerConfigs(id) ON DELETE CASCADE);
CREATE INDEX IF NOT EXISTS trialClaimsOwner ON trialClaims(owner);
)sql";

/// Runs that are not the one kept of their trial: the first that is not a crash, else the first.
constexpr const char* kDuplicateRuns =
    "SELECT id FROM runs AS r WHERE id != (SELECT k.id FROM runs AS k WHERE "
    "k.experimentid IS r.experimentid AND k.plannerid IS r.plannerid AND k.trial IS r.trial "
    "ORDER BY k.status = 7, k.id LIMIT 1)";

bool hasColumn(SqliteConnection& db, const std::string& table, const std::string& column) {
  for (const auto& [name, type] : db.columns(table)) {
    if (name == column) return true;
  }
  return false;
}

std::int64_t schemaVersion(SqliteConnection& db) {
  SqliteStatement s = db.prepare("PRAGMA user_version");
  return s.step() ? s.columnInt(0) : 0;
}

Error notBenchmarkDatabase(const std::string& path) {
  return Error("'" + path + "' is not a benchmark database (no runs table)");
}

}  // namespace

BenchmarkDatabase::BenchmarkDatabase(const std::string& path, bool create,
                                     const std::string& copyOf)
    : db_(path, create),
      label_(copyOf.empty() ? "'" + path + "'" : "'" + copyOf + "' (the copy a dry run plans on)") {
  if (!copyOf.empty()) db_.copyFrom(copyOf);
  checkVersion(path, create);
  const std::int64_t version = schemaVersion(db_);
  if (create && db_.readOnly()) {
    throw Error("cannot write to database '" + path + "' (read-only file or directory)");
  }
  if (db_.readOnly() || (!create && version == kSchemaVersion)) return;
  SqliteTransaction transaction(db_);
  if (create) createSchema();
  if (schemaVersion(db_) < kSchemaVersion) migrate();
  transaction.commit();
  if (db_.columns("runs").empty()) throw notBenchmarkDatabase(path);
  // Every command opens the database here: none changes stored runs without saying so.
  for (const std::string& w : warnings_) std::fprintf(stderr, "lesplan: warning: %s\n", w.c_str());
}

BenchmarkDatabase::BenchmarkDatabase(const std::string& path, ReadOnly)
    : db_(path, SqliteConnection::Mode::kReadOnly), label_("'" + path + "'") {
  checkVersion(path, false);
}

/// Throws Error unless the opened file is a benchmark database (`create`: or empty) of a schema
/// version this code reads.
void BenchmarkDatabase::checkVersion(const std::string& path, bool create) {
  if (!create && db_.columns("runs").empty()) throw notBenchmarkDatabase(path);
  const std::int64_t version = schemaVersion(db_);
  if (version > kSchemaVersion) {
    throw Error("'" + path + "' has schema version " + std::to_string(version) +
                "; this lesplan reads version " + std::to_string(kSchemaVersion) +
                " and older (a newer lesplan made it)");
  }
}

void BenchmarkDatabase::createSchema() {
  db_.exec(kSchema);
  const auto& enums = statusEnumDescriptions();
  SqliteStatement s = db_.prepare("INSERT OR IGNORE INTO enums VALUES ('status', ?, ?)");
  for (std::size_t i = 0; i < enums.size(); ++i) {
    s.bind(1, static_cast<std::int64_t>(i)).bind(2, enums[i]).run();
  }
}

void BenchmarkDatabase::migrate() {
  if (!hasColumn(db_, "runs", "retries"))
    db_.exec("ALTER TABLE runs ADD retries INTEGER DEFAULT 0");
  std::int64_t duplicates = 0;
  {
    SqliteStatement n = db_.prepare(std::string("SELECT COUNT(*) FROM (") + kDuplicateRuns + ")");
    if (n.step()) duplicates = n.columnInt(0);
  }  // finalized: DROP INDEX below needs no statement in progress
  if (duplicates > 0) {
    db_.exec(std::string("DELETE FROM runs WHERE id IN (") + kDuplicateRuns + ")");
    warnings_.push_back(label_ + ": removed " + std::to_string(duplicates) +
                        " duplicate run(s) of trials stored more than once (kept the first "
                        "that is not a crash)");
  }
  db_.exec(
      "DROP INDEX IF EXISTS runsExperimentPlannerTrial;"
      "CREATE UNIQUE INDEX IF NOT EXISTS runsTrial ON runs(experimentid, plannerid, trial);");
  db_.exec(kClaimsTable);
  if (!hasColumn(db_, "experiments", "file_hash"))
    db_.exec("ALTER TABLE experiments ADD file_hash TEXT");
  if (!hasColumn(db_, "experiments", "invalid"))
    db_.exec("ALTER TABLE experiments ADD invalid TEXT");
  db_.exec("PRAGMA user_version = " + std::to_string(kSchemaVersion));
}

std::int64_t BenchmarkDatabase::findOrCreateExperiment(const ExperimentRecord& r) {
  SqliteTransaction transaction(db_);
  SqliteStatement find = db_.prepare(
      "SELECT id, runcount FROM experiments WHERE name = ? AND config_hash = ? ORDER BY id DESC");
  find.bind(1, r.name).bind(2, r.configHash);
  if (find.step()) {
    const std::int64_t id = find.columnInt(0);
    if (find.columnInt(1) < r.runCount) {
      db_.prepare("UPDATE experiments SET runcount = ? WHERE id = ?")
          .bind(1, r.runCount)
          .bind(2, id)
          .run();
    }
    if (!r.fileHash.empty()) {
      db_.prepare("UPDATE experiments SET file_hash = ? WHERE id = ?")
          .bind(1, r.fileHash)
          .bind(2, id)
          .run();
    }
    db_.prepare("UPDATE experiments SET invalid = ? WHERE id = ?")
        .bind(1, r.invalid.empty() ? SqlValue{} : SqlValue{r.invalid})
        .bind(2, id)
        .run();
    find.reset();
    transaction.commit();
    return id;
  }
  SqliteStatement insert = db_.prepare(
      "INSERT INTO experiments (name, totaltime, timelimit, memorylimit, runcount, version, "
      "hostname, cpuinfo, date, seed, setup, bench_name, environment, config_hash, config, "
      "progress_period, dimension, file_hash, invalid) "
      "VALUES (?, 0, ?, 0, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  insert.bind(1, r.name).bind(2, r.timeLimit).bind(3, r.runCount).bind(4, r.version);
  insert.bind(5, r.hostname).bind(6, r.cpuinfo).bind(7, r.date).bind(8, r.seed).bind(9, r.setup);
  insert.bind(10, r.benchName).bind(11, r.environment).bind(12, r.configHash).bind(13, r.config);
  insert.bind(14, r.period).bind(15, r.dimension);
  insert.bind(16, r.fileHash.empty() ? SqlValue{} : SqlValue{r.fileHash});
  insert.bind(17, r.invalid.empty() ? SqlValue{} : SqlValue{r.invalid}).run();
  const std::int64_t id = db_.lastInsertId();
  transaction.commit();
  return id;
}

void BenchmarkDatabase::updateExperimentIdentity(std::int64_t id, const std::string& config,
                                                 const std::string& configHash) {
  db_.prepare("UPDATE experiments SET config = ?, config_hash = ? WHERE id = ?")
      .bind(1, config)
      .bind(2, configHash)
      .bind(3, id)
      .run();
}

std::int64_t BenchmarkDatabase::findOrCreatePlanner(const std::string& name,
                                                    const std::string& settings) {
  SqliteTransaction transaction(db_);
  db_.prepare("INSERT OR IGNORE INTO plannerConfigs (name, settings) VALUES (?, ?)")
      .bind(1, name)
      .bind(2, settings)
      .run();
  SqliteStatement find =
      db_.prepare("SELECT id FROM plannerConfigs WHERE name = ? AND settings = ?");
  find.bind(1, name).bind(2, settings);
  if (!find.step()) throw Error("SQLite (" + db_.path() + "): planner configuration not stored");
  const std::int64_t id = find.columnInt(0);
  find.reset();
  transaction.commit();
  return id;
}

std::vector<StoredTrial> BenchmarkDatabase::storedTrials(std::int64_t experimentId,
                                                         std::int64_t plannerId) {
  SqliteStatement s = db_.prepare(
      "SELECT trial, status, retries, error FROM runs WHERE experimentid = ? AND plannerid = ? "
      "ORDER BY trial, id");
  s.bind(1, experimentId).bind(2, plannerId);
  std::vector<StoredTrial> out;
  while (s.step()) {
    out.push_back({static_cast<int>(s.columnInt(0)), static_cast<RunStatus>(s.columnInt(1)),
                   static_cast<int>(s.columnInt(2)), s.columnText(3)});
  }
  return out;
}

std::set<int> BenchmarkDatabase::completedTrials(std::int64_t experimentId,
                                                 std::int64_t plannerId) {
  std::set<int> out;
  for (const StoredTrial& t : storedTrials(experimentId, plannerId)) out.insert(t.trial);
  return out;
}

namespace {

/// The REAL columns of a refining pipeline's runs row (none without refinement, so that such
/// databases keep OMPL's columns only).
std::vector<std::pair<std::string, double>> refinementColumns(const TrialResult& r) {
  if (!r.refinement) return {};
  return {{"best_unrefined_cost", r.stats.bestUnrefinedCost},
          {"refinement_time", r.stats.refinement.seconds},
          {"refinement_improvement", r.stats.refinement.improvement}};
}

}  // namespace

/// Adds the runs columns of the result's module counters and refinement values that are missing,
/// as the schema is now (read inside the caller's write transaction, so that no other writer can
/// change it in between; ADD is then never repeated).
void BenchmarkDatabase::ensureRunColumns(const TrialResult& r) {
  std::set<std::string> have;
  for (const auto& [name, type] : db_.columns("runs")) have.insert(name);
  for (const auto& [name, value] : r.counters) {
    const std::string column = counterColumn(name);
    if (have.insert(column).second) db_.exec("ALTER TABLE runs ADD " + column + " INTEGER");
  }
  for (const auto& [column, value] : refinementColumns(r)) {
    if (have.insert(column).second) db_.exec("ALTER TABLE runs ADD " + column + " REAL");
  }
}

namespace {

void insertProgress(SqliteConnection& db, std::int64_t runId, const TrialResult& r) {
  SqliteStatement s = db.prepare(
      "INSERT OR IGNORE INTO progress (runid, time, best_cost, collision_checks, edges, "
      "iterations, motion_checks, rewirings, state_checks, vertices) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  for (const ProgressSample& p : r.progress) {
    s.bind(1, runId).bind(2, p.time).bind(3, p.bestCost);
    s.bind(4, i64(p.stateChecks + p.motionChecks)).bind(5, i64(p.edges));
    s.bind(6, r.iterationsKnown ? SqlValue{i64(p.iterations)} : SqlValue{});
    s.bind(7, i64(p.motionChecks));
    s.bind(8, r.rewiringsKnown ? SqlValue{i64(p.rewirings)} : SqlValue{});
    s.bind(9, i64(p.stateChecks)).bind(10, i64(p.vertices)).run();
  }
}

/// The values of a runs row in the column order of BenchmarkDatabase::insertRun (before the
/// module counters).
std::vector<SqlValue> runValues(std::int64_t experimentId, std::int64_t plannerId,
                                const TrialResult& r) {
  const PlannerStats& st = r.stats;
  const bool solved = r.status == RunStatus::kExactSolution;
  return {experimentId,
          plannerId,
          st.bestCost,
          i64(st.stateChecks + st.motionChecks),
          i64(st.edges),
          r.error.empty() ? SqlValue{} : SqlValue{r.error},
          st.firstSolutionCost,
          i64(st.firstSolutionIteration),
          st.firstSolutionTime,
          i64(st.edges),
          i64(st.vertices),
          r.iterationsKnown ? SqlValue{i64(st.iterations)} : SqlValue{},
          i64(st.motionChecks),
          r.pathCost,
          st.planningTime,
          r.rewiringsKnown ? SqlValue{i64(st.rewirings)} : SqlValue{},
          i64(r.seed),
          solved ? SqlValue{r.solutionLength} : SqlValue{},
          solved ? SqlValue{r.solutionSegments} : SqlValue{},
          std::int64_t{solved ? 1 : 0},
          i64(st.stateChecks),
          static_cast<std::int64_t>(r.status),
          st.planningTime,
          std::int64_t{r.trial},
          r.wallTime};
}

/// The run of `key` stored now, if any: (run id, its status and retries).
std::optional<std::pair<std::int64_t, StoredTrial>> storedRun(SqliteConnection& db,
                                                              const TrialKey& key) {
  SqliteStatement s = db.prepare(
      "SELECT id, status, retries FROM runs WHERE experimentid = ? AND plannerid = ? AND "
      "trial = ?");
  s.bind(1, key.experimentId).bind(2, key.plannerId).bind(3, std::int64_t{key.trial});
  if (!s.step()) return std::nullopt;
  StoredTrial t{key.trial, static_cast<RunStatus>(s.columnInt(1)), static_cast<int>(s.columnInt(2)),
                ""};
  return std::make_pair(s.columnInt(0), t);
}

void deleteClaims(SqliteConnection& db, const TrialKey& key) {
  db.prepare("DELETE FROM trialClaims WHERE experimentid = ? AND plannerid = ? AND trial = ?")
      .bind(1, key.experimentId)
      .bind(2, key.plannerId)
      .bind(3, std::int64_t{key.trial})
      .run();
}

/// Inserts the runs row of `r` (with `retries`); returns its id.
std::int64_t insertRunRow(SqliteConnection& db, const TrialKey& key, const TrialResult& r,
                          int retries) {
  std::string columns =
      "experimentid, plannerid, approximate_solution, best_cost, collision_checks, edges, error, "
      "first_solution_cost, first_solution_iteration, first_solution_time, graph_motions, "
      "graph_states, iterations, memory, motion_checks, path_cost, planning_time, rewirings, "
      "seed, solution_length, solution_segments, solved, state_checks, status, time, trial, "
      "wall_time, retries";
  std::string values =
      "?, ?, 0, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, NULL, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?";
  const auto reals = refinementColumns(r);
  for (const auto& [name, value] : r.counters) {
    columns += ", " + counterColumn(name);
    values += ", ?";
  }
  for (const auto& [column, value] : reals) {
    columns += ", " + column;
    values += ", ?";
  }
  SqliteStatement s = db.prepare("INSERT INTO runs (" + columns + ") VALUES (" + values + ")");
  std::vector<SqlValue> v = runValues(key.experimentId, key.plannerId, r);
  v.emplace_back(std::int64_t{retries});
  for (const auto& [name, value] : r.counters) v.emplace_back(value);
  for (const auto& [column, value] : reals) v.emplace_back(value);
  for (std::size_t i = 0; i < v.size(); ++i) s.bind(static_cast<int>(i) + 1, v[i]);
  s.run();
  return db.lastInsertId();
}

}  // namespace

bool BenchmarkDatabase::insertRun(std::int64_t experimentId, std::int64_t plannerId,
                                  const TrialResult& r, double totalTime) {
  const TrialKey key{experimentId, plannerId, r.trial};
  SqliteTransaction transaction(db_);
  const auto stored = storedRun(db_, key);
  deleteClaims(db_, key);
  if (stored && stored->second.status != RunStatus::kCrash) {
    transaction.commit();
    return false;
  }
  if (stored) db_.prepare("DELETE FROM runs WHERE id = ?").bind(1, stored->first).run();
  ensureRunColumns(r);
  const int retries = stored ? stored->second.retries + 1 : 0;
  insertProgress(db_, insertRunRow(db_, key, r, retries), r);
  db_.prepare("UPDATE experiments SET totaltime = totaltime + ? WHERE id = ?")
      .bind(1, totalTime)
      .bind(2, experimentId)
      .run();
  transaction.commit();
  return true;
}

std::vector<ExperimentRecord> BenchmarkDatabase::experiments(const std::string& filter) {
  // A read-only database of an older schema version is not migrated: it may lack file_hash and
  // invalid.
  const std::string fileHash = hasColumn(db_, "experiments", "file_hash") ? "file_hash" : "NULL";
  const std::string invalid = hasColumn(db_, "experiments", "invalid") ? "invalid" : "NULL";
  SqliteStatement s = db_.prepare(
      "SELECT id, name, bench_name, environment, config_hash, config, totaltime, timelimit, "
      "runcount, version, hostname, cpuinfo, date, seed, setup, progress_period, dimension, " +
      fileHash + ", " + invalid +
      " FROM experiments WHERE ?1 = '' OR name = ?1 OR bench_name = ?1 OR environment = ?1 "
      "ORDER BY id");
  s.bind(1, filter);
  std::vector<ExperimentRecord> out;
  while (s.step()) {
    ExperimentRecord r;
    r.id = s.columnInt(0);
    r.name = s.columnText(1);
    r.benchName = s.columnText(2);
    r.environment = s.columnText(3);
    r.configHash = s.columnText(4);
    r.config = s.columnText(5);
    r.totalTime = s.isNull(6) ? 0.0 : s.columnDouble(6);
    r.timeLimit = s.columnDouble(7);
    r.runCount = s.columnInt(8);
    r.version = s.columnText(9);
    r.hostname = s.columnText(10);
    r.cpuinfo = s.columnText(11);
    r.date = s.columnText(12);
    r.seed = s.columnText(13);
    r.setup = s.columnText(14);
    r.period = s.isNull(15) ? 0.05 : s.columnDouble(15);
    r.dimension = s.columnInt(16);
    r.fileHash = s.isNull(17) ? std::string() : s.columnText(17);
    r.invalid = s.isNull(18) ? std::string() : s.columnText(18);
    out.push_back(std::move(r));
  }
  return out;
}

std::vector<PlannerRecord> BenchmarkDatabase::planners(std::int64_t experimentId) {
  SqliteStatement s = db_.prepare(
      "SELECT id, name, settings FROM plannerConfigs WHERE id IN "
      "(SELECT DISTINCT plannerid FROM runs WHERE experimentid = ?) ORDER BY id");
  s.bind(1, experimentId);
  std::vector<PlannerRecord> out;
  while (s.step()) out.push_back({s.columnInt(0), s.columnText(1), s.columnText(2)});
  return out;
}

double unixNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

namespace {

/// State and start time (clock ticks after boot) of process `pid`, from /proc/PID/stat (Linux);
/// nothing without it.
std::optional<std::pair<char, std::int64_t>> processStat(std::int64_t pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(stat)), std::istreambuf_iterator<char>());
  const std::size_t paren = text.rfind(')');  // fields 3, 4, ... follow "PID (COMMAND) "
  if (paren == std::string::npos) return std::nullopt;
  std::istringstream fields(text.substr(paren + 1));
  char state = '?';
  std::string skip;
  fields >> state;
  for (int field = 4; field < 22; ++field) fields >> skip;
  std::int64_t started = 0;
  fields >> started;
  return std::make_pair(state, started);
}

/// Whether process `pid` of this host is the owner's process and runs: not gone, not a zombie
/// (dead, not reaped), and (when `started` is known) not another process that reuses the pid.
bool processAlive(std::int64_t pid, std::int64_t started) {
  if (pid <= 0 || (::kill(static_cast<pid_t>(pid), 0) != 0 && errno != EPERM)) return false;
  const auto stat = processStat(pid);
  if (!stat) return true;
  if (stat->first == 'Z' || stat->first == 'X') return false;
  return started == 0 || stat->second == started;
}

}  // namespace

ClaimOwner ClaimOwner::thisProcess() {
  char buf[256] = {0};
  ClaimOwner o;
  o.host = gethostname(buf, sizeof buf - 1) == 0 ? buf : "unknown";
  o.pid = static_cast<std::int64_t>(::getpid());
  const auto stat = processStat(o.pid);
  o.started = stat ? stat->second : 0;
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                      std::chrono::system_clock::now().time_since_epoch())
                      .count();
  o.token = o.host + ":" + std::to_string(o.pid) + ":" + std::to_string(ns);
  return o;
}

namespace {

/// A claim row as claimTrial() judges it.
struct ClaimRow {
  std::string owner, host;
  std::int64_t pid = 0, started = 0;
  double heartbeat = 0.0;
};

bool claimHolds(const ClaimRow& c, const ClaimOwner& claimer, const ClaimPolicy& policy,
                double now) {
  if (c.owner == claimer.token) return false;  // ours: renewed
  if (now - c.heartbeat > policy.staleSeconds) return false;
  return c.host != claimer.host || processAlive(c.pid, c.started);
}

}  // namespace

ClaimOutcome BenchmarkDatabase::claimTrial(const TrialKey& key, const ClaimOwner& owner,
                                           const ClaimPolicy& policy, double now) {
  SqliteTransaction transaction(db_);
  if (const auto stored = storedRun(db_, key)) {
    const StoredTrial& t = stored->second;
    if (t.status != RunStatus::kCrash || t.retries >= policy.maxRetries) {
      transaction.commit();
      return ClaimOutcome::kStored;
    }
  }
  SqliteStatement find = db_.prepare(
      "SELECT owner, host, pid, started, heartbeat FROM trialClaims WHERE experimentid = ? AND "
      "plannerid = ? AND trial = ?");
  find.bind(1, key.experimentId).bind(2, key.plannerId).bind(3, std::int64_t{key.trial});
  if (find.step()) {
    const ClaimRow row{find.columnText(0), find.columnText(1), find.columnInt(2), find.columnInt(3),
                       find.columnDouble(4)};
    if (claimHolds(row, owner, policy, now)) {
      find.reset();
      transaction.commit();
      return ClaimOutcome::kTaken;
    }
  }
  find.reset();
  db_.prepare("INSERT OR REPLACE INTO trialClaims VALUES (?, ?, ?, ?, ?, ?, ?, ?)")
      .bind(1, key.experimentId)
      .bind(2, key.plannerId)
      .bind(3, std::int64_t{key.trial})
      .bind(4, owner.token)
      .bind(5, owner.host)
      .bind(6, owner.pid)
      .bind(7, owner.started)
      .bind(8, now)
      .run();
  transaction.commit();
  return ClaimOutcome::kClaimed;
}

void BenchmarkDatabase::heartbeat(const ClaimOwner& owner, double now) {
  db_.prepare("UPDATE trialClaims SET heartbeat = ? WHERE owner = ?")
      .bind(1, now)
      .bind(2, owner.token)
      .run();
}

void BenchmarkDatabase::releaseClaims(const ClaimOwner& owner) {
  db_.prepare("DELETE FROM trialClaims WHERE owner = ?").bind(1, owner.token).run();
}

}  // namespace lesplan::bench
