// Tests of the OMPL adapter: the OMPL objective, validity checker and motion validator
// call lesplan's objective and collision checker and return the same values.

#include "lesplan/ompl/ompl_adapter.h"

#include <gtest/gtest.h>
#include <ompl/base/goals/GoalState.h>

#include <memory>
#include <string>

#include "lesplan/core/rng.h"
#include "lesplan/lesplan.h"

namespace lesplan::ompl_backend {
namespace {

namespace ob = ::ompl::base;

class OmplAdapterTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    registerBuiltins(registries_);
    environment_ = registries_.environments.create(GetParam(), Params{});
    adapter_ = std::make_unique<OmplAdapter>(
        *environment_,
        registries_.collision.create(environment_->defaultCollision, Params{}, *environment_));
  }
  Registries registries_;
  std::unique_ptr<Environment> environment_;
  std::unique_ptr<OmplAdapter> adapter_;
};

TEST_P(OmplAdapterTest, SpaceHasTheSameBoundsStartAndGoal) {
  const Problem& problem = environment_->problem;
  const int d = problem.space.dimension();
  const ob::SpaceInformationPtr& si = adapter_->spaceInformation();
  ASSERT_EQ(static_cast<int>(si->getStateDimension()), d);
  const auto& bounds = si->getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds();
  for (int i = 0; i < d; ++i) {
    EXPECT_EQ(bounds.low[static_cast<std::size_t>(i)], problem.space.lower()[i]);
    EXPECT_EQ(bounds.high[static_cast<std::size_t>(i)], problem.space.upper()[i]);
  }
  const ob::ProblemDefinitionPtr& pdef = adapter_->problemDefinition();
  ASSERT_EQ(pdef->getStartStateCount(), 1u);
  EXPECT_EQ(adapter_->fromOmpl(pdef->getStartState(0)), problem.start);
  const auto* goal = pdef->getGoal()->as<ob::GoalState>();
  EXPECT_EQ(adapter_->fromOmpl(goal->getState()), problem.goal->representative());
  EXPECT_GT(goal->getThreshold(), 0.0);
  EXPECT_LE(goal->getThreshold(), 1e-6);
  EXPECT_EQ(pdef->getOptimizationObjective(), adapter_->objective());
}

TEST_P(OmplAdapterTest, ObjectiveReturnsLesplansCostsForRandomEdges) {
  const Problem& problem = environment_->problem;
  const Objective& objective = *problem.objective;
  const int d = problem.space.dimension();
  const ob::SpaceInformationPtr& si = adapter_->spaceInformation();
  const LesplanObjective& omplObjective = *adapter_->objective();
  ob::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace());
  Rng rng(7);
  State x(d), y(d);
  for (int i = 0; i < 500; ++i) {
    problem.space.sampleUniform(rng, x);
    if (i % 5 == 0) {
      // Short edges (the planners' typical eta-sized ones).
      State dir(d);
      rng.unitDirection(dir);
      y = x + rng.uniform(0.0, environment_->defaultEta) * dir;
      problem.space.clamp(y);
    } else {
      problem.space.sampleUniform(rng, y);
    }
    adapter_->toOmpl(x, a.get());
    adapter_->toOmpl(y, b.get());
    EXPECT_DOUBLE_EQ(omplObjective.stateCost(a.get()).value(), objective.stateCost(x));
    EXPECT_DOUBLE_EQ(omplObjective.motionCost(a.get(), b.get()).value(), objective.edgeCost(x, y));
    EXPECT_DOUBLE_EQ(omplObjective.motionCostHeuristic(a.get(), b.get()).value(),
                     objective.heuristic(x, y));
    const double toGo = objective.minStateCost() * problem.goal->distance(x);
    EXPECT_DOUBLE_EQ(
        omplObjective.costToGo(a.get(), adapter_->problemDefinition()->getGoal().get()).value(),
        toGo);
    // A path's cost (OMPL's combination of motion costs) is lesplan's sum of edge costs.
    EXPECT_DOUBLE_EQ(omplObjective
                         .combineCosts(omplObjective.motionCost(a.get(), b.get()),
                                       omplObjective.motionCost(b.get(), a.get()))
                         .value(),
                     objective.edgeCost(x, y) + objective.edgeCost(y, x));
  }
  EXPECT_TRUE(omplObjective.hasCostToGoHeuristic());
  EXPECT_FALSE(omplObjective.isSatisfied(
      ob::Cost(objective.heuristic(problem.start, problem.goal->representative()))));
}

TEST_P(OmplAdapterTest, ValidityCallsTheLesplanChecker) {
  const Problem& problem = environment_->problem;
  const ob::SpaceInformationPtr& si = adapter_->spaceInformation();
  ob::ScopedState<> a(si->getStateSpace()), b(si->getStateSpace());
  adapter_->toOmpl(problem.start, a.get());
  adapter_->toOmpl(problem.goal->representative(), b.get());
  const CollisionCounters before = adapter_->collision().counters();
  EXPECT_TRUE(si->isValid(a.get()));
  EXPECT_TRUE(si->checkMotion(a.get(), b.get()));
  const CollisionCounters after = adapter_->collision().counters();
  EXPECT_EQ(after.stateChecks, before.stateChecks + 1);
  EXPECT_EQ(after.motionChecks, before.motionChecks + 1);
  // Outside the bounds is invalid (as for lesplan's samplers, which stay inside).
  State out = problem.space.upper() + State::Ones(problem.space.dimension());
  adapter_->toOmpl(out, b.get());
  EXPECT_FALSE(si->isValid(b.get()));
  EXPECT_FALSE(si->checkMotion(a.get(), b.get()));
}

INSTANTIATE_TEST_SUITE_P(PotentialMaps, OmplAdapterTest,
                         ::testing::Values("potential-2d", "potential-6d"), [](const auto& info) {
                           std::string s = info.param;
                           for (char& c : s)
                             if (c == '-') c = '_';
                           return s;
                         });

}  // namespace
}  // namespace lesplan::ompl_backend
