// Invariant fuzzing of the planner: random pipelines (every registered sampler x growth x
// processing, sometimes with a refinement and a goal bias) on random small problems (boxes in
// [0, 1]^2 and [0, 1]^3 with the CGAL backend, potential cost-maps in 2-D to 4-D, objectives with
// C_min = 1 and other), with testing::plannerInvariantViolations() after every iteration: g(v) =
// g(parent) + edge cost, RRT#'s queue and lmc consistency, no cycles, the reported best cost equal
// to the cost of the path in the graph. Every random choice draws from one seeded generator.
// Budget: LESPLAN_INVARIANT_ITERATIONS (default 20000, a tenth of that under sanitizers); seed:
// LESPLAN_INVARIANT_SEED (default 1). The ctest label `long` runs 10^6 iterations.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <random>
#include <set>
#include <sstream>

#include "lesplan/environments/potential_costmap.h"
#include "lesplan/lesplan.h"
#include "lesplan/robot/point_world.h"
#include "lesplan/testing/constant_cost_objective.h"
#include "lesplan/testing/planner_invariants.h"
#include "lesplan/testing/test_problems.h"
#include "test_budget.h"

namespace lesplan {
namespace {

std::uint64_t envOr(const char* name, std::uint64_t fallback) {
  const char* v = std::getenv(name);
  return v != nullptr ? std::strtoull(v, nullptr, 10) : fallback;
}

/// The test's one generator, with the few draws it needs.
class Draw {
 public:
  explicit Draw(std::uint64_t seed) : gen_(seed) {}
  double uniform(double lo, double hi) {
    return lo + (hi - lo) * static_cast<double>(gen_() >> 11) * 0x1.0p-53;
  }
  std::size_t index(std::size_t n) { return static_cast<std::size_t>(gen_() % n); }
  template <class T>
  const T& pick(const std::vector<T>& v) {
    return v[index(v.size())];
  }
  State point(int d) {
    State x(d);
    for (int i = 0; i < d; ++i) x[i] = uniform(0.0, 1.0);
    return x;
  }
  std::uint64_t bits() { return gen_(); }

