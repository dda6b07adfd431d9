#include "bench_lib/benchmark_database.h"

#include <cctype>
#include <cmath>

namespace lesplan::bench {
namespace {

// The tables exactly as ompl_benchmark_statistics (OMPL 1.5.2) creates them, with this project's
// columns appended (as the script's ALTER TABLE ADD would) in one statement each.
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
CREATE INDEX IF NOT EXISTS runsExperimentPlannerTrial ON runs(experimentid, plannerid, trial);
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

BenchmarkDatabase::BenchmarkDatabase(const std::string& path, bool create) : db_(path, create) {
  if (create) createSchema();
  for (const auto& [name, type] : db_.columns("runs")) runColumns_.insert(name);
  if (runColumns_.empty())
    throw Error("'" + path + "' is not a benchmark database (no runs table)");
}

void BenchmarkDatabase::createSchema() {
  db_.exec(kSchema);
  const auto& enums = statusEnumDescriptions();
  SqliteStatement s = db_.prepare("INSERT OR IGNORE INTO enums VALUES ('status', ?, ?)");
  for (std::size_t i = 0; i < enums.size(); ++i) {
    s.bind(1, static_cast<std::int64_t>(i)).bind(2, enums[i]).run();
  }
}

std::int64_t BenchmarkDatabase::findOrCreateExperiment(const ExperimentRecord& r) {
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
    return id;
  }
  SqliteStatement insert = db_.prepare(
      "INSERT INTO experiments (name, totaltime, timelimit, memorylimit, runcount, version, "
      "hostname, cpuinfo, date, seed, setup, bench_name, environment, config_hash, config, "
      "progress_period, dimension) VALUES (?, 0, ?, 0, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  insert.bind(1, r.name).bind(2, r.timeLimit).bind(3, r.runCount).bind(4, r.version);
  insert.bind(5, r.hostname).bind(6, r.cpuinfo).bind(7, r.date).bind(8, r.seed).bind(9, r.setup);
  insert.bind(10, r.benchName).bind(11, r.environment).bind(12, r.configHash).bind(13, r.config);
  insert.bind(14, r.period).bind(15, r.dimension).run();
  return db_.lastInsertId();
}

std::int64_t BenchmarkDatabase::findOrCreatePlanner(const std::string& name,
                                                    const std::string& settings) {
  SqliteStatement find =
      db_.prepare("SELECT id FROM plannerConfigs WHERE name = ? AND settings = ?");
  find.bind(1, name).bind(2, settings);
  if (find.step()) return find.columnInt(0);
  db_.prepare("INSERT INTO plannerConfigs (name, settings) VALUES (?, ?)")
      .bind(1, name)
      .bind(2, settings)
      .run();
  return db_.lastInsertId();
}

std::set<int> BenchmarkDatabase::completedTrials(std::int64_t experimentId,
                                                 std::int64_t plannerId) {
  SqliteStatement s =
      db_.prepare("SELECT trial FROM runs WHERE experimentid = ? AND plannerid = ?");
  s.bind(1, experimentId).bind(2, plannerId);
  std::set<int> out;
  while (s.step()) out.insert(static_cast<int>(s.columnInt(0)));
  return out;
}

void BenchmarkDatabase::ensureCounterColumns(const CounterList& counters) {
  for (const auto& [name, value] : counters) {
    const std::string column = counterColumn(name);
    if (runColumns_.insert(column).second) db_.exec("ALTER TABLE runs ADD " + column + " INTEGER");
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

}  // namespace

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

void BenchmarkDatabase::insertRun(std::int64_t experimentId, std::int64_t plannerId,
                                  const TrialResult& r) {
  SqliteTransaction transaction(db_);
  ensureCounterColumns(r.counters);
  const auto reals = refinementColumns(r);
  for (const auto& [column, value] : reals) {
    if (runColumns_.insert(column).second) db_.exec("ALTER TABLE runs ADD " + column + " REAL");
  }
  std::string columns =
      "experimentid, plannerid, approximate_solution, best_cost, collision_checks, edges, error, "
      "first_solution_cost, first_solution_iteration, first_solution_time, graph_motions, "
      "graph_states, iterations, memory, motion_checks, path_cost, planning_time, rewirings, "
      "seed, solution_length, solution_segments, solved, state_checks, status, time, trial, "
      "wall_time";
  std::string values =
      "?, ?, 0, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, NULL, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?";
  for (const auto& [name, value] : r.counters) {
    columns += ", " + counterColumn(name);
    values += ", ?";
  }
  for (const auto& [column, value] : reals) {
    columns += ", " + column;
    values += ", ?";
  }
  SqliteStatement s = db_.prepare("INSERT INTO runs (" + columns + ") VALUES (" + values + ")");
  std::vector<SqlValue> v = runValues(experimentId, plannerId, r);
  for (const auto& [name, value] : r.counters) v.emplace_back(value);
  for (const auto& [column, value] : reals) v.emplace_back(value);
  for (std::size_t i = 0; i < v.size(); ++i) s.bind(static_cast<int>(i) + 1, v[i]);
  s.run();
  insertProgress(db_, db_.lastInsertId(), r);
  transaction.commit();
}

void BenchmarkDatabase::addTotalTime(std::int64_t experimentId, double seconds) {
  db_.prepare("UPDATE experiments SET totaltime = totaltime + ? WHERE id = ?")
      .bind(1, seconds)
      .bind(2, experimentId)
      .run();
}

std::vector<ExperimentRecord> BenchmarkDatabase::experiments(const std::string& filter) {
  SqliteStatement s = db_.prepare(
      "SELECT id, name, bench_name, environment, config_hash, config, totaltime, timelimit, "
      "runcount, version, hostname, cpuinfo, date, seed, setup, progress_period, dimension "
      "FROM experiments WHERE ?1 = '' OR name = ?1 OR bench_name = ?1 OR environment = ?1 "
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

}  // namespace lesplan::bench
