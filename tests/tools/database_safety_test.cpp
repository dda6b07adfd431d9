// What a database or an experiment file may make `lesplan bench -o`, `plot` and `export` do:
// never load code a database names, never write or delete outside the output directory.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <map>

#include "bench_lib/benchmark_database.h"
#include "bench_lib/output_paths.h"
#include "bench_lib/stored_pipeline.h"
#include "bench_test_util.h"

namespace lesplan::bench {
namespace {

namespace fs = std::filesystem;
using testing::TempDir;

/// The binary under test; LESPLAN_CLI overrides it (the installed one: tests/install).
const std::string kCli = std::getenv("LESPLAN_CLI") ? std::getenv("LESPLAN_CLI") : LESPLAN_CLI_PATH;

constexpr const char* kTiny = R"(name: tiny
time: 0.2
trials: 1
seed: 3
environments: [potential-2d]
pipelines:
  - {name: uniform, sampler: uniform, processing: rrt-sharp}
)";

/// Every file and folder under `root` but those under `skip`, with each file's contents.
std::map<std::string, std::string> snapshot(const fs::path& root, const fs::path& skip) {
  std::map<std::string, std::string> out;
  for (auto it = fs::recursive_directory_iterator(root); it != fs::recursive_directory_iterator();
       ++it) {
    if (it->path() == skip) {
      it.disable_recursion_pending();
      continue;
    }
    out[it->path().string()] = it->is_regular_file() ? testing::readFile(it->path()) : "<dir>";
  }
  return out;
}

/// A database of kTiny's one trial in dir/db/tiny.db.
std::string tinyDatabase(const TempDir& dir) {
  testing::writeFile(dir / "db" / "tiny.yaml", kTiny);
  const std::string db = (dir / "db" / "tiny.db").string();
  const std::string log = (dir / "db" / "bench.txt").string();
  EXPECT_EQ(testing::runBench(kCli, dir / "db" / "tiny.yaml", db, log, {"--quiet"}), 0)
      << testing::readFile(log);
  return db;
}

void execute(const std::string& db, const std::string& sql) {
  SqliteConnection c(db, false);
  c.prepare(sql).step();
}

/// Names and their components; tests/view/plot_bench_statistics_test.py checks plot_bench.py's
/// safe_path_component() against the same table.
const std::vector<std::pair<std::string, std::string>> kComponents = {
    {"tiny/potential-2d", "tiny_potential-2d"},
    {"ompl:RRTstar", "ompl:RRTstar"},
    {"reduce+partial-shortcut", "reduce+partial-shortcut"},
    {"../../x", "_._.__x~0e455557"},
    {"a_b", "a_b~e6c4a319"},
    {"les[p_les=0.25]", "les[p_les=0.25]~9d8ddd33"},
    {".hidden", "_hidden~28280da0"},
    {"\xc3\xa9", "__~0ac21707"}};

TEST(SafePathComponent, KeepsPlainNamesMapsSlashesAndHashesTheRest) {
  for (const auto& [name, component] : kComponents) {
    EXPECT_EQ(safePathComponent(name), component) << name;
  }
}

TEST(SafePathComponent, NeverLeavesTheDirectoryAndKeepsNamesDistinct) {
  const std::vector<std::string> names = {"../../x",
                                          "..",
                                          ".",
                                          "",
                                          ".hidden",
                                          "a_b",
                                          "a/b",
                                          "a\nb",
                                          "a b",
                                          "a..b",
                                          "a\\b",
                                          "é",
                                          "x~1234",
                                          std::string(200, 'x'),
                                          std::string("a\0b", 3)};
  std::map<std::string, std::string> seen;
  for (const std::string& n : names) {
    const std::string c = safePathComponent(n);
    EXPECT_FALSE(c.empty());
    EXPECT_EQ(c.find('/'), std::string::npos) << c;
    EXPECT_EQ(c.find(".."), std::string::npos) << c;
    EXPECT_EQ(c.find('\0'), std::string::npos) << c;
    EXPECT_NE(c.front(), '.') << c;
    EXPECT_LE(c.size(), kMaxPathComponent + 9) << c;
    EXPECT_TRUE(seen.emplace(c, n).second) << "'" << n << "' and '" << seen[c] << "' -> " << c;
  }
}

TEST(RequireInside, RefusesPathsThatResolveOutside) {
  TempDir dir("inside");
  fs::create_directories(dir / "out");
  EXPECT_NO_THROW((void)requireInside(dir / "out", dir / "out" / "a" / "b"));
  EXPECT_THROW((void)requireInside(dir / "out", dir / "out" / ".." / "x"), Error);
  EXPECT_THROW((void)requireInside(dir / "out", dir / "out"), Error);
  EXPECT_THROW((void)requireInside(dir / "out", dir / "outside"), Error);
  fs::create_directory_symlink(dir.path(), dir / "out" / "link");
  EXPECT_THROW((void)requireInside(dir / "out", dir / "out" / "link" / "x"), Error);
}

TEST(StoredPipeline, AcceptsWhatBenchStoresAndRefusesOtherKeys) {
  const Registries& r = builtinRegistries();
  PlannerRecord p{1, "les",
                  "goal_bias = 0.05\n;processing = rrt-sharp\n;range = 0.5\n;sampler = uniform\n;"};
  EXPECT_EQ(planArguments(p, r),
            (std::vector<std::string>{"--goal-bias", "0.05", "--processing", "rrt-sharp", "--eta",
                                      "0.5", "--sampler", "uniform"}));
  // The other pipeline settings, which bench stores when not at their default, checked by their
  // declaration.
  p.settings = "nearest_index = brute-force\n;sampler = uniform\n;";
  EXPECT_EQ(planArguments(p, r),
            (std::vector<std::string>{"--nearest-index", "brute-force", "--sampler", "uniform"}));
  for (const char* bad :
       {"plugin = /tmp/x.so\n;", "env_file = /etc/passwd\n;", "out = /tmp\n;",
        "sampler = --plugin=/tmp/x.so\n;", "sampler.no_such = 1\n;", "goal_bias = --x\n;",
        "nearest_index = --plugin=/tmp/x.so\n;", "seed = 3\n;"}) {
    p.settings = std::string("sampler = uniform\n;") + bad;
    EXPECT_THROW((void)planArguments(p, r), Error) << bad;
  }
  ExperimentRecord e;
  e.name = "x/y";
  e.environment = "scene-file";
  e.config = R"({"environment_params": {"path": "/etc/passwd"}})";
  EXPECT_THROW((void)environmentArguments(e, r), Error);  // free text: a file
  e.environment = "no-such-environment";
  EXPECT_THROW((void)environmentArguments(e, r), Error);
  e.seed = "--plugin";
  EXPECT_THROW((void)baseSeed(e), Error);
}

TEST(DatabaseSafety, PlotRefusesADatabaseWhoseSettingsNameAPlugin) {
  TempDir dir("db_plugin");
  const std::string db = tinyDatabase(dir);
  const fs::path marker = dir / "loaded.marker";
  ::setenv("LESPLAN_MARKER_FILE", marker.c_str(), 1);
  execute(db, "UPDATE plannerConfigs SET settings = settings || 'plugin = " +
                  std::string(LESPLAN_MARKER_PLUGIN) + "' || char(10) || ';'");
  const std::string log = (dir / "plot.txt").string();
  // --python /bin/true: the figures are not the point; the representative trials are.
  const int status =
      testing::run({kCli, "plot", db, "-o", (dir / "out").string(), "--python", "/bin/true"}, log);
  const std::string text = testing::readFile(log);
  EXPECT_EQ(status, 2) << text;
  EXPECT_FALSE(fs::exists(marker)) << "the plugin a database named was loaded\n" << text;
  EXPECT_NE(text.find("setting 'plugin'"), std::string::npos) << text;
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 1) << text;
  EXPECT_FALSE(fs::exists(dir / "out" / "trees")) << text;
  ::unsetenv("LESPLAN_MARKER_FILE");
}

