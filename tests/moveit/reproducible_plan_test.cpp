// A refined arm plan under an iteration budget is reproduced bit for bit by the same seed: two
// `lesplan plan --out` runs of lean-connect + reduce+partial-shortcut (a share small enough that
// later solutions are refined and some skipped) write the same path.csv, tree.csv and
// trajectory.yaml byte for byte, and the same summary.json but for its timings.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench_test_util.h"

namespace lesplan::bench {
namespace {

const std::string kArmSets = std::string(LESPLAN_MOVEIT_DATA) + "/arm-sets";

std::vector<std::string> refinedPlan(const std::filesystem::path& out) {
  const std::string set = kArmSets + "/shelf/";
  return {LESPLAN_CLI_PATH,
          "plan",
          "--urdf",
          std::string(LESPLAN_ROBOT_DATA_DIR) + "/panda.urdf",
          "--srdf",
          std::string(LESPLAN_MOVEIT_DATA) + "/panda.srdf",
          "--group",
          "panda_arm",
          "--scene",
          set + "scene0001.yaml",
          "--request",
          set + "request0001.yaml",
          "--eta",
          "1.2",
          "--growth",
          "lean-connect",
          "--collision",
          "spheres",
          "--refinement",
          "reduce+partial-shortcut",
          "--refinement-param",
          "partial-shortcut.attempts=100",
          "--refine-share",
          "0.1",
          "--iterations",
          "6000",
          "--time",
          "inf",
          "--seed",
          "1",
          "--quiet",
          "--out",
          out.string()};
}

/// The summary without what measures time (keys ending in "time" or "seconds", at any depth).
nlohmann::json withoutTimings(nlohmann::json j) {
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (auto& [key, value] : j.items()) {
      const bool timing = key.ends_with("time") || key.ends_with("seconds");
      if (!timing || key == "time_budget") out[key] = withoutTimings(value);
    }
    return out;
  }
  if (j.is_array()) {
    for (auto& e : j) e = withoutTimings(e);
  }
  return j;
}

TEST(ReproduciblePlan, RefinedArmRunsUnderAnIterationBudgetWriteTheSameFiles) {
  testing::TempDir dir("reproducible-plan");
  for (const char* run : {"a", "b"}) {
    const std::string log = (dir / (std::string(run) + ".log")).string();
    ASSERT_EQ(testing::run(refinedPlan(dir / run), log), 0) << testing::readFile(log);
  }
  for (const char* file : {"path.csv", "tree.csv", "trajectory.yaml"}) {
    EXPECT_EQ(testing::readFile(dir / "a" / file), testing::readFile(dir / "b" / file)) << file;
  }
  const auto summary = [&](const char* run) {
    return nlohmann::json::parse(testing::readFile(dir / run / "summary.json"));
  };
  const nlohmann::json a = summary("a");
  EXPECT_GT(a.at("refinement").at("calls").get<int>(), 1) << a.dump();
  EXPECT_GT(a.at("refinement").at("skipped").get<int>(), 0) << a.dump();
  EXPECT_EQ(withoutTimings(a), withoutTimings(summary("b")));
}

}  // namespace
}  // namespace lesplan::bench
