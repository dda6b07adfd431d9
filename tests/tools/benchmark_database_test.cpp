#include "bench_lib/benchmark_database.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

#include "bench_test_util.h"

namespace lesplan::bench {
namespace {

using testing::TempDir;

std::map<std::string, std::string> columnsOf(SqliteConnection& db, const std::string& table) {
  std::map<std::string, std::string> out;
  for (const auto& [name, type] : db.columns(table)) out[name] = type;
  return out;
}

// The columns ompl_benchmark_statistics (OMPL 1.5.2) creates, and those its log's standard run
// properties add (spaces as underscores, the type word as the column type).
TEST(BenchmarkDatabase, HasOmplsTablesAndColumns) {
  TempDir dir("schema");
  BenchmarkDatabase db((dir / "b.db").string(), true);
  SqliteConnection& c = db.connection();
  const std::map<std::string, std::map<std::string, std::string>> expected{
      {"experiments",
       {{"id", "INTEGER"},
        {"name", "VARCHAR(512)"},
        {"totaltime", "REAL"},
        {"timelimit", "REAL"},
        {"memorylimit", "REAL"},
        {"runcount", "INTEGER"},
        {"version", "VARCHAR(128)"},
        {"hostname", "VARCHAR(1024)"},
        {"cpuinfo", "TEXT"},
        {"date", "DATETIME"},
        {"seed", "VARCHAR(24)"},
        {"setup", "TEXT"}}},
      {"plannerConfigs", {{"id", "INTEGER"}, {"name", "VARCHAR(512)"}, {"settings", "TEXT"}}},
      {"enums", {{"name", "VARCHAR(512)"}, {"value", "INTEGER"}, {"description", "TEXT"}}},
      {"runs",
       {{"id", "INTEGER"},
        {"experimentid", "INTEGER"},
        {"plannerid", "INTEGER"},
        {"time", "REAL"},
        {"memory", "REAL"},
        {"status", "ENUM"},
        {"solved", "BOOLEAN"},
        {"approximate_solution", "BOOLEAN"},
        {"solution_length", "REAL"},
        {"solution_segments", "INTEGER"},
        {"graph_states", "INTEGER"},
        {"graph_motions", "INTEGER"},
        {"best_cost", "REAL"},
        {"iterations", "INTEGER"}}},
      {"progress",
       {{"runid", "INTEGER"}, {"time", "REAL"}, {"best_cost", "REAL"}, {"iterations", "INTEGER"}}},
  };
  for (const auto& [table, columns] : expected) {
    const auto actual = columnsOf(c, table);
    for (const auto& [name, type] : columns) {
      ASSERT_TRUE(actual.count(name)) << table << "." << name;
      EXPECT_EQ(actual.at(name), type) << table << "." << name;
    }
  }
  // OMPL's column order comes first in the tables the script creates.
  const auto exp = c.columns("experiments");
  EXPECT_EQ(exp[0].first, "id");
  EXPECT_EQ(exp[11].first, "setup");
  const auto runs = c.columns("runs");
  EXPECT_EQ(runs[1].first, "experimentid");
  EXPECT_EQ(runs[2].first, "plannerid");
  // This project's columns.
  for (const char* own : {"trial", "seed", "first_solution_time", "first_solution_cost",
                          "rewirings", "planning_time"}) {
    EXPECT_TRUE(columnsOf(c, "runs").count(own)) << own;
  }
  for (const char* own : {"rewirings", "vertices", "collision_checks"}) {
    EXPECT_TRUE(columnsOf(c, "progress").count(own)) << own;
  }
  for (const char* own : {"config_hash", "bench_name", "environment", "progress_period"}) {
    EXPECT_TRUE(columnsOf(c, "experiments").count(own)) << own;
  }
  SqliteStatement e =
      c.prepare("SELECT value, description FROM enums WHERE name = 'status' ORDER BY value");
  std::vector<std::string> statuses;
  while (e.step()) statuses.push_back(e.columnText(1));
  ASSERT_EQ(statuses.size(), 9u);
  EXPECT_EQ(statuses[4], "Timeout");
  EXPECT_EQ(statuses[6], "Exact solution");
  SqliteStatement v = c.prepare("SELECT name FROM sqlite_master WHERE type = 'view' ORDER BY name");
  std::set<std::string> views;
  while (v.step()) views.insert(v.columnText(0));
  EXPECT_TRUE(views.count("bestPlannerConfigs"));
  EXPECT_TRUE(views.count("bestPlannerConfigsPerExperiment"));
}

TEST(BenchmarkDatabase, StoresRunsProgressAndCountersAndFindsThemAgain) {
  TempDir dir("store");
  const std::string path = (dir / "b.db").string();
  ExperimentRecord rec;
  rec.name = "x/potential-2d";
  rec.configHash = "abc";
  rec.runCount = 2;
  std::int64_t experiment = 0;
  std::int64_t planner = 0;
  {
    BenchmarkDatabase db(path, true);
    experiment = db.findOrCreateExperiment(rec);
    planner = db.findOrCreatePlanner("p", plannerSettingsText({{"a", "1"}, {"b", "x"}}));
    TrialResult r;
    r.trial = 1;
    r.seed = 8;
    r.status = RunStatus::kExactSolution;
    r.stats.bestCost = 3.5;
    r.counters = {{"my counter", 4}};
    r.progress = {{0.05, kInfinity, 10, 0, 5, 4, 7, 3}, {0.1, 4.0, 20, 1, 9, 8, 11, 6}};
    db.insertRun(experiment, planner, r);
  }
  BenchmarkDatabase db(path, true);
  EXPECT_EQ(db.findOrCreateExperiment(rec), experiment);
  rec.configHash = "other";
  EXPECT_NE(db.findOrCreateExperiment(rec), experiment);
  EXPECT_EQ(db.findOrCreatePlanner("p", "a = 1\n;b = x\n;"), planner);
  EXPECT_EQ(db.completedTrials(experiment, planner), (std::set<int>{1}));
  SqliteStatement s =
      db.connection().prepare("SELECT my_counter, best_cost, status, solved FROM runs");
  ASSERT_TRUE(s.step());
  EXPECT_EQ(s.columnInt(0), 4);
  EXPECT_DOUBLE_EQ(s.columnDouble(1), 3.5);
  EXPECT_EQ(s.columnInt(2), 6);
  EXPECT_EQ(s.columnInt(3), 1);
  SqliteStatement p = db.connection().prepare(
      "SELECT time, best_cost IS NULL, collision_checks FROM progress ORDER BY time");
  ASSERT_TRUE(p.step());
  EXPECT_EQ(p.columnInt(1), 1);  // +inf is stored as NULL, as OMPL's script does
  EXPECT_EQ(p.columnInt(2), 10);
  EXPECT_EQ(parsePlannerSettings("a = 1\n;b = x y\n;"),
            (std::vector<std::pair<std::string, std::string>>{{"a", "1"}, {"b", "x y"}}));
}

}  // namespace
}  // namespace lesplan::bench
