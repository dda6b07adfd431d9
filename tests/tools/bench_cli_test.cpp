// `lesplan bench|export|report` end to end, through the built binary.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <map>
#include <thread>

#include "bench_lib/benchmark_database.h"
#include "bench_lib/experiment_config.h"
#include "bench_test_util.h"

namespace lesplan::bench {
namespace {

using testing::count;
using testing::TempDir;

const std::string kCli = LESPLAN_CLI_PATH;

constexpr const char* kTiny = R"(name: tiny
time: 0.2
trials: 2
seed: 5
goal_bias: 0.05
environments: [potential-2d]
pipelines:
  - {name: uniform, sampler: uniform, processing: rrt-sharp}
  - {name: informed, sampler: informed, processing: rrt-sharp}
)";

TEST(BenchCli, TinyExperimentEndToEnd) {
  TempDir dir("e2e");
  testing::writeFile(dir / "tiny.yaml", kTiny);
  const std::string db = (dir / "tiny.db").string();
  const std::string log = (dir / "log.txt").string();
  ASSERT_EQ(testing::runBench(kCli, dir / "tiny.yaml", db, log, {"-j", "2"}), 0)
      << testing::readFile(log);
  BenchmarkDatabase d(db, false);
  SqliteConnection& c = d.connection();
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM experiments"), 1);
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM plannerConfigs"), 2);
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM runs"), 4);
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM runs WHERE status = 6 AND solved = 1"), 4);
  // Paired seeds: trial i has seed 5 + i in every pipeline.
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM runs WHERE seed = 5 + trial"), 4);
  EXPECT_EQ(count(c, "SELECT COUNT(DISTINCT plannerid) FROM runs WHERE trial = 1"), 2);
  // Progress every 0.05 s of planning time: up to 3 crossings in 0.2 s plus the final sample. The
  // grid is sampled between iterations, so a planner descheduled across two grid points (a loaded
  // machine) records one sample for both: at least one crossing and the final sample.
  EXPECT_GE(count(c, "SELECT MIN(n) FROM (SELECT COUNT(*) AS n FROM progress GROUP BY runid)"), 2);
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM progress WHERE iterations IS NULL OR vertices IS NULL"),
            0);
  EXPECT_EQ(count(c,
                  "SELECT COUNT(*) FROM runs WHERE first_solution_time <= time AND "
                  "best_cost <= first_solution_cost AND solution_segments >= 1"),
            4);

  // Re-running the finished experiment runs nothing.
  ASSERT_EQ(testing::runBench(kCli, dir / "tiny.yaml", db, log), 0);
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM runs"), 4);

