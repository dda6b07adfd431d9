// The paths lean connect finds on the arm problem sets (tests/data/moveit/arm-sets: the Panda
// among shelves, cages, boxes and tables) with the `spheres` backend at resolution 0.01, alone
// (after 400 iterations) and with the arms' refinement (the refined first solution), re-checked
// edge by edge at a tenth of that resolution by both backends: `spheres` and Bullet on the
// URDF's meshes (the spheres cover the meshes, so a path free for them is free for Bullet). The
// same check runs on connect's paths, the growth module lean connect stands beside. Every run is
// deterministic (iteration budgets; no refinement under a time share), so the check is a
// regression oracle on these inputs: motions are checked at their resolution, and an edge free
// at 0.01 need not be free at 0.001 in general.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "lesplan/lesplan.h"
#include "lesplan/robot/moveit_environment.h"
#include "test_budget.h"

namespace lesplan {
namespace {

namespace fs = std::filesystem;

std::string source(const std::string& path) { return std::string(LESPLAN_SOURCE_DIR) + "/" + path; }

struct Pipeline {
  std::string growth;
  std::string refinement;
};

/// Every edge of `path` is free for `collision` at resolution `resolution`.
void expectFreeAt(const Environment& env, const std::vector<State>& path,
                  const std::string& collision, double resolution, const std::string& what) {
  Params params;
  params.set("resolution", resolution);
  auto checker = builtinRegistries().collision.create(collision, params, env);
  ASSERT_TRUE(checker->isValid(path.front())) << what << ": start, " << collision;
  for (std::size_t i = 1; i < path.size(); ++i) {
    EXPECT_TRUE(checker->isValid(path[i])) << what << ": state " << i << ", " << collision;
    EXPECT_TRUE(checker->isValidMotion(path[i - 1], path[i]))
        << what << ": edge " << i - 1 << "-" << i << ", " << collision << " at " << resolution;
  }
}

TEST(ArmPathValidity, PathsAreFreeAtATenthOfTheResolutionForBothBackends) {
  const std::vector<Pipeline> pipelines{
      {"lean-connect", "none"}, {"lean-connect", "reduce+partial-shortcut"}, {"connect", "none"}};
  const std::uint64_t perSet = testing::testBudget(4, 4);
  int solved = 0;
  for (const char* scenario : {"box", "cage", "shelf", "table-pick", "table-under"}) {
    const auto files = listProblemSet(source("tests/data/moveit/arm-sets/") + scenario, perSet);
    for (const MoveItProblemFiles& f : files) {
      MoveItProblemSpec spec;
      spec.urdf = source("environments/robot/data/panda.urdf");
      spec.srdf = source("tests/data/moveit/panda.srdf");
      spec.group = "panda_arm";
      spec.scene = f.scene;
      spec.request = f.request;
      spec.collision = "spheres";
      spec.eta = 1.0;
      spec.resolution = 0.01;
      const auto env = makeMoveItEnvironment(spec);
      for (const Pipeline& p : pipelines) {
        PipelineSpec pipeline;
        pipeline.growth = {p.growth, {}};
        pipeline.refinement = {p.refinement, {}};
        pipeline.seed = 3;
        auto planner = buildPlanner(builtinRegistries(), *env, pipeline);
        if (p.refinement == "none") {
          Termination t;
          t.iterations = 400;
          planner->run(t);
        } else {
          // The first solution's refinement runs in full, so the refined path does not depend
          // on timing; later refinements are budgeted by a share of the wall-clock time.
          while (!planner->view().hasSolution() && planner->stats().iterations < 400) {
            planner->iterate();
          }
        }
        if (!planner->view().hasSolution()) continue;
        ++solved;
        const std::string what =
            std::string(scenario) + "/" + f.id + " " + p.growth + " " + p.refinement;
        const std::vector<State> path = planner->solutionPath();
        expectFreeAt(*env, path, "spheres", 0.001, what);
        expectFreeAt(*env, path, "bullet", 0.001, what);
      }
    }
  }
  RecordProperty("solved", std::to_string(solved));
  EXPECT_GE(solved, 10);
}

}  // namespace
}  // namespace lesplan