 private:
  std::mt19937_64 gen_;
};

bool insideAny(const std::vector<AxisBox>& boxes, const State& x) {
  for (const AxisBox& b : boxes) {
    if ((x.array() >= b.lower.array()).all() && (x.array() <= b.upper.array()).all()) return true;
  }
  return false;
}

std::unique_ptr<Objective> randomObjective(Draw& draw, int d, bool potential) {
  const std::size_t kind = draw.index(3);
  if (kind == 0) return std::make_unique<testing::ConstantCostObjective>(d, draw.uniform(0.3, 4.0));
  if (kind == 1 || !potential) return std::make_unique<PathLengthObjective>(d);
  PotentialCostmapOptions o;
  const std::size_t centres = 1 + draw.index(3);
  for (std::size_t i = 0; i < centres; ++i) o.centres.push_back(draw.point(d));
  o.width = draw.uniform(0.01, 0.1);
  o.amplitude = draw.uniform(1.0, 20.0);
  return std::make_unique<PotentialCostmapObjective>(d, o);
}

/// A random problem: boxes (2-D or 3-D, collision "cgal") or a cost-map (2-D to 4-D, no
/// obstacles), start and goal apart and outside every box, a point goal or a small ball.
std::unique_ptr<Environment> randomEnvironment(Draw& draw, std::string& description) {
  const bool boxes = draw.index(2) == 0;
  const int d = boxes ? 2 + static_cast<int>(draw.index(2)) : 2 + static_cast<int>(draw.index(3));
  std::vector<AxisBox> obstacles;
  if (boxes) {
    const std::size_t n = draw.index(7);
    for (std::size_t i = 0; i < n; ++i) {
      AxisBox b{draw.point(d), State(d)};
      for (int k = 0; k < d; ++k) b.upper[k] = std::min(1.0, b.lower[k] + draw.uniform(0.05, 0.3));
      obstacles.push_back(b);
    }
  }
  State start = draw.point(d), goal = draw.point(d);
  for (int tries = 0; tries < 1000 && (insideAny(obstacles, start) || insideAny(obstacles, goal) ||
                                       (goal - start).norm() < 0.3);
       ++tries) {
    start = draw.point(d);
    goal = draw.point(d);
  }
  if (insideAny(obstacles, start) || insideAny(obstacles, goal)) obstacles.clear();
  const double tolerance = draw.index(2) == 0 ? 0.0 : 0.05;
  const double eta = draw.uniform(0.05, 0.3);
  auto objective = randomObjective(draw, d, !boxes);
  std::ostringstream s;
  s << (boxes ? "boxes" : "cost-map") << " d=" << d << " obstacles=" << obstacles.size()
    << " objective=" << objective->name() << " C_min=" << objective->minStateCost()
    << " tolerance=" << tolerance << " eta=" << eta;
  description = s.str();
  std::unique_ptr<WorldGeometry> geometry;
  if (boxes) {
    geometry = std::make_unique<PointWorld>(d, std::move(obstacles),
                                            std::vector<std::vector<Eigen::Vector2d>>{}, 0.001);
  }
  return std::make_unique<Environment>(
      Environment{"random",
                  Problem{RealVectorSpace(State::Zero(d), State::Ones(d)), start,
                          std::make_unique<GoalState>(goal, tolerance), std::move(objective)},
                  eta, boxes ? "cgal" : "none", std::move(geometry)});
}

/// Every registered sampler x growth x processing, in registry order.
std::vector<PipelineSpec> everyCombination(const Registries& r) {
  std::vector<PipelineSpec> out;
  for (const std::string& sampler : r.samplers.names()) {
    for (const std::string& growth : r.growth.names()) {
      for (const std::string& processing : r.processing.names()) {
        PipelineSpec s;
        s.sampler = {sampler, {}};
        s.growth = {growth, {}};
        s.processing = {processing, {}};
        out.push_back(s);
      }
    }
  }
  return out;
}

/// The combination, with a refinement one time in five, a random goal bias and seed.
PipelineSpec randomPipeline(Draw& draw, const Registries& r, PipelineSpec s) {
  std::vector<std::string> refinements;
  for (const std::string& n : r.refinement.names()) {
    if (n != "none") refinements.push_back(n);
  }
  if (!refinements.empty() && draw.index(5) == 0) s.refinement = {draw.pick(refinements), {}};
  const std::vector<double> biases{0.0, 0.05, 0.2};
  s.goalBias = draw.pick(biases);
  s.seed = draw.bits();
  return s;
}

/// buildPlanner's modules (lesplan/core/pipeline_builder.h), built here so that the test keeps
/// a reference to the processing module for its invariants.
std::unique_ptr<Planner> buildPipeline(const Registries& r, const Environment& env,
                                       const PipelineSpec& spec, const Processing*& processing) {
  PlannerModules modules;
  modules.sampler = r.samplers.create(spec.sampler.name, spec.sampler.params);
  if (spec.goalBias != 0.0) {
    modules.sampler = std::make_unique<GoalBiasSampler>(std::move(modules.sampler), spec.goalBias);
  }
  modules.growth = r.growth.create(spec.growth.name, spec.growth.params);
  modules.processing = r.processing.create(spec.processing.name, spec.processing.params);
  processing = modules.processing.get();
  modules.collision = r.collision.create(env.defaultCollision, {}, env);
  if (spec.refinement.name != "none") modules.refinement = makeRefinement(r, spec.refinement);
  PlannerOptions options;
  options.eta = env.defaultEta;
  options.seed = spec.seed;
  return std::make_unique<Planner>(env.problem, std::move(modules), options);
}

TEST(InvariantFuzz, RandomPipelinesOnRandomProblemsKeepEveryInvariant) {
  const Registries& r = builtinRegistries();
  const std::uint64_t budget = envOr("LESPLAN_INVARIANT_ITERATIONS", testing::testBudget(20000));
  Draw draw(envOr("LESPLAN_INVARIANT_SEED", 1));
  std::uint64_t iterations = 0, violations = 0, problems = 0;
  std::set<std::string> covered;
  const std::vector<PipelineSpec> combinations = everyCombination(r);
  while (iterations < budget && violations == 0) {
    std::string description;
    const auto env = randomEnvironment(draw, description);
    // Problem k runs combination k modulo their number: every one is covered in turn.
    const PipelineSpec spec = randomPipeline(draw, r, combinations[problems % combinations.size()]);
    const std::string pipeline =
        spec.sampler.name + " + " + spec.growth.name + " + " + spec.processing.name;
    const std::string where = "problem " + std::to_string(problems) + " (" + description +
                              "), pipeline " + pipeline + " + refinement " + spec.refinement.name +
                              ", goal bias " + std::to_string(spec.goalBias) + ", seed " +
                              std::to_string(spec.seed);
    const Processing* processing = nullptr;
    const std::unique_ptr<Planner> planner = buildPipeline(r, *env, spec, processing);
    ++problems;
    covered.insert(pipeline);
    const double lowerBound = planner->view().heuristic(env->problem.start);
    const std::uint64_t n = std::min<std::uint64_t>(50 + draw.index(350), budget - iterations);
    for (std::uint64_t i = 0; i < n; ++i) {
      // As Planner::run: an optimal solution ends the problem (the informed set has no volume).
      if (planner->stats().bestCost <= lowerBound * (1.0 + 1e-12)) break;
      planner->iterate();
      ++iterations;
      const std::vector<std::string> found =
          testing::plannerInvariantViolations(*planner, *processing);
      if (!found.empty()) {
        ++violations;
        ADD_FAILURE() << where << ", iteration " << i << ": " << found.size()
                      << " violations, the first: " << found.front();
        break;
      }
    }
  }
  std::printf(
      "invariant fuzz: %llu iterations, %llu violations, %llu problems, %zu of %zu "
      "sampler x growth x processing pipelines\n",
      static_cast<unsigned long long>(iterations), static_cast<unsigned long long>(violations),
      static_cast<unsigned long long>(problems), covered.size(), combinations.size());
  EXPECT_EQ(violations, 0u);
  EXPECT_GE(iterations, budget);
  if (budget >= 20000) {
    EXPECT_EQ(covered.size(), combinations.size());
  }
}

}  // namespace
}  // namespace lesplan
