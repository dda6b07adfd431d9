// The built-in growth modules, Extend with each near-set rule and with connect, and Connect, pass
// the growth conformance suite, created through the registry; the contract checker and the box
// oracles it relies on catch what they should.
#include "lesplan/testing/growth_conformance.h"

#include "lesplan/lesplan.h"
#include "lesplan/testing/test_problems.h"

namespace {

const lesplan::Registries& builtins() { return lesplan::builtinRegistries(); }

}  // namespace

namespace {

/// Extend, but it gives every new vertex g = 0: a growth module that breaks the contract.
class GrowthThatSetsG final : public lesplan::Growth {
 protected:
  std::span<const lesplan::NewVertex> doExtend(lesplan::ConstStateRef sample,
                                               lesplan::GraphContext& context,
                                               lesplan::Rng& rng) override {
    const auto added = extend_.extend(sample, context, rng);
    for (const lesplan::NewVertex& v : added) context.graph.setG(v.id, 0.0);
    return added;
  }

 private:
  lesplan::ExtendGrowth extend_;
};

// The checker is an oracle that can fail: it reports a module that breaks the contract.
TEST(ContractCheckingGrowth, ReportsAModuleThatBreaksTheContract) {
  const auto environment = lesplan::testing::boxWorld(2);
  const lesplan::Environment* env = environment.get();
  auto checker = std::make_unique<lesplan::testing::ContractCheckingGrowth>(
      std::make_unique<GrowthThatSetsG>(),
      [env](lesplan::ConstStateRef x) { return lesplan::testing::isOutsideEveryBox(*env, x); },
      [env](lesplan::ConstStateRef a, lesplan::ConstStateRef b) {
        return lesplan::testing::segmentMissesEveryBox(*env, a, b);
      },
      true);
  const lesplan::testing::ContractCheckingGrowth& check = *checker;
  const lesplan::Registries& r = builtins();
  lesplan::PlannerModules modules;
  modules.sampler = r.samplers.create("uniform", {});
  modules.growth = std::move(checker);
  modules.processing = r.processing.create("rrt-star", {});
  modules.collision = r.collision.create("cgal", {}, *environment);
  lesplan::PlannerOptions options;
  options.eta = environment->defaultEta;
  lesplan::Planner planner(environment->problem, std::move(modules), options);
  lesplan::Termination t;
  t.iterations = 100;
  planner.run(t);
  EXPECT_EQ(check.violationCount(), check.newVertices());
  ASSERT_FALSE(check.violations().empty());
  EXPECT_NE(check.violations().front().find("finite g"), std::string::npos);
}

TEST(BoxOracles, SegmentTestAgreesWithDenseSampling) {
  const auto environment = lesplan::testing::boxWorld(2);
  lesplan::Rng rng(9);
  int hits = 0;
  for (int i = 0; i < 2000; ++i) {
    const lesplan::State a = lesplan::testing::state2(rng.uniform01(), rng.uniform01());
    const lesplan::State b = lesplan::testing::state2(rng.uniform01(), rng.uniform01());
    bool sampledFree = true;
    for (int k = 0; k <= 4000 && sampledFree; ++k) {
      sampledFree = lesplan::testing::isOutsideEveryBox(*environment, a + (k / 4000.0) * (b - a));
    }
    const bool exactFree = lesplan::testing::segmentMissesEveryBox(*environment, a, b);
    // Sampling can miss a corner the segment only grazes, never invent a collision.
    if (!sampledFree) {
      EXPECT_FALSE(exactFree) << a.transpose() << " -> " << b.transpose();
    }
    hits += exactFree ? 0 : 1;
  }
  EXPECT_GT(hits, 500);
}

}  // namespace

using lesplan::testing::GrowthCase;

LESPLAN_GROWTH_CONFORMANCE(
    Builtin, builtins, GrowthCase{"extend", {{"near", std::string("radius")}}, true},
    GrowthCase{"extend", {{"near", std::string("k")}}},
    GrowthCase{"extend", {{"near", std::string("k")}, {"rewire_factor", 2.0}}},
    GrowthCase{"extend", {{"connect", true}}, true},
    GrowthCase{"extend", {{"connect", true}, {"near", std::string("k")}}},
    GrowthCase{"connect", {}, true, "connect"}, GrowthCase{"connect", {{"near", std::string("k")}}},
    GrowthCase{"connect", {{"range", 0.3}}, true},
    GrowthCase{"connect",
               {},
               true,
               "connect_two_goal_states",
               lesplan::testing::BoxWorldGoal::kTwoStates,
               true},
    GrowthCase{"connect",
               {{"goal_samples", std::int64_t{4}}},
               true,
               "connect_goal_region",
               lesplan::testing::BoxWorldGoal::kRegion},
    GrowthCase{"lean-connect", {}, true, "lean_connect"},
    GrowthCase{"lean-connect", {{"near", std::string("k")}, {"dynamic_domain", false}}},
    GrowthCase{"lean-connect", {{"balance", false}}, true},
    GrowthCase{"lean-connect",
               {},
               true,
               "lean_connect_two_goal_states",
               lesplan::testing::BoxWorldGoal::kTwoStates},
    GrowthCase{"lean-connect",
               {{"goal_samples", std::int64_t{4}}},
               true,
               "lean_connect_goal_region",
               lesplan::testing::BoxWorldGoal::kRegion});
