#include "lesplan/testing/refinement_case.h"

#include "lesplan/testing/test_problems.h"

namespace lesplan::testing {
namespace {

std::vector<State> plannedPath(const Registries& registries, const Environment& environment,
                               const std::string& processing, const std::string& collision,
                               std::uint64_t iterations) {
  PlannerModules modules =
      registryModules(registries, environment, registries.samplers.create("uniform", {}),
                      {processing, {}}, {"extend", {}}, {collision, {}});
  PlannerOptions options;
  options.eta = environment.defaultEta;
  options.seed = 3;
  Planner planner(environment.problem, std::move(modules), options);
  Termination t;
  t.iterations = iterations;
  planner.run(t);
  std::vector<State> path = planner.solutionPath();
  if (path.size() < 3) throw Error("refinement scenarios: the planner found no usable path");
  return path;
}

RefinementScenario zigzag(const Registries& registries) {
  RefinementScenario s;
  s.name = "zigzag";
  s.environment = unitSquareEnvironment(2);
  const Environment* env = s.environment.get();
  s.collision = [&registries, env] { return registries.collision.create("none", {}, *env); };
  s.edgeIsFree = [](ConstStateRef, ConstStateRef) { return true; };
  for (int i = 0; i <= 8; ++i) {
    const double t = 0.1 + 0.1 * i;
    s.path.push_back(state2(t, i == 0 || i == 8 ? t : t + (i % 2 ? 0.08 : -0.08)));
  }
  return s;
}

RefinementScenario boxes(const Registries& registries) {
  RefinementScenario s;
  s.name = "boxes";
  s.environment = boxWorld(2);
  const Environment* env = s.environment.get();
  s.collision = [&registries, env] { return registries.collision.create("cgal", {}, *env); };
  s.edgeIsFree = [env](ConstStateRef a, ConstStateRef b) {
    return segmentMissesEveryBox(*env, a, b);
  };
  s.path = plannedPath(registries, *env, "rrt-star", "cgal", 1500);
  return s;
}

RefinementScenario potential(const Registries& registries) {
  RefinementScenario s;
  s.name = "potential";
  s.environment = registries.environments.create("potential-2d", {});
  const Environment* env = s.environment.get();
  s.collision = [&registries, env] {
    return registries.collision.create(env->defaultCollision, {}, *env);
  };
  s.edgeIsFree = [env](ConstStateRef a, ConstStateRef b) {
    return env->problem.space.contains(a) && env->problem.space.contains(b);
  };
  s.path = plannedPath(registries, *env, "rrt-sharp", env->defaultCollision, 1500);
  return s;
}

}  // namespace

const std::vector<RefinementScenario>& refinementScenarios(const Registries& registries) {
  static const std::vector<RefinementScenario> scenarios = [&registries] {
    std::vector<RefinementScenario> out;
    out.push_back(zigzag(registries));
    out.push_back(boxes(registries));
    out.push_back(potential(registries));
    return out;
  }();
  return scenarios;
}

std::unique_ptr<Refinement> RefinementConformance::makeModule() const {
  const RefinementCase& c = GetParam();
  return makeRefinement(registriesOf(c.registries), {c.refinement, c.params});
}

const std::vector<RefinementScenario>& RefinementConformance::scenarios() const {
  return refinementScenarios(registriesOf(GetParam().registries));
}

RefinedPath RefinementConformance::refineIn(const RefinementScenario& s, std::uint64_t seed,
                                            const Deadline& deadline) const {
  const std::unique_ptr<Refinement> module = makeModule();
  const std::unique_ptr<CollisionChecker> checker = s.collision();
  const Problem& p = s.environment->problem;
  const RefinementContext context{p.space, *p.objective, *checker};
  Rng rng(seed);
  return module->refine(s.path, context, rng, deadline);
}

void RefinementConformance::expectContract(const RefinementScenario& s,
                                           const RefinedPath& out) const {
  const Problem& p = s.environment->problem;
  ASSERT_GE(out.states.size(), 2u) << s.name;
  EXPECT_TRUE(out.states.front() == s.path.front()) << s.name << ": start moved";
  EXPECT_TRUE(out.states.back() == s.path.back()) << s.name << ": goal moved";
  const std::unique_ptr<CollisionChecker> checker = s.collision();
  for (std::size_t i = 0; i < out.states.size(); ++i) {
    EXPECT_TRUE(p.space.contains(out.states[i])) << s.name << ": state " << i << " out of bounds";
    if (i == 0) continue;
    const State& a = out.states[i - 1];
    const State& b = out.states[i];
    EXPECT_TRUE(s.edgeIsFree(a, b)) << s.name << ": edge " << i << " is not free (oracle)";
    EXPECT_TRUE(checker->isValidMotion(a, b)) << s.name << ": edge " << i << " is not valid";
    EXPECT_GT((b - a).norm(), 0.0) << s.name << ": zero-length edge " << i;
  }
  EXPECT_EQ(out.inputCost, pathCost(*p.objective, s.path)) << s.name;
  EXPECT_EQ(out.cost, pathCost(*p.objective, out.states)) << s.name;
  EXPECT_LE(out.cost, out.inputCost) << s.name << ": the cost went up";
}

}  // namespace lesplan::testing
