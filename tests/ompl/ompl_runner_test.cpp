// Tests of the OMPL trial runner: a short OMPL RRT# run through the adapter solves
// potential-2d; bad planner names and parameters are lesplan::Error naming what is valid.

#include "lesplan/ompl/ompl_runner.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <string>

#include "lesplan/lesplan.h"
#include "test_util.h"

namespace lesplan::ompl_backend {
namespace {

class OmplRunnerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    registerBuiltins(registries_);
    environment_ = registries_.environments.create("potential-2d", Params{});
  }
  Registries registries_;
  std::unique_ptr<Environment> environment_;
};

using lesplan::testing::errorOf;

TEST_F(OmplRunnerTest, RrtSharpSolvesPotential2dWithin2s) {
  OmplTrialSpec spec;
  spec.planner = "RRTsharp";
  spec.seconds = 2.0;
  spec.seed = 3;
  int calls = 0;
  const OmplRunResult r =
      runOmplPlanner(registries_, *environment_, spec, [&calls](const OmplProgress&) { ++calls; });
  const Problem& problem = environment_->problem;
  ASSERT_EQ(r.status, OmplStatus::kExactSolution);
  EXPECT_LE(r.firstSolutionTime, 2.0);
  EXPECT_TRUE(std::isfinite(r.finalCost));
  EXPECT_LE(r.finalCost, r.firstSolutionCost + 1e-9);
  const double lowerBound =
      problem.objective->heuristic(problem.start, problem.goal->representative());
  EXPECT_GE(r.finalCost, lowerBound - 1e-9);
  ASSERT_GE(r.solutionPath.size(), 2u);
  EXPECT_EQ(r.solutionPath.front(), problem.start);
  EXPECT_LE((r.solutionPath.back() - problem.goal->representative()).norm(), 1e-9);
  // No bound on the segments: under OMPL's default k-nearest rule an edge may be longer than the
  // range (the range bounds the steering step only).
  // The 50 ms grid (+ the final sample) and the reported counters.
  EXPECT_GE(r.progress.size(), 20u);
  EXPECT_EQ(static_cast<std::size_t>(calls), r.progress.size());
  ASSERT_TRUE(r.iterations.has_value());
  EXPECT_GT(*r.iterations, 0u);
  ASSERT_TRUE(r.progress.back().vertices.has_value());
  EXPECT_GT(r.vertices, 1u);
  EXPECT_GT(r.collision.motionChecks, 0u);
  EXPECT_NEAR(r.planningTime, 2.0, 0.5);
  for (std::size_t i = 1; i < r.progress.size(); ++i) {
    EXPECT_GE(r.progress[i].time, r.progress[i - 1].time);
    EXPECT_LE(r.progress[i].bestCost, r.progress[i - 1].bestCost + 1e-6);
  }
  // The backend's two defaults were applied; the near-set rule is OMPL's own (k-nearest, rewire
  // factor 1.1).
  std::map<std::string, std::string> settings(r.settings.begin(), r.settings.end());
  EXPECT_EQ(std::stod(settings.at("range")), environment_->defaultEta);
  EXPECT_EQ(std::stod(settings.at("goal_bias")), 0.05);
  EXPECT_EQ(std::stod(settings.at("rewire_factor")), 1.1);
  EXPECT_EQ(settings.at("use_k_nearest"), "1");
}

TEST_F(OmplRunnerTest, EveryPlannerRunsBriefly) {
  for (const std::string& name : omplPlannerNames()) {
    SCOPED_TRACE(name);
    OmplTrialSpec spec;
    spec.planner = name;
    spec.seconds = 0.3;
    const OmplRunResult r = runOmplPlanner(registries_, *environment_, spec);
    EXPECT_NE(r.status, OmplStatus::kCrash);
    EXPECT_FALSE(r.progress.empty());
    EXPECT_GT(r.vertices, 0u);
    const OmplProgress& last = r.progress.back();
    std::printf("%-16s status %d iterations %s vertices %s best %.4f final %.4f\n", name.c_str(),
                static_cast<int>(r.status),
                last.iterations ? std::to_string(*last.iterations).c_str() : "-",
                last.vertices ? std::to_string(*last.vertices).c_str() : "-", last.bestCost,
                r.finalCost);
  }
}

