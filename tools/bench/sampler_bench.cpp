// Sampler cost on potential-6d (the paper's 6-D cost-map, eta = 1.5, analytic edge costs):
//  - per sample: les (depth 1, 2, 3, exact; analytic and numerical gradients) and relevant-region
//    against informed, all sampling repeatedly from one tree of 10,000 vertices grown by
//    rrt-sharp with informed sampling (each sampler is set up on that tree, then sampled);
//  - per iteration (sample + extend + process + update), on potential-6d, -4d and -2d, as a ratio
//    against informed measured in the same repetition: a planner with the sampler and one with
//    informed, each grown to 10,000 vertices with its own sampler (not timed), then 2,000 more
//    iterations of each timed in alternating chunks of 250; 7 repetitions from freshly grown
//    planners with seeds 1..7, reported as mean/median/stddev (counter vs_informed is the
//    ratio).
// Run:  sampler_bench --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <memory>

#include "lesplan/lesplan.h"
#include "lesplan/samplers/informed_sampler.h"
#include "lesplan/samplers/les_sampler.h"
#include "lesplan/samplers/relevant_region_sampler.h"

namespace lesplan {
namespace {

constexpr std::size_t kTreeSize = 10000;
constexpr int kTimedIterations = 2000;
constexpr int kChunk = 250;
constexpr int kRepetitions = 7;

const Registries& builtins() { return builtinRegistries(); }

const Environment& environment(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Environment>> envs;
  auto& env = envs[name];
  if (!env) env = builtins().environments.create(name, {});
  return *env;
}

const Environment& potential6d() { return environment("potential-6d"); }

std::unique_ptr<Planner> grownPlanner(const Environment& env, const std::string& sampler,
                                      const Params& params, std::uint64_t seed = 1) {
  PipelineSpec spec;
  spec.sampler = {sampler, params};
  spec.processing = {"rrt-sharp", {}};
  spec.seed = seed;
  auto planner = buildPlanner(builtins(), env, spec);
  while (planner->graph().numVertices() < kTreeSize) planner->iterate();
  return planner;
}

/// The shared tree for the per-sample benchmarks.
Planner& sharedTree() {
  static std::unique_ptr<Planner> planner = grownPlanner(potential6d(), "informed", {});
  return *planner;
}

void samplePerCall(benchmark::State& state, const std::string& name, const Params& params) {
  Planner& planner = sharedTree();
  const PlannerView view = planner.view();
  std::unique_ptr<Sampler> sampler = builtins().samplers.create(name, params);
  sampler->setup(view);
  Rng rng(42);
  State x(view.space.dimension());
  for (auto _ : state) {
    sampler->sample(view, rng, x);
    benchmark::DoNotOptimize(x.data());
  }
  CounterList counters;
  sampler->counters(counters);
  for (const auto& [k, v] : counters) {
    if (k == "les_step_success" || k == "les_step_hit_delta" || k == "les_j_evaluations" ||
        k == "les_samples" || k == "rr_samples") {
      state.counters[k] =
          benchmark::Counter(static_cast<double>(v), benchmark::Counter::kAvgIterations);
    }
  }
  state.counters["tree_vertices"] = static_cast<double>(view.graph.numVertices());
}

/// Wall time of kChunk iterations of `planner`.
double timeChunk(Planner& planner) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int k = 0; k < kChunk; ++k) planner.iterate();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// One repetition: a fresh planner with the sampler under test and a fresh informed planner, both
/// grown to kTreeSize vertices (not timed), then kTimedIterations iterations of each, timed in
/// alternating chunks of kChunk (the order flips every chunk) so that both see the same machine.
/// Reports the sampler's time per iteration (the benchmark time), informed's, and their ratio.
/// Repetition r uses seed 1 + r for both planners: the ratio over one trajectory's 2,000
/// iterations varies with the seed, so the median is taken over seeds as well as over the
/// machine's drift.
void iterationVsInformed(benchmark::State& state, const std::string& env, const std::string& name,
                         const Params& params, int& repetition) {
  const auto seed = static_cast<std::uint64_t>(1 + repetition++);
  std::unique_ptr<Planner> planner = grownPlanner(environment(env), name, params, seed);
  std::unique_ptr<Planner> informed = grownPlanner(environment(env), "informed", {}, seed);
  const std::size_t edges0 = planner->graph().numEdges();
  const std::uint64_t rewirings0 = planner->graph().rewirings();
  double mine = 0.0;
  double base = 0.0;
  for (auto _ : state) {
    for (int c = 0; c < kTimedIterations / kChunk; ++c) {
      if (c % 2 == 0) {
        mine += timeChunk(*planner);
        base += timeChunk(*informed);
      } else {
        base += timeChunk(*informed);
        mine += timeChunk(*planner);
      }
    }
    state.SetIterationTime(mine / kTimedIterations);
  }
  const double n = kTimedIterations;
  state.counters["informed_us_per_it"] = 1e6 * base / n;
  state.counters["vs_informed"] = mine / base;
  state.counters["edges_per_it"] = static_cast<double>(planner->graph().numEdges() - edges0) / n;
  state.counters["rewirings_per_it"] =
      static_cast<double>(planner->graph().rewirings() - rewirings0) / n;
}

Params les(const std::string& depth, const std::string& gradient) {
  return Params{{"depth", depth}, {"gradient", gradient}};
}

void registerAll() {
  const auto sample = [](const std::string& label, const std::string& name, Params p) {
    benchmark::RegisterBenchmark(("sample/" + label).c_str(),
                                 [name, p](benchmark::State& s) { samplePerCall(s, name, p); });
  };
  sample("informed", "informed", {});
  sample("relevant-region", "relevant-region", {});
  for (const char* gradient : {"analytic", "numeric"}) {
    for (const char* depth : {"1", "2", "3", "exact"}) {
      sample(std::string("les/") + gradient + "/depth:" + depth, "les", les(depth, gradient));
    }
  }
  const auto iteration = [](const std::string& env, const std::string& label,
                            const std::string& name, Params p) {
    auto repetition = std::make_shared<int>(0);  // this benchmark's repetitions so far
    benchmark::RegisterBenchmark(("iteration/" + env + "/" + label).c_str(),
                                 [env, name, p, repetition](benchmark::State& s) {
                                   iterationVsInformed(s, env, name, p, *repetition);
                                 })
        ->Iterations(1)
        ->UseManualTime()
        ->Repetitions(kRepetitions)
        ->ReportAggregatesOnly(true)
        ->Unit(benchmark::kMicrosecond);
  };
  for (const char* env : {"potential-6d", "potential-4d", "potential-2d"}) {
    iteration(env, "relevant-region", "relevant-region", {});
    iteration(env, "les/analytic/depth:2", "les", les("2", "analytic"));
    if (std::string(env) == "potential-6d") {
      iteration(env, "les/analytic/depth:exact", "les", les("exact", "analytic"));
      iteration(env, "les/numeric/depth:2", "les", les("2", "numeric"));
    }
  }
}

}  // namespace
}  // namespace lesplan

int main(int argc, char** argv) {
  lesplan::registerAll();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
