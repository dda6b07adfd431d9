// ompl_vs_lesplan: OMPL 1.5's RRT# against lesplan's rrt-sharp + informed on the same problems,
// in the same process, with the same time budget, seeds, range, goal bias (the pipelines'
// default) and connection rule (radius, rewire factor 1.1): iterations per second of each and
// their ratio, best cost at the end and time to first solution.
//
//   ompl_vs_lesplan [--seconds S] [--seeds N] [--env NAME]... [--no-ompl-informed]
//
// The configurations run interleaved per seed (lesplan, OMPL, OMPL+informed, then the next
// seed), so the machine's background load affects all of them alike.
// OMPL's seed is process-wide (see ompl_runner.h): later trials re-seed it; time-budgeted runs
// are not reproducible anyway.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lesplan/lesplan.h"
#include "lesplan/ompl/ompl_runner.h"

namespace {

using lesplan::ompl_backend::OmplRunResult;

struct Run {
  double iterations = 0;
  double seconds = 0;
  double finalCost = lesplan::kInfinity;
  double firstTime = lesplan::kInfinity;
  double vertices = 0;
};

struct Summary {
  std::vector<Run> runs;
  [[nodiscard]] double meanRate() const {
    double s = 0;
    for (const Run& r : runs) s += r.iterations / r.seconds;
    return runs.empty() ? 0.0 : s / static_cast<double>(runs.size());
  }
  [[nodiscard]] double mean(double Run::*field) const {
    double s = 0;
    int n = 0;
    for (const Run& r : runs) {
      if (std::isfinite(r.*field)) {
        s += r.*field;
        ++n;
      }
    }
    return n == 0 ? lesplan::kInfinity : s / n;
  }
  [[nodiscard]] int solved() const {
    int n = 0;
    for (const Run& r : runs) n += std::isfinite(r.finalCost) ? 1 : 0;
    return n;
  }
};

Run runLesplan(const lesplan::Registries& registries, const lesplan::Environment& env,
               double seconds, std::uint64_t seed) {
  lesplan::PipelineSpec spec;
  spec.sampler = {"informed", {}};
  spec.processing = {"rrt-sharp", {}};
  spec.seed = seed;
  auto planner = lesplan::buildPlanner(registries, env, spec);
  lesplan::Termination t;
  t.seconds = seconds;
  std::size_t samples = 0;
  const lesplan::PlannerStats& s = planner->run(
      t, [&samples](const lesplan::PlannerStats&) { ++samples; }, 0.05);
  return {static_cast<double>(s.iterations), s.planningTime, s.bestCost, s.firstSolutionTime,
          static_cast<double>(s.vertices)};
}

Run runOmpl(const lesplan::Registries& registries, const lesplan::Environment& env, double seconds,
            std::uint64_t seed, bool informed) {
  lesplan::ompl_backend::OmplTrialSpec spec;
  spec.planner = "RRTsharp";
  spec.seconds = seconds;
  spec.seed = seed;
  if (informed) spec.params.set("informed_sampling", true);
  const OmplRunResult r = lesplan::ompl_backend::runOmplPlanner(registries, env, spec);
  return {static_cast<double>(r.iterations.value_or(0)), r.planningTime, r.finalCost,
          r.firstSolutionTime, static_cast<double>(r.vertices)};
}

void printRun(const char* env, const char* config, std::uint64_t seed, const Run& r) {
  std::printf(
      "%-13s %-22s seed %2llu  %10.0f it  %6.2f s  %10.0f it/s  %8.0f vertices  "
      "first %7.3f s  cost %.4f\n",
      env, config, static_cast<unsigned long long>(seed), r.iterations, r.seconds,
      r.iterations / r.seconds, r.vertices, r.firstTime, r.finalCost);
  std::fflush(stdout);
}

/// The command line: --seconds S, --seeds N, --env NAME (repeatable), --no-ompl-informed.
struct Options {
  double seconds = 5.0;
  int seeds = 3;
  bool omplInformed = true;
  std::vector<std::string> envs;
};

/// The options, or nullopt (after printing the usage) for an unknown argument.
std::optional<Options> parseOptions(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--seconds" && i + 1 < argc) {
      o.seconds = std::atof(argv[++i]);
    } else if (a == "--seeds" && i + 1 < argc) {
      o.seeds = std::atoi(argv[++i]);
    } else if (a == "--env" && i + 1 < argc) {
      o.envs.emplace_back(argv[++i]);
    } else if (a == "--no-ompl-informed") {
      o.omplInformed = false;
    } else {
      std::fprintf(stderr,
                   "usage: ompl_vs_lesplan [--seconds S] [--seeds N] [--env NAME]... "
                   "[--no-ompl-informed]\n");
      return std::nullopt;
    }
  }
  if (o.envs.empty()) o.envs = {"potential-2d", "potential-6d"};
  return o;
}

using Results = std::map<std::string, std::map<std::string, Summary>>;

/// Every configuration on environment `name` for each seed, printed and added to `all`.
void runEnvironment(const lesplan::Registries& registries, const std::string& name,
                    const Options& o, Results& all) {
  const auto env = registries.environments.create(name, lesplan::Params{});
  for (int k = 0; k < o.seeds; ++k) {
    const std::uint64_t seed = static_cast<std::uint64_t>(k) + 1;
    // Rotate the order per seed so no configuration always runs first.
    std::vector<std::string> order{"lesplan rrt-sharp+inf", "ompl RRTsharp"};
    if (o.omplInformed) order.emplace_back("ompl RRTsharp+inf");
    std::rotate(order.begin(), order.begin() + (k % static_cast<int>(order.size())), order.end());
    for (const std::string& config : order) {
      Run r;
      if (config == "lesplan rrt-sharp+inf") {
        r = runLesplan(registries, *env, o.seconds, seed);
      } else {
        r = runOmpl(registries, *env, o.seconds, seed, config == "ompl RRTsharp+inf");
      }
      printRun(name.c_str(), config.c_str(), seed, r);
      all[name][config].runs.push_back(r);
    }
  }
}

void printSummary(const Results& all) {
  std::printf("\nsummary (means over seeds)\n");
  std::printf("%-13s %-22s %12s %8s %10s %10s %12s\n", "environment", "configuration", "it/s",
              "solved", "first (s)", "cost", "ratio les/x");
  for (const auto& [name, configs] : all) {
    const double les = configs.at("lesplan rrt-sharp+inf").meanRate();
    for (const auto& [config, s] : configs) {
      std::printf("%-13s %-22s %12.0f %5d/%-2zu %10.3f %10.4f %12.2f\n", name.c_str(),
                  config.c_str(), s.meanRate(), s.solved(), s.runs.size(), s.mean(&Run::firstTime),
                  s.mean(&Run::finalCost), les / s.meanRate());
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::optional<Options> o = parseOptions(argc, argv);
  if (!o) return 2;
  try {
    lesplan::Registries registries;
    lesplan::registerBuiltins(registries);
    std::printf(
        "ompl_vs_lesplan: %.1f s per run, %d seeds, same eta, goal bias %g, radius "
        "rule with rewire factor 1.1\n",
        o->seconds, o->seeds, lesplan::PipelineOptions{}.goalBias);
    Results all;
    for (const std::string& name : o->envs) runEnvironment(registries, name, *o, all);
    printSummary(all);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ompl_vs_lesplan: %s\n", e.what());
    return 1;
  }
  return 0;
}