TEST_F(OmplRunnerTest, ConvenienceFormUsesTheDefaultBackend) {
  const OmplRunResult r =
      runOmplPlanner(*environment_, "RRTstar", Params{{"range", 0.5}}, 0.2, 5, 0.0);
  std::map<std::string, std::string> settings(r.settings.begin(), r.settings.end());
  EXPECT_EQ(std::stod(settings.at("range")), 0.5);
  EXPECT_EQ(r.omplSeed, 5u);
}

TEST_F(OmplRunnerTest, BadPlannerNamesAndParamsAreErrors) {
  OmplTrialSpec spec;
  spec.seconds = 0.1;
  spec.planner = "RRTflat";
  const std::string unknown =
      errorOf([&] { (void)runOmplPlanner(registries_, *environment_, spec); });
  EXPECT_NE(unknown.find("unknown OMPL planner 'RRTflat'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("RRTsharp"), std::string::npos) << unknown;

  spec.planner = "RRTsharp";
  spec.params = Params{{"rnage", 0.3}};
  const std::string badKey =
      errorOf([&] { (void)runOmplPlanner(registries_, *environment_, spec); });
  EXPECT_NE(badKey.find("unknown parameter 'rnage'"), std::string::npos) << badKey;
  EXPECT_NE(badKey.find("range"), std::string::npos) << badKey;
  EXPECT_NE(badKey.find("rewire_factor"), std::string::npos) << badKey;

  spec.params = Params{{"range", std::string("far")}};
  const std::string badValue =
      errorOf([&] { (void)validateOmplPlanner(registries_, *environment_, spec); });
  EXPECT_NE(badValue.find("range"), std::string::npos) << badValue;

  spec.params = Params{};
  spec.seconds = 0.0;
  EXPECT_THROW((void)runOmplPlanner(registries_, *environment_, spec), Error);
  spec.seconds = 1.0;
  spec.collision = ModuleSpec{"no-such-backend", {}};
  EXPECT_THROW((void)runOmplPlanner(registries_, *environment_, spec), Error);
}

TEST(OmplPipelineNames, PrefixAndSeed) {
  EXPECT_TRUE(isOmplPipelineName("ompl:RRTsharp"));
  EXPECT_FALSE(isOmplPipelineName("ompl:"));
  EXPECT_FALSE(isOmplPipelineName("les"));
  EXPECT_EQ(omplPlannerFromPipelineName("ompl:BITstar"), "BITstar");
  EXPECT_THROW((void)omplPlannerFromPipelineName("rrt-sharp"), Error);
  EXPECT_EQ(omplSeed(0), 1u);
  EXPECT_EQ(omplSeed(42), 42u);
  EXPECT_NE(omplSeed(1ull << 32), 0u);
}

TEST_F(OmplRunnerTest, ValidateReturnsSettingsWithoutPlanning) {
  OmplTrialSpec spec;
  spec.planner = "BITstar";
  spec.params = Params{{"samples_per_batch", std::int64_t{200}}};
  const auto settings = validateOmplPlanner(registries_, *environment_, spec);
  std::map<std::string, std::string> m(settings.begin(), settings.end());
  EXPECT_EQ(m.at("samples_per_batch"), "200");
  EXPECT_EQ(m.count("range"), 0u);  // BIT* has no range: the default is skipped
}

TEST_F(OmplRunnerTest, ExperimentGoalBiasAppliesWhereThePlannerHasIt) {
  OmplTrialSpec spec;
  spec.planner = "RRTstar";
  spec.goalBias = 0.1;
  auto settings = validateOmplPlanner(registries_, *environment_, spec);
  std::map<std::string, std::string> m(settings.begin(), settings.end());
  EXPECT_EQ(std::stod(m.at("goal_bias")), 0.1);
  spec.planner = "AITstar";
  EXPECT_NO_THROW((void)validateOmplPlanner(registries_, *environment_, spec));
}

}  // namespace
}  // namespace lesplan::ompl_backend
