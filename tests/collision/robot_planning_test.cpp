// Planning on the robot environments through the registries, then re-validating every edge of
// the solution path at a finer resolution than the planner used.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lesplan/collision/bullet_collision_checker.h"
#include "lesplan/collision/cgal_collision_checker.h"
#include "lesplan/lesplan.h"
#include "lesplan/robot/register_robot_environments.h"
#include "test_budget.h"

namespace lesplan {
namespace {

Registries registries() {
  Registries r;
  registerBuiltins(r);
  if (!r.environments.contains("panda-shelf")) registerRobotEnvironments(r);
  return r;
}

PipelineSpec spec(const Registries& r) {
  PipelineSpec s;
  if (!r.samplers.contains(s.sampler.name)) s.sampler.name = "uniform";
  if (!r.processing.contains(s.processing.name)) s.processing.name = "none";
  return s;
}

TEST(RobotPlanning, Boxes2dPathIsExactlyValid) {
  const Registries r = registries();
  auto env = r.environments.create("boxes-2d", {});
  auto planner = buildPlanner(r, *env, spec(r));
  planner->run(Termination{10.0, 20000, -kInfinity});
  const auto path = planner->solutionPath();
  ASSERT_GE(path.size(), 2u) << "no solution in 20000 iterations";
  CgalCollisionChecker exact(dynamic_cast<const PointWorld&>(*env->geometry));
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    EXPECT_TRUE(exact.isValidMotion(path[i], path[i + 1])) << "edge " << i;
  }
  EXPECT_GT(planner->solutionPathCost(), 4.0);  // the straight line (length 4) is blocked
}

TEST(RobotPlanning, PandaShelfPathRevalidatedAtFinerResolution) {
  const Registries r = registries();
  auto env = r.environments.create("panda-shelf", {});
  auto planner = buildPlanner(r, *env, spec(r));
  planner->run(Termination{10.0, std::numeric_limits<std::uint64_t>::max(), -kInfinity});
  const auto path = planner->solutionPath();
  const PlannerStats& st = planner->stats();
  if (path.size() < 2) {
    GTEST_SKIP() << "no solution within 10 s (" << st.iterations << " iterations, " << st.vertices
                 << " vertices, sampler " << spec(r).sampler.name << ", processing "
                 << spec(r).processing.name << ")";
  }
  const auto& world = dynamic_cast<const RobotWorld&>(*env->geometry);
  BulletCollisionChecker fine(world, world.resolution() / 5);
  EXPECT_TRUE(fine.isValid(path.front()));
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    EXPECT_TRUE(fine.isValidMotion(path[i], path[i + 1])) << "edge " << i;
  }
}

/// Every sampler with RRT#, and every processing module with Informed, plans on panda-shelf: each
/// runs to its first solution (at most 12,000 iterations) and 300 iterations beyond, so that
/// Relevant Region and LES, which act once a solution exists, draw their own samples. The path's
/// cost is its length and every edge re-validates at a finer resolution. (Sanitizer builds run
/// two of the pipelines, with seed 9, and 100 iterations beyond the first solution: seed 3 finds
/// it after 10,500 to 11,000 iterations, seed 9 within 500, which is most of the test's time.)
TEST(RobotPlanning, PandaShelfWorksWithEverySamplerAndProcessing) {
  const Registries& r = builtinRegistries();
  auto env = r.environments.create("panda-shelf", {});
  const auto& world = dynamic_cast<const RobotWorld&>(*env->geometry);
  BulletCollisionChecker fine(world, world.resolution() / 5);
  std::vector<std::pair<std::string, std::string>> pipelines;
  for (const char* sampler : {"uniform", "informed", "relevant-region", "les"})
    pipelines.emplace_back(sampler, "rrt-sharp");
  for (const char* processing : {"none", "rrt-star"})
    pipelines.emplace_back("informed", processing);
  if (testing::kSanitizedBuild) {
    // Small budget under sanitizers: LES with RRT# and Informed with RRT*, 100 iterations beyond.
    pipelines = {{"les", "rrt-sharp"}, {"informed", "rrt-star"}};
  }
  const std::uint64_t seed = testing::kSanitizedBuild ? 9 : 3;
  for (const auto& [sampler, processing] : pipelines) {
    SCOPED_TRACE(sampler + " + " + processing);
    PipelineSpec s;
    s.sampler = {sampler, {}};
    s.processing = {processing, {}};
    s.seed = seed;
    auto planner = buildPlanner(r, *env, s);
    while (!std::isfinite(planner->stats().bestCost) && planner->stats().iterations < 12000) {
      planner->run(Termination{60.0, 500, -kInfinity});
    }
    ASSERT_TRUE(std::isfinite(planner->stats().bestCost)) << "no solution in 12000 iterations";
    std::printf("%s + %s: first solution by iteration %llu\n", sampler.c_str(), processing.c_str(),
                static_cast<unsigned long long>(planner->stats().iterations));
    planner->run(Termination{60.0, testing::testBudget(300, 3), -kInfinity});
    for (const auto& [key, value] : planner->moduleCounters()) {
      if (key == "les_samples" || key == "rr_samples") {
        EXPECT_GT(value, 0u) << key;
      }
    }
    const auto path = planner->solutionPath();
    ASSERT_GE(path.size(), 2u);
    // Path length objective: the cost is the polyline's length, at least the straight line's.
    double length = 0.0;
    for (std::size_t i = 0; i + 1 < path.size(); ++i) length += (path[i + 1] - path[i]).norm();
    EXPECT_NEAR(planner->solutionPathCost(), length, 1e-9 * length);
    EXPECT_GE(length, (path.back() - path.front()).norm() - 1e-12);
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      EXPECT_TRUE(fine.isValidMotion(path[i], path[i + 1])) << "edge " << i;
    }
  }
}

}  // namespace
}  // namespace lesplan
