// The README's examples, compiled and run.
#include <gtest/gtest.h>

#include <cstdio>

#include "lesplan/lesplan.h"
#include "lesplan/processing/rrt_sharp_processing.h"
#include "lesplan/samplers/informed_sampler.h"

namespace {

TEST(Readme, PipelineExampleRuns) {
  lesplan::Registries registries;
  lesplan::registerBuiltins(registries);
  auto env = registries.environments.create("potential-6d", {});  // problem + paper defaults

  lesplan::PlannerModules modules;
  modules.sampler = std::make_unique<lesplan::GoalBiasSampler>(
      std::make_unique<lesplan::InformedSampler>(), lesplan::PipelineOptions{}.goalBias);
  modules.growth = std::make_unique<lesplan::ExtendGrowth>();  // radius rule, OMPL constants
  modules.processing = std::make_unique<lesplan::RrtSharpProcessing>();
  modules.collision = std::make_unique<lesplan::NoCollisionChecker>();

  lesplan::Planner planner(env->problem, std::move(modules), {.eta = env->defaultEta, .seed = 1});
  planner.run({.seconds = 2.0});
  std::printf("best cost %f after %llu iterations\n", planner.stats().bestCost,
              (unsigned long long)planner.stats().iterations);
  EXPECT_LT(planner.stats().bestCost, lesplan::kInfinity);
}

TEST(Readme, PluginExampleLoadsAndPlans) {
  lesplan::Registries registries;
  lesplan::registerBuiltins(registries);
  lesplan::loadPlugin(PATH_BIAS_PLUGIN, registries);
  ASSERT_TRUE(registries.samplers.contains("path-bias"));
  auto env = registries.environments.create("potential-2d", {});
  lesplan::PipelineSpec spec;
  spec.sampler = {"path-bias", {{"sigma", 0.2}}};
  spec.seed = 4;
  auto planner = lesplan::buildPlanner(registries, *env, spec);
  lesplan::Termination budget;
  budget.iterations = 3000;
  planner->run(budget);
  EXPECT_LT(planner->stats().bestCost, lesplan::kInfinity);
}

}  // namespace