TEST(DatabaseSafety, BenchRefusesNamesThatWouldLeaveTheOutputDirectory) {
  TempDir dir("names_bench");
  const fs::path out = dir / "a" / "b" / "out";
  fs::create_directories(out);
  const std::string sets = std::string(LESPLAN_SOURCE_DIR) + "/tests/data/moveit";
  const std::map<std::string, std::string> experiments = {
      {"pipeline.yaml", std::string(kTiny) + "  - {name: ../../../../x, sampler: informed}\n"},
      {"environment.yaml",
       "name: tiny\ntime: 0.2\ntrials: 1\nenvironments:\n  - {name: ../../../../y, problem_set: " +
           sets + "/arm-sets/box, moveit: " + sets +
           "/panda.yaml}\npipelines:\n  - {name: uniform, sampler: uniform}\n"}};
  for (const auto& [file, yaml] : experiments) {
    testing::writeFile(dir / "db" / file, yaml);
    const auto before = snapshot(dir / "a", out);
    const std::string log = (dir / "db" / (file + ".txt")).string();
    const int status = testing::runBench(kCli, dir / "db" / file, (dir / "db" / "x.db").string(),
                                         log, {"--quiet", "-o", out.string()});
    const std::string text = testing::readFile(log);
    EXPECT_EQ(status, 2) << file << ": " << text;
    EXPECT_NE(text.find("must not contain '/'"), std::string::npos) << file << ": " << text;
    EXPECT_EQ(snapshot(dir / "a", out), before) << file << ": " << text;
  }
}

TEST(DatabaseSafety, PlotAndExportWriteAndDeleteOnlyInsideTheOutputDirectory) {
  TempDir dir("names_plot");
  const std::string db = tinyDatabase(dir);
  execute(db, "UPDATE plannerConfigs SET name = '../../../../x'");
  execute(db, "UPDATE experiments SET name = 'tiny/../../../../y'");
  const fs::path out = dir / "a" / "b" / "out";
  fs::create_directories(out.parent_path());
  // What `plan --out` removes when it does not write it (not in 2-D without a robot), where a
  // tree of '../../../../x' used to go (OUT/trees/E/../../../../x = dir/a/x).
  testing::writeFile(dir / "a" / "x" / "trajectory.yaml", "kept\n");
  testing::writeFile(dir / "a" / "x" / "robot.json", "kept\n");
  const auto before = snapshot(dir / "a", out);
  const std::string log = (dir / "plot.txt").string();
  const int status =
      testing::run({kCli, "plot", db, "-o", out.string(), "--python", "/bin/true"}, log);
  EXPECT_EQ(status, 0) << testing::readFile(log);
  EXPECT_EQ(snapshot(dir / "a", out), before) << testing::readFile(log);
  EXPECT_TRUE(fs::is_regular_file(out / "trees" / safePathComponent("tiny/../../../../y") /
                                  safePathComponent("../../../../x") / "summary.json"))
      << testing::readFile(log);
  EXPECT_EQ(testing::run({kCli, "export", db, "-o", out.string()}, log), 0)
      << testing::readFile(log);
  EXPECT_EQ(snapshot(dir / "a", out), before) << testing::readFile(log);
  EXPECT_TRUE(fs::is_regular_file(out / (safePathComponent("tiny/../../../../y") + ".log")));
}

}  // namespace
}  // namespace lesplan::bench
