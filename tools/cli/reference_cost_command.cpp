// `lesplan reference-cost ENV`: an upper bound of the optimal cost of an environment's problem
// (bench_lib/reference_cost_search.h), printed per run and overall; the best path as CSV.
#include <cmath>
#include <cstdio>
#include <numeric>

#include "bench_lib/csv_text.h"
#include "bench_lib/reference_cost_search.h"
#include "bench_lib/write_file_atomically.h"
#include "cli_common.h"

namespace lesplan::cli {
namespace {

struct ReferenceCostOptions {
  std::string env;
  std::string envFile;
  bench::ReferenceSearchOptions search;
  std::uint64_t seeds = 4;
  std::uint64_t firstSeed = 1;
  std::string out;
  bool iterationsGiven = false;
};

void runReferenceCost(ReferenceCostOptions o) {
  if (o.seeds == 0) throw Error("--seeds must be at least 1");
  if (o.firstSeed > UINT64_MAX - o.seeds) throw Error("--first-seed + --seeds overflows");
  o.search.seeds.resize(o.seeds);
  std::iota(o.search.seeds.begin(), o.search.seeds.end(), o.firstSeed);
  if (o.search.seconds > 0.0 && o.iterationsGiven) {
    throw Error("--time and --iterations both give the budget: give one of them");
  }
  if (o.search.seconds > 0.0) o.search.iterations = 0;
  const std::unique_ptr<Environment> env = makeEnvironment(o.env, o.envFile, {});
  std::printf("%-16s %-9s %6s %14s %14s %14s %9s\n", "sampler", "rule", "seed", "planner cost",
              "relaxed cost", "polished cost", "waypoints");
  const bench::ReferenceSearchResult result =
      bench::searchReferenceCost(registries(), *env, o.search, [](const bench::ReferenceRun& r) {
        std::printf("%-16s %-9s %6llu %14.6f %14.6f %14.6f %9zu\n", r.sampler.c_str(),
                    r.rule.c_str(), static_cast<unsigned long long>(r.seed), r.plannerCost,
                    r.relaxedCost, r.polishedCost, r.waypoints);
        std::fflush(stdout);
      });
  if (result.bestPath.empty()) throw Error("reference-cost: no run found a solution");
  const bench::ReferenceRun& best = result.runs[result.bestRun];
  std::printf("reference cost of %s: %.6f (%s, near=%s, seed %llu, %zu waypoints)\n",
              env->name.c_str(), result.bestCost, best.sampler.c_str(), best.rule.c_str(),
              static_cast<unsigned long long>(best.seed), best.waypoints);
  if (!o.out.empty()) {
    bench::writeFileAtomically(o.out, bench::pathCsv(env->coordinateNames(), result.bestPath));
    std::printf("wrote %s\n", o.out.c_str());
  }
}

}  // namespace

void addReferenceCostCommand(CLI::App& app) {
  auto o = std::make_shared<ReferenceCostOptions>();
  auto* cmd = app.add_subcommand(
      "reference-cost",
      "an upper bound of the optimal cost: planner runs over seeds, samplers and near-set "
      "rules, each best path relaxed under the exact cost (more waypoints until the cost "
      "stops falling); prints the cheapest");
  cmd->add_option("env", o->env, "registered environment (see `lesplan list`)");
  cmd->add_option("--env-file", o->envFile, "environment defined in a YAML file");
  cmd->add_option("--samplers", o->search.samplers, "samplers (comma-separated)")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--rules", o->search.rules,
                  "near-set rules of extend (comma-separated): radius, k, k-ompl, complete")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--seeds", o->seeds, "number of seeds per sampler and rule")
      ->capture_default_str()
      ->check(unsignedAtLeast(1));
  cmd->add_option("--first-seed", o->firstSeed, "the seeds are first-seed, first-seed + 1, ...")
      ->capture_default_str()
      ->check(unsignedAtLeast(0));
  auto* iterations = cmd->add_option("--iterations", o->search.iterations,
                                     "iteration budget per run (reproducible; the default)")
                         ->capture_default_str()
                         ->check(unsignedAtLeast(1));
  cmd->add_option("--time", o->search.seconds, "time budget per run in seconds, instead")
      ->check(realIn(0.0, kMaxFlagMagnitude, true));
  cmd->add_option("--refinement", o->search.refinement,
                  "the planners' refinement during the runs (none keeps runs reproducible)")
      ->capture_default_str();
  cmd->add_option("--tolerance", o->search.tolerance,
                  "stop adding waypoints when a doubling lowers the cost by less than this "
                  "fraction")
      ->capture_default_str()
      ->check(realIn(0.0, 1.0, false));
  cmd->add_option("--max-waypoints", o->search.maxWaypoints, "upper bound on the path's states")
      ->capture_default_str()
      ->check(integerIn(2, 1000000));
  cmd->add_option("--finalists", o->search.finalists,
                  "the number of runs (cheapest after the first relaxation) refined further")
      ->capture_default_str()
      ->check(integerIn(1, 1000000));
  cmd->add_option("-o,--out", o->out, "write the best path as CSV to this file");
  cmd->callback([o, iterations] {
    o->iterationsGiven = iterations->count() > 0;
    if (o->env.empty() && o->envFile.empty()) throw Error("reference-cost: name an environment");
    if (!o->env.empty() && !o->envFile.empty())
      throw Error("reference-cost: an environment name and --env-file: give one of them");
    runReferenceCost(*o);
  });
}

}  // namespace lesplan::cli