  // The report: Markdown and CSV with every pipeline and the pairwise test.
  ASSERT_EQ(testing::run({kCli, "report", db, "-o", (dir / "report").string(), "--quiet"}, log), 0)
      << testing::readFile(log);
  const std::string md = testing::readFile(dir / "report" / "report.md");
  EXPECT_NE(md.find("## tiny/potential-2d"), std::string::npos) << md;
  EXPECT_NE(md.find("| uniform | 2 | 100 % |"), std::string::npos) << md;
  EXPECT_NE(md.find("| informed | 2 | 100 % |"), std::string::npos) << md;
  EXPECT_NE(md.find("| uniform | informed | 2 | 2 |"), std::string::npos) << md;
  const std::string csv = testing::readFile(dir / "report" / "summary.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 2 * 4) << csv;
}

TEST(BenchCli, ARefiningPipelineStoresTheUnrefinedCostToo) {
  TempDir dir("refine");
  testing::writeFile(dir / "r.yaml", R"(name: r
time: 0.3
trials: 1
environments: [potential-2d]
pipelines:
  - {name: plain, sampler: informed}
  - {name: relax, sampler: informed, refinement: relax, refine_share: 0.5}
)");
  const std::string db = (dir / "r.db").string();
  const std::string log = (dir / "log.txt").string();
  ASSERT_EQ(testing::runBench(kCli, dir / "r.yaml", db, log), 0) << testing::readFile(log);
  BenchmarkDatabase d(db, false);
  SqliteConnection& c = d.connection();
  EXPECT_EQ(count(c,
                  "SELECT COUNT(*) FROM runs WHERE best_unrefined_cost IS NOT NULL AND "
                  "best_cost <= best_unrefined_cost AND refinement_calls > 0 AND "
                  "refinement_time > 0"),
            1);
  // The pipeline without refinement has NULL there.
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM runs WHERE best_unrefined_cost IS NULL"), 1);
}

TEST(PlanCli, SummaryCarriesBothCostsOnlyWithRefinement) {
  TempDir dir("plan");
  const std::string log = (dir / "log.txt").string();
  for (const char* refinement : {"none", "shortcut+relax"}) {
    const std::string out = (dir / refinement).string();
    const bool refined = std::string(refinement) != "none";
    std::vector<std::string> argv{
        kCli,   "plan",    "--env",        "potential-2d", "--time", "10", "--iterations",
        "1500", "--quiet", "--refinement", refinement,     "--out",  out};
    if (refined) {
      for (const char* a : {"--refinement-param", "relax.sweeps=20", "--refine-share", "0.5"})
        argv.emplace_back(a);
    }
    ASSERT_EQ(testing::run(argv, log), 0) << testing::readFile(log);
    const std::string summary = testing::readFile(dir / refinement / "summary.json");
    EXPECT_EQ(summary.find("\"best_unrefined_cost\"") != std::string::npos, refined) << summary;
    EXPECT_EQ(summary.find("\"refinement\"") != std::string::npos, refined) << summary;
    EXPECT_EQ(summary.find("refinement_calls") != std::string::npos, refined) << summary;
  }
}

TEST(BenchCli, ExportLoadsWithOmplBenchmarkStatistics) {
  if (!std::filesystem::exists(OMPL_BENCHMARK_STATISTICS)) {
    GTEST_SKIP() << OMPL_BENCHMARK_STATISTICS << " is not installed";
  }
  TempDir dir("export");
  testing::writeFile(dir / "tiny.yaml", kTiny);
  const std::string db = (dir / "tiny.db").string();
  const std::string log = (dir / "log.txt").string();
  ASSERT_EQ(testing::runBench(kCli, dir / "tiny.yaml", db, log, {"--quiet"}), 0)
      << testing::readFile(log);
  ASSERT_EQ(testing::run({kCli, "export", db, "-o", (dir / "logs").string()}, log), 0)
      << testing::readFile(log);
  const std::string logFile = (dir / "logs" / "tiny_potential-2d.log").string();
  ASSERT_TRUE(std::filesystem::exists(logFile)) << testing::readFile(log);
  const std::string out = (dir / "out.db").string();
  ASSERT_EQ(testing::run({"/usr/bin/python3", OMPL_BENCHMARK_STATISTICS, logFile, "-d", out}, log),
            0)
      << testing::readFile(log);

  // The script's database holds the same runs, progress and planner settings as ours.
  BenchmarkDatabase ours(db, false);
  SqliteConnection theirs(out, false);
  EXPECT_EQ(count(theirs, "SELECT COUNT(*) FROM runs"), 4);
  EXPECT_EQ(count(theirs, "SELECT COUNT(*) FROM progress"),
            count(ours.connection(), "SELECT COUNT(*) FROM progress"));
  EXPECT_EQ(count(theirs, "SELECT COUNT(*) FROM runs WHERE status = 6 AND solved = 1"), 4);
  EXPECT_EQ(count(theirs, "SELECT runcount FROM experiments"), 2);
  for (const char* col : {"best_cost", "iterations", "rewirings", "time", "seed", "trial"}) {
    const std::string sql = std::string("SELECT SUM(") + col + ") FROM runs";
    SqliteStatement a = ours.connection().prepare(sql);
    SqliteStatement b = theirs.prepare(sql);
    ASSERT_TRUE(a.step() && b.step());
    EXPECT_NEAR(a.columnDouble(0), b.columnDouble(0), 1e-9) << col;
  }
  SqliteStatement a =
      ours.connection().prepare("SELECT name, settings FROM plannerConfigs ORDER BY id");
  SqliteStatement b = theirs.prepare("SELECT name, settings FROM plannerConfigs ORDER BY id");
  while (a.step()) {
    ASSERT_TRUE(b.step());
    EXPECT_EQ(a.columnText(0), b.columnText(0));
    EXPECT_EQ(a.columnText(1), b.columnText(1));
  }
  // Every column the script created exists in our tables, with the same type.
  for (const char* table : {"experiments", "plannerConfigs", "enums", "runs", "progress"}) {
    std::map<std::string, std::string> mine;
    for (const auto& [n, t] : ours.connection().columns(table)) mine[n] = t;
    for (const auto& [n, t] : theirs.columns(table)) {
      ASSERT_TRUE(mine.count(n)) << table << "." << n;
      EXPECT_EQ(mine[n], t) << table << "." << n;
    }
  }
  // Planner Arena's problem parameters (the experiments columns after OMPL's twelve): the
  // dimension only, in the script's database and in `export --planner-arena`'s copy.
  const auto parameters = [](SqliteConnection& c) {
    std::vector<std::string> names;
    for (const auto& [n, t] : c.columns("experiments")) names.push_back(n);
    return std::vector<std::string>(names.begin() + std::min<std::size_t>(12, names.size()),
                                    names.end());
  };
  EXPECT_EQ(parameters(theirs), std::vector<std::string>{"dimension"});
  const std::string arena = (dir / "arena.db").string();
  ASSERT_EQ(testing::run({kCli, "export", db, "--planner-arena", arena}, log), 0)
      << testing::readFile(log);
  SqliteConnection copy(arena, false);
  EXPECT_EQ(parameters(copy), std::vector<std::string>{"dimension"});
  EXPECT_EQ(count(copy, "SELECT COUNT(*) FROM runs"), 4);
  EXPECT_EQ(testing::run({kCli, "export", db, "--planner-arena", arena}, log), 2)
      << "an existing file is refused";
  EXPECT_EQ(testing::run({kCli, "export", db}, log), 2) << "nothing to write";
}

TEST(BenchCli, ResumesAfterKill) {
  TempDir dir("resume");
  testing::writeFile(dir / "r.yaml", R"(name: resume
time: 0.25
trials: 10
seed: 1
environments: [potential-2d]
pipelines:
  - {name: uniform, sampler: uniform}
)");
  const std::string db = (dir / "r.db").string();
  const std::string log = (dir / "log.txt").string();
  const std::vector<std::string> cmd{kCli, "bench", (dir / "r.yaml").string(), "--db", db,
                                     "-j", "1"};
  const pid_t pid = testing::spawn(cmd, log);
  ASSERT_GT(pid, 0);
  // Wait until at least 3 trials are committed, then kill -9 mid-way.
  std::int64_t committed = 0;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (committed < 3 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (!std::filesystem::exists(db)) continue;
    try {
      SqliteConnection c(db, false);
      committed = count(c, "SELECT COUNT(*) FROM runs");
    } catch (const Error&) {
    }
  }
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status)) << "the run finished before it was killed";
  std::map<int, std::pair<std::int64_t, double>> before;  // trial -> (run id, wall time)
  {
    SqliteConnection c(db, false);
    SqliteStatement s = c.prepare("SELECT trial, id, wall_time FROM runs");
    while (s.step()) before[static_cast<int>(s.columnInt(0))] = {s.columnInt(1), s.columnDouble(2)};
  }
  ASSERT_GE(before.size(), 3u);
  ASSERT_LT(before.size(), 10u);

  ASSERT_EQ(testing::run(cmd, log), 0) << testing::readFile(log);
  SqliteConnection c(db, false);
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM runs"), 10);
  EXPECT_EQ(count(c, "SELECT COUNT(DISTINCT trial) FROM runs"), 10);
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM experiments"), 1);
  // The trials committed before the kill were kept as they were, not run again.
  for (const auto& [trial, row] : before) {
    SqliteStatement s = c.prepare("SELECT id, wall_time FROM runs WHERE trial = ?");
    s.bind(1, std::int64_t{trial});
    ASSERT_TRUE(s.step());
    EXPECT_EQ(s.columnInt(0), row.first) << "trial " << trial;
    EXPECT_DOUBLE_EQ(s.columnDouble(1), row.second) << "trial " << trial;
  }
  EXPECT_NE(testing::readFile(log).find(std::to_string(before.size()) + " already in the database"),
            std::string::npos)
      << testing::readFile(log);
  // No progress rows of half-written runs.
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM progress WHERE runid NOT IN (SELECT id FROM runs)"), 0);
}

