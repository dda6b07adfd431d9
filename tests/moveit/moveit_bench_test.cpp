// A MotionBenchMaker-style problem set (sceneNNNN.yaml / requestNNNN.yaml pairs) as one
// environment entry of an experiment, through `lesplan bench` end to end: one experiment row per
// problem (with its files), the per-problem-set table and the per-problem CSV.
#include <gtest/gtest.h>

#include <filesystem>

#include "bench_lib/benchmark_database.h"
#include "bench_test_util.h"

namespace lesplan::bench {
namespace {

const std::string kData = LESPLAN_MOVEIT_DATA;

std::size_t problemsInSet() {
  std::size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(kData + "/problems")) {
    n += e.path().filename().string().rfind("scene", 0) == 0;
  }
  return n;
}

TEST(ProblemSet, RunsThroughBenchWithItsOwnTable) {
  const std::size_t n = problemsInSet();
  ASSERT_GE(n, 20u);
  testing::TempDir dir("problem-set");
  testing::writeFile(dir / "set.yaml",
                     "name: bookcases\ntime: 1.0\ntrials: 1\nseed: 1\n"
                     "environments:\n  - {name: bookcase, problem_set: " +
                         kData + "/problems, moveit: " + kData +
                         "/panda.yaml}\n"
                         "pipelines:\n  - {name: informed, sampler: informed}\n");
  const std::string db = (dir / "set.db").string();
  const std::string log = (dir / "log.txt").string();
  ASSERT_EQ(testing::run({LESPLAN_CLI_PATH, "bench", (dir / "set.yaml").string(), "--db", db, "-j",
                          "2", "--environment", "bookcase"},
                         log),
            0)
      << testing::readFile(log);
  ASSERT_EQ(testing::run({LESPLAN_CLI_PATH, "report", db, "-o", (dir / "out").string()}, log), 0)
      << testing::readFile(log);
  BenchmarkDatabase d(db, false);
  EXPECT_EQ(testing::count(d.connection(), "SELECT COUNT(*) FROM experiments"),
            static_cast<std::int64_t>(n));
  EXPECT_EQ(testing::count(d.connection(), "SELECT COUNT(*) FROM runs"),
            static_cast<std::int64_t>(n));
  EXPECT_EQ(testing::count(d.connection(),
                           "SELECT COUNT(*) FROM experiments WHERE config LIKE "
                           "'%problems/scene0001.yaml%' AND config LIKE '%request0001.yaml%'"),
            1);
  const std::string report = testing::readFile(dir / "out/report.md");
  EXPECT_NE(report.find("## Problem set bookcase"), std::string::npos) << report;
  EXPECT_NE(report.find("| informed | " + std::to_string(n) + " | " + std::to_string(n) + " |"),
            std::string::npos)
      << report;
  EXPECT_EQ(report.find("## bookcases/bookcase/0001"), std::string::npos) << report;
  const std::string problems = testing::readFile(dir / "out/problems.csv");
  EXPECT_EQ(static_cast<std::size_t>(std::count(problems.begin(), problems.end(), '\n')), n + 1);
}

// `bench -o` re-runs the best trial of each pipeline for the views; on a problem set it looked
// the problem up as a registered environment and exited 2 after the report. The problem is made
// again from its problem set's files, as the trials were.
TEST(ProblemSet, BenchOutWritesAViewOfEachProblem) {
  if (!std::filesystem::exists("/usr/share/javascript/three/three.min.js"))
    GTEST_SKIP() << "three.js (libjs-three) is not installed: bench -o skips the views";
  testing::TempDir dir("problem-set-views");
  testing::writeFile(dir / "set.yaml",
                     "name: bookcases\ntime: 2.0\niterations: 300\ntrials: 1\nseed: 1\n"
                     "environments:\n  - {name: bookcase, max_problems: 2, problem_set: " +
                         kData + "/problems, moveit: " + kData +
                         "/panda.yaml}\n"
                         "pipelines:\n  - {name: informed, sampler: informed}\n");
  const std::filesystem::path out = dir / "out";
  const std::string log = (dir / "log.txt").string();
  ASSERT_EQ(testing::run({LESPLAN_CLI_PATH, "bench", (dir / "set.yaml").string(), "--db",
                          (dir / "set.db").string(), "-o", out.string(), "--quiet"},
                         log),
            0)
      << testing::readFile(log);
  for (const char* problem : {"0001", "0002"}) {
    const std::string name = std::string("bookcases_bookcase_") + problem;
    EXPECT_TRUE(std::filesystem::is_regular_file(out / "views" / (name + ".html")))
        << name << "\n"
        << testing::readFile(log);
    EXPECT_TRUE(std::filesystem::is_regular_file(out / "views" / name / "informed/summary.json"))
        << name;
  }
}

// A problem the database holds but the experiment file no longer has (fewer max_problems) gets
// no view: its files are not taken from the database; a line counts it.
TEST(ProblemSet, BenchOutSkipsTheViewsOfProblemsNotInTheFile) {
  if (!std::filesystem::exists("/usr/share/javascript/three/three.min.js"))
    GTEST_SKIP() << "three.js (libjs-three) is not installed: bench -o skips the views";
  testing::TempDir dir("problem-set-views-skip");
  auto experiment = [&](int problems) {
    testing::writeFile(dir / "set.yaml",
                       "name: bookcases\ntime: 2.0\niterations: 300\ntrials: 1\nseed: 1\n"
                       "environments:\n  - {name: bookcase, max_problems: " +
                           std::to_string(problems) + ", problem_set: " + kData +
                           "/problems, moveit: " + kData +
                           "/panda.yaml}\n"
                           "pipelines:\n  - {name: informed, sampler: informed}\n");
    return (dir / "set.yaml").string();
  };
  const std::string db = (dir / "set.db").string();
  const std::string log = (dir / "log.txt").string();
  ASSERT_EQ(testing::run({LESPLAN_CLI_PATH, "bench", experiment(2), "--db", db, "--quiet"}, log), 0)
      << testing::readFile(log);
  const std::filesystem::path out = dir / "out";
  ASSERT_EQ(testing::run({LESPLAN_CLI_PATH, "bench", experiment(1), "--db", db, "-o", out.string(),
                          "--quiet"},
                         log),
            0)
      << testing::readFile(log);
  EXPECT_TRUE(std::filesystem::is_regular_file(out / "views/bookcases_bookcase_0001.html"));
  EXPECT_FALSE(std::filesystem::exists(out / "views/bookcases_bookcase_0002.html"));
  EXPECT_NE(testing::readFile(log).find("views: 1 problem(s) of problem sets not in the "
                                        "experiment file skipped"),
            std::string::npos)
      << testing::readFile(log);
}

TEST(ProblemSet, AMissingRequestIsAnError) {
  testing::TempDir dir("problem-set-bad");
  std::filesystem::create_directories(dir / "set");
  std::filesystem::copy_file(kData + "/problems/scene0001.yaml", dir / "set/scene0001.yaml");
  testing::writeFile(dir / "bad.yaml",
                     "name: bad\ntime: 1.0\nenvironments:\n  - {name: b, problem_set: set, "
                     "moveit: " +
                         kData +
                         "/panda.yaml}\npipelines:\n  - {name: informed, sampler: informed}\n");
  const std::string log = (dir / "log.txt").string();
  EXPECT_EQ(testing::run({LESPLAN_CLI_PATH, "bench", (dir / "bad.yaml").string(), "--db",
                          (dir / "bad.db").string()},
                         log),
            2);
  EXPECT_NE(testing::readFile(log).find("scene0001.yaml has no request0001.yaml"),
            std::string::npos)
      << testing::readFile(log);
}

}  // namespace
}  // namespace lesplan::bench
