// `lesplan bench` with OMPL pipelines, end to end through the built binary: OMPL
// trials land in the same database as lesplan's, on the same progress grid, and the report
// compares iteration rates against OMPL's RRT# from the same run.
#include <gtest/gtest.h>

#include "bench_lib/benchmark_database.h"
#include "bench_test_util.h"

namespace lesplan::bench {
namespace {

using testing::count;
using testing::TempDir;

const std::string kCli = LESPLAN_CLI_PATH;

constexpr const char* kMixed = R"(name: mixed
time: 0.3
trials: 2
seed: 3
environments: [potential-2d]
pipelines:
  - {name: informed, sampler: informed, processing: rrt-sharp}
  - name: ompl:RRTsharp
  - name: ompl:InformedRRTstar-r1
    planner: InformedRRTstar
    params: {range: 1.0}
  - name: ompl:BITstar
    params: {samples_per_batch: 50}
)";

TEST(OmplBench, OmplPipelinesRunBesideLesplanInOneDatabase) {
  TempDir dir("ompl_bench");
  testing::writeFile(dir / "mixed.yaml", kMixed);
  const std::string db = (dir / "mixed.db").string();
  const std::string log = (dir / "log.txt").string();
  ASSERT_EQ(testing::runBench(kCli, dir / "mixed.yaml", db, log, {"-j", "2"}), 0)
      << testing::readFile(log);
  BenchmarkDatabase d(db, false);
  SqliteConnection& c = d.connection();
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM plannerConfigs"), 4);
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM runs"), 8);
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM runs WHERE status = 6 AND solved = 1"), 8)
      << testing::readFile(log);
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM runs WHERE seed = 3 + trial"), 8);
  // OMPL's settings are the planner's own parameters, with the experiment's overrides.
  EXPECT_EQ(count(c,
                  "SELECT COUNT(*) FROM plannerConfigs WHERE name = 'ompl:InformedRRTstar-r1' "
                  "AND settings LIKE '%range = 1%'"),
            1);
  // Every OMPL run has its progress grid (sampled between iterations, so a descheduled planner
  // may merge grid points: at least one crossing and the final sample); OMPL reports no rewirings
  // (NULL, not 0).
  EXPECT_GE(count(c, "SELECT MIN(n) FROM (SELECT COUNT(*) AS n FROM progress GROUP BY runid)"), 2);
  EXPECT_EQ(count(c,
                  "SELECT COUNT(*) FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id "
                  "WHERE p.name LIKE 'ompl:%' AND r.rewirings IS NULL AND r.iterations > 0"),
            6);
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM progress WHERE rewirings IS NULL"),
            count(c,
                  "SELECT COUNT(*) FROM progress g JOIN runs r ON g.runid = r.id JOIN "
                  "plannerConfigs p ON r.plannerid = p.id WHERE p.name LIKE 'ompl:%'"));
  EXPECT_EQ(count(c,
                  "SELECT COUNT(*) FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id "
                  "WHERE p.name = 'ompl:RRTsharp' AND r.iterations > 0 AND r.graph_states > 0"),
            2);
  // Costs are lesplan's: the final solution cost is at least the straight-line lower bound.
  EXPECT_EQ(count(c, "SELECT COUNT(*) FROM runs WHERE best_cost > 0 AND best_cost < 1e300"), 8);

  ASSERT_EQ(testing::run({kCli, "report", db, "-o", (dir / "report").string(), "--quiet"}, log), 0)
      << testing::readFile(log);
  const std::string md = testing::readFile(dir / "report" / "report.md");
  EXPECT_NE(md.find("iterations/s vs ompl:RRTsharp"), std::string::npos) << md;
  EXPECT_NE(md.find("| ompl:RRTsharp | 2 | 100 % |"), std::string::npos) << md;
  EXPECT_NE(md.find("1.00x"), std::string::npos) << md;
}

TEST(OmplBench, UnknownOmplPlannerOrParameterFailsBeforeRunning) {
  TempDir dir("ompl_bad");
  const std::string db = (dir / "bad.db").string();
  const std::string log = (dir / "log.txt").string();
  testing::writeFile(dir / "planner.yaml",
                     "name: bad\ntime: 0.1\nenvironments: [potential-2d]\npipelines:\n"
                     "  - {name: informed, sampler: informed}\n  - name: ompl:FMTstar\n");
  EXPECT_EQ(testing::runBench(kCli, dir / "planner.yaml", db, log), 2);
  std::string out = testing::readFile(log);
  EXPECT_NE(out.find("planner.yaml:6: key 'pipelines[ompl:FMTstar]': unknown OMPL planner "
                     "'FMTstar'; did you mean 'RRTstar'? (known: RRTsharp"),
            std::string::npos)
      << out;
  testing::writeFile(dir / "param.yaml",
                     "name: bad\ntime: 0.1\nenvironments: [potential-2d]\npipelines:\n"
                     "  - name: ompl:RRTstar\n    params: {rnage: 1}\n");
  EXPECT_EQ(testing::runBench(kCli, dir / "param.yaml", db, log), 2);
  out = testing::readFile(log);
  EXPECT_NE(out.find("param.yaml:5: key 'pipelines[ompl:RRTstar]'"), std::string::npos) << out;
  EXPECT_NE(out.find("rnage"), std::string::npos) << out;
  EXPECT_FALSE(std::filesystem::exists(db));
}

}  // namespace
}  // namespace lesplan::bench