constexpr const char* kBoxes = R"(type: point
bounds: {lower: [-5, -5], upper: [5, 5]}
obstacles:
  - {type: box, lower: [-2.0, 1.0], upper: [1.0, 1.5]}
resolution: 0.01
start: [0, 0]
goal: [0, 4]
eta: 0.5
collision: cgal
)";

// The experiment's identity covers the contents of the files its environment reads: after the
// environment file changes, resuming is refused with one line naming the file (status 2) and
// nothing is run or stored; with the file restored, it resumes (nothing to run). A row stored
// before contents were part of the identity (its config without "files") is resumed, not run
// again, and takes the new identity.
TEST(BenchCli, ResumeRefusesAChangedEnvironmentFile) {
  TempDir dir("changed-file");
  testing::writeFile(dir / "boxes.yaml", kBoxes);
  testing::writeFile(dir / "e.yaml",
                     "name: changed\ntime: 0.05\ntrials: 2\nseed: 1\n"
                     "environments:\n  - {name: scene-file, params: {path: " +
                         (dir / "boxes.yaml").string() +
                         "}}\npipelines:\n  - {name: uniform, sampler: uniform}\n");
  const std::string db = (dir / "e.db").string();
  const std::string log = (dir / "log.txt").string();
  ASSERT_EQ(testing::runBench(kCli, dir / "e.yaml", db, log, {"--quiet"}), 0)
      << testing::readFile(log);
  std::string config, hash;
  {
    SqliteConnection c(db, false);
    SqliteStatement s = c.prepare("SELECT config, config_hash FROM experiments");
    ASSERT_TRUE(s.step());
    config = s.columnText(0);
    hash = s.columnText(1);
  }
  EXPECT_NE(config.find("\"files\":{\"boxes.yaml\":\""), std::string::npos) << config;

  std::string changed = kBoxes;
  changed.replace(changed.find("upper: [1.0, 1.5]"), 17, "upper: [1.0, 1.6]");
  testing::writeFile(dir / "boxes.yaml", changed);
  const std::string errLog = (dir / "err.txt").string();
  EXPECT_EQ(testing::runBench(kCli, dir / "e.yaml", db, errLog, {"--quiet"}), 2);
  const std::string err = testing::readFile(errLog);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("the contents of 'boxes.yaml' differ"), std::string::npos) << err;
  {
    SqliteConnection c(db, false);
    EXPECT_EQ(count(c, "SELECT COUNT(*) FROM experiments"), 1);
    EXPECT_EQ(count(c, "SELECT COUNT(*) FROM runs"), 2);
  }

  testing::writeFile(dir / "boxes.yaml", kBoxes);
  ASSERT_EQ(testing::runBench(kCli, dir / "e.yaml", db, log, {"--quiet", "--trials", "3"}), 0)
      << testing::readFile(log);
  {
    SqliteConnection c(db, false);
    EXPECT_EQ(count(c, "SELECT COUNT(*) FROM experiments"), 1);
    EXPECT_EQ(count(c, "SELECT COUNT(*) FROM runs"), 3);
    // As written before file contents were part of the identity.
    const std::string legacy = config.substr(0, config.find(",\"files\":")) +
                               config.substr(config.find("},", config.find("\"files\":")) + 1);
    c.prepare("UPDATE experiments SET config = ?, config_hash = ?")
        .bind(1, legacy)
        .bind(2, configHash(legacy))
        .run();
  }
  ASSERT_EQ(testing::runBench(kCli, dir / "e.yaml", db, log, {"--quiet", "--trials", "3"}), 0)
      << testing::readFile(log);
  SqliteConnection c(db, false);
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM experiments"), 1);
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM runs"), 3);
  SqliteStatement s = c.prepare("SELECT config, config_hash FROM experiments");
  ASSERT_TRUE(s.step());
  EXPECT_EQ(s.columnText(0), config);
  EXPECT_EQ(s.columnText(1), hash);
}

TEST(BenchCli, BadExperimentFileFailsBeforeRunning) {
  TempDir dir("bad");
  testing::writeFile(dir / "bad.yaml",
                     "name: bad\ntime: 0.1\nenvironments: [potential-2d]\npipelines:\n"
                     "  - {name: a, sampler: uniform}\n  - {name: b, sampler: no-such-sampler}\n");
  const std::string db = (dir / "bad.db").string();
  const std::string log = (dir / "log.txt").string();
  EXPECT_EQ(testing::runBench(kCli, dir / "bad.yaml", db, log), 2);
  const std::string out = testing::readFile(log);
  EXPECT_NE(out.find("bad.yaml:6: key 'pipelines[b].sampler': unknown sampler 'no-such-sampler'"),
            std::string::npos)
      << out;
  EXPECT_FALSE(std::filesystem::exists(db));
}

}  // namespace
}  // namespace lesplan::bench
