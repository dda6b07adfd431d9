// `lesplan export --planner-arena`: the copy's tables as Planner Arena reads them. Planner Arena
// (ompl/plannerarena, database.py; the R app OMPL shipped, scripts/plannerarena/server.R) takes the
// columns of `experiments` after the first twelve as problem parameters, those of `runs` after the
// third as benchmark attributes and those of `progress` after the second as progress attributes.
#include "bench_lib/planner_arena_export.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <vector>

#include "bench_lib/benchmark_database.h"
#include "bench_test_util.h"

namespace lesplan::bench {
namespace {

using testing::count;
using testing::TempDir;

std::vector<std::pair<std::string, std::string>> columns(const std::string& path,
                                                         const std::string& table) {
  SqliteConnection c(path, SqliteConnection::Mode::kReadOnly);
  return c.columns(table);
}

std::vector<std::string> namesFrom(const std::vector<std::pair<std::string, std::string>>& cols,
                                   std::size_t first) {
  std::vector<std::string> out;
  for (std::size_t i = first; i < cols.size(); ++i) out.push_back(cols[i].first);
  return out;
}

/// A database as `lesplan bench` writes it: two experiments, two planners, a module counter.
void makeDatabase(const std::string& path) {
  BenchmarkDatabase db(path, true);
  for (const char* env : {"potential-2d", "potential-6d"}) {
    ExperimentRecord e;
    e.name = std::string("x/") + env;
    e.benchName = "x";
    e.environment = env;
    e.config = "{}";
    e.configHash = std::string("hash-") + env;
    e.fileHash = "files";
    e.timeLimit = 1.0;
    e.runCount = 2;
    e.period = 0.05;
    e.dimension = env[10] - '0';
    const std::int64_t experiment = db.findOrCreateExperiment(e);
    for (const char* planner : {"les", "rrt*"}) {
      const std::int64_t p = db.findOrCreatePlanner(planner, "eta = 1\n;");
      for (int trial = 0; trial < 2; ++trial) {
        TrialResult r;
        r.trial = trial;
        r.status = RunStatus::kExactSolution;
        r.stats.bestCost = 2.0 + trial;
        r.stats.firstSolutionTime = 1e-4;
        r.counters = {{"alpha", 7}};
        r.progress = {{0.05, 3.0, 1, 2, 3, 4, 5, 6}, {0.1, 2.5, 1, 2, 3, 4, 5, 6}};
        ASSERT_TRUE(db.insertRun(experiment, p, r));
      }
    }
  }
}

TEST(PlannerArenaExport, ShowsOnlyTheDimensionAsAProblemParameter) {
  TempDir dir("arena");
  const std::string db = (dir / "b.db").string();
  makeDatabase(db);
  const std::string out = (dir / "arena.db").string();
  EXPECT_EQ(exportPlannerArena(db, "", out), 2u);

  EXPECT_EQ(namesFrom(columns(out, "experiments"), 12), std::vector<std::string>{"dimension"});
  EXPECT_EQ(namesFrom(columns(out, "experiments"), 0)[11], "setup");
  EXPECT_EQ(columns(out, "runs"), columns(db, "runs"));  // the same attributes and types
  EXPECT_EQ(columns(out, "progress"), columns(db, "progress"));
  EXPECT_EQ(columns(out, "plannerConfigs"), columns(db, "plannerConfigs"));
  SqliteConnection a(out, SqliteConnection::Mode::kReadOnly);
  SqliteConnection b(db, SqliteConnection::Mode::kReadOnly);
  for (const char* sql :
       {"SELECT COUNT(*) FROM runs", "SELECT COUNT(*) FROM progress", "SELECT SUM(alpha) FROM runs",
        "SELECT COUNT(*) FROM plannerConfigs", "SELECT COUNT(*) FROM enums",
        "SELECT SUM(dimension) FROM experiments",
        "SELECT COUNT(*) FROM runs JOIN experiments ON experiments.id = runs.experimentid "
        "JOIN plannerConfigs ON plannerConfigs.id = runs.plannerid",
        "SELECT COUNT(*) FROM bestPlannerConfigs"}) {
    EXPECT_EQ(count(a, sql), count(b, sql)) << sql;
  }
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM sqlite_master WHERE name = 'trialClaims'"), 0);
  // The source keeps its bookkeeping (report, merge and resume read it).
  EXPECT_EQ(count(b,
                  "SELECT COUNT(*) FROM experiments WHERE config_hash LIKE 'hash-%' AND "
                  "file_hash = 'files' AND bench_name = 'x'"),
            2);
}

TEST(PlannerArenaExport, TakesOneExperimentAndItsRunsOnly) {
  TempDir dir("arena-one");
  const std::string db = (dir / "b.db").string();
  makeDatabase(db);
  const std::string out = (dir / "arena.db").string();
  EXPECT_EQ(exportPlannerArena(db, "x/potential-6d", out), 1u);
  SqliteConnection a(out, SqliteConnection::Mode::kReadOnly);
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM experiments"), 1);
  EXPECT_EQ(count(a, "SELECT dimension FROM experiments"), 6);
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM runs"), 4);
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM progress"), 8);
  EXPECT_EQ(count(a,
                  "SELECT COUNT(*) FROM runs WHERE experimentid NOT IN "
                  "(SELECT id FROM experiments)"),
            0);
}

TEST(PlannerArenaExport, RefusesAnExistingFileAndUnknownExperiments) {
  TempDir dir("arena-refuse");
  const std::string db = (dir / "b.db").string();
  makeDatabase(db);
  const std::string out = (dir / "arena.db").string();
  testing::writeFile(out, "keep");
  EXPECT_THROW((void)exportPlannerArena(db, "", out), Error);
  EXPECT_EQ(testing::readFile(out), "keep");
  EXPECT_THROW((void)exportPlannerArena(db, "nothing", (dir / "new.db").string()), Error);
  EXPECT_FALSE(std::filesystem::exists(dir / "new.db"));
  for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    EXPECT_EQ(entry.path().string().find(".tmp."), std::string::npos) << entry.path();
  }
}

// A database of schema version 0 (before file_hash, invalid and retries) is read as it is.
TEST(PlannerArenaExport, ReadsVersion0Databases) {
  TempDir dir("arena-v0");
  const std::string db = (dir / "old.db").string();
  {
    SqliteConnection c(db, true);
    c.exec(testing::readFile(LESPLAN_SCHEMA_V0_FILE));
    c.exec(
        "INSERT INTO experiments (id, name, timelimit, runcount, environment, dimension) "
        "VALUES (1, 'x/potential-2d', 1.0, 1, 'potential-2d', 2);"
        "INSERT INTO plannerConfigs (id, name, settings) VALUES (1, 'p', '');"
        "INSERT INTO runs (id, experimentid, plannerid, trial, status, solved, best_cost) "
        "VALUES (1, 1, 1, 0, 6, 1, 5.0);"
        "INSERT INTO progress (runid, time, best_cost) VALUES (1, 0.05, 5);");
  }
  const std::string out = (dir / "arena.db").string();
  EXPECT_EQ(exportPlannerArena(db, "", out), 1u);
  EXPECT_EQ(namesFrom(columns(out, "experiments"), 12), std::vector<std::string>{"dimension"});
  SqliteConnection a(out, SqliteConnection::Mode::kReadOnly);
  EXPECT_EQ(count(a, "SELECT COUNT(*) FROM progress"), 1);
  SqliteConnection b(db, SqliteConnection::Mode::kReadOnly);
  EXPECT_EQ(count(b, "PRAGMA user_version"), 0);  // not migrated
}

}  // namespace
}  // namespace lesplan::bench
