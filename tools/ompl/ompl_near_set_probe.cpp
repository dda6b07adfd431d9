// ompl_near_set_probe: OMPL 1.5's RRT# on a lesplan environment (through tools/ompl's adapter),
// stopped every few iterations to read its internals: the near-set radius r and size k it uses
// (rrg_r_, rrg_k_), the mean size of the vertices' neighbour lists, the goal vertices and their
// neighbour lists, the vertices within r of the goal, the vertices whose parent changed since the
// last stop (rewirings), the informed measure against the space's, and the best cost.
//
//   ompl_near_set_probe [--env NAME] [--iterations N] [--stops K] [--seed S]
//                       [--k-nearest 0|1] [--informed 0|1] [--rewire-factor F]
//
// Iteration budgets (not time), so a run is reproducible for a seed.
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>

#include "lesplan/lesplan.h"
#include "lesplan/ompl/ompl_adapter.h"

namespace {

namespace ob = ::ompl::base;
namespace og = ::ompl::geometric;

/// RRT# with read access to the members the probe prints.
class ProbedRRTsharp final : public og::RRTsharp {
 public:
  using og::RRTsharp::RRTsharp;
  /// Each vertex's parent at the previous stop.
  using ParentMap = std::map<const Motion*, const Motion*>;

  [[nodiscard]] unsigned iterations() const { return iterations_; }

  /// One line of figures; `parents` holds each vertex's parent at the previous stop.
  void print(const ob::State* goal, ParentMap& parents) const {
    std::vector<Motion*> motions;
    nn_->list(motions);
    double neighbours = 0.0;
    std::size_t changed = 0, nearGoal = 0;
    for (const Motion* m : motions) {
      neighbours += static_cast<double>(m->nbh.size());
      const auto it = parents.find(m);
      if (it != parents.end() && it->second != m->parent) ++changed;
      parents[m] = m->parent;
      if (si_->distance(m->state, goal) <= rrg_r_) ++nearGoal;
    }
    const double n = static_cast<double>(motions.size());
    std::size_t goalNeighbours = 0;
    for (const Motion* g : goalMotions_) goalNeighbours += g->nbh.size();
    const double measure = si_->getSpaceMeasure();
    const double informed =
        infSampler_ && opt_->isFinite(bestCost_) ? infSampler_->getInformedMeasure(bestCost_) : 0.0;
    std::printf("%10u %8zu %8.4f %6u %10.3f %6zu %10zu %10zu %10zu %12.4g %10.4f\n", iterations_,
                motions.size(), rrg_r_, rrg_k_, neighbours / n, goalMotions_.size(), goalNeighbours,
                nearGoal, changed, informed / measure, bestCost_.value());
  }
};

struct Args {
  std::string env = "potential-4d";
  unsigned iterations = 50000;
  unsigned stops = 10;
  unsigned seed = 1;
  bool kNearest = false;
  bool informed = true;
  double rewireFactor = 1.1;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    const char* v = argv[i + 1];
    if (key == "--env") {
      a.env = v;
    } else if (key == "--iterations") {
      a.iterations = static_cast<unsigned>(std::strtoul(v, nullptr, 10));
    } else if (key == "--stops") {
      a.stops = static_cast<unsigned>(std::strtoul(v, nullptr, 10));
    } else if (key == "--seed") {
      a.seed = static_cast<unsigned>(std::strtoul(v, nullptr, 10));
    } else if (key == "--k-nearest") {
      a.kNearest = std::strcmp(v, "1") == 0;
    } else if (key == "--informed") {
      a.informed = std::strcmp(v, "1") == 0;
    } else if (key == "--rewire-factor") {
      a.rewireFactor = std::strtod(v, nullptr);
    } else {
      throw lesplan::Error("unknown option '" + key + "'");
    }
  }
  if (a.stops == 0 || a.iterations == 0) throw lesplan::Error("--iterations and --stops >= 1");
  return a;
}

void probe(const Args& a) {
  const lesplan::Registries& registries = lesplan::builtinRegistries();
  const auto env = registries.environments.create(a.env, {});
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN);
  ::ompl::RNG::setSeed(a.seed);
  lesplan::ompl_backend::OmplAdapter adapter(
      *env, registries.collision.create(env->defaultCollision, {}, *env));
  auto planner = std::make_shared<ProbedRRTsharp>(adapter.spaceInformation());
  planner->setProblemDefinition(adapter.problemDefinition());
  planner->setRange(env->defaultEta);
  planner->setGoalBias(lesplan::PipelineOptions{}.goalBias);
  planner->setKNearest(a.kNearest);
  planner->setRewireFactor(a.rewireFactor);
  planner->setInformedSampling(a.informed);
  planner->setup();
  ob::ScopedState<> goal(adapter.spaceInformation());
  adapter.toOmpl(env->problem.goal->representative(), goal.get());
  std::printf("%s: RRT#, range %g, use_k_nearest %d, rewire_factor %g, informed %d, seed %u\n",
              a.env.c_str(), env->defaultEta, a.kNearest ? 1 : 0, a.rewireFactor,
              a.informed ? 1 : 0, a.seed);
  std::printf("%10s %8s %8s %6s %10s %6s %10s %10s %10s %12s %10s\n", "iteration", "vertices", "r",
              "k", "mean|nbh|", "goals", "goal|nbh|", "within_r", "reparented", "inf/space",
              "best");
  ProbedRRTsharp::ParentMap parents;
  for (unsigned stop = 1; stop <= a.stops; ++stop) {
    const unsigned target =
        static_cast<unsigned>(static_cast<unsigned long long>(a.iterations) * stop / a.stops);
    const ob::PlannerTerminationCondition ptc([&] { return planner->iterations() >= target; });
    planner->solve(ptc);
    planner->print(goal.get(), parents);
  }
}

}  // namespace

int main(int argc, char** argv) {
  try {
    probe(parse(argc, argv));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ompl_near_set_probe: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
