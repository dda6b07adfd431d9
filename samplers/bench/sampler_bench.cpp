// Sampler cost on potential-6d (the paper's 6-D cost-map, eta = 1.5, analytic edge costs):
//  - per sample: les (depth 1, 2, 3, exact; analytic and numerical gradients) and relevant-region
//    against informed, all sampling repeatedly from one tree of 10,000 vertices grown by
//    rrt-sharp with informed sampling (each sampler is set up on that tree, then sampled);
//  - per iteration (sample + extend + process + update): a planner per sampler grown to 10,000
//    vertices with that sampler, then timed for 2,000 more iterations.
// Run:  sampler_bench --benchmark_min_time=0.5
#include <benchmark/benchmark.h>

#include <map>
#include <memory>

#include "lesplan/lesplan.h"
#include "lesplan/samplers/informed_sampler.h"
#include "lesplan/samplers/les_sampler.h"
#include "lesplan/samplers/relevant_region_sampler.h"

namespace lesplan {
namespace {

constexpr std::size_t kTreeSize = 10000;

const Registries& builtins() { return builtinRegistries(); }

const Environment& potential6d() {
  static std::unique_ptr<Environment> env = builtins().environments.create("potential-6d", {});
  return *env;
}

std::unique_ptr<Planner> grownPlanner(const std::string& sampler, const Params& params) {
  PipelineSpec spec;
  spec.sampler = {sampler, params};
  spec.processing = {"rrt-sharp", {}};
  spec.goalBias = 0.05;
  spec.seed = 1;
  auto planner = buildPlanner(builtins(), potential6d(), spec);
  while (planner->graph().numVertices() < kTreeSize) planner->iterate();
  return planner;
}

/// The shared tree for the per-sample benchmarks.
Planner& sharedTree() {
  static std::unique_ptr<Planner> planner = grownPlanner("informed", {});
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

void iterationPerCall(benchmark::State& state, const std::string& label, const std::string& name,
                      const Params& params) {
  static std::map<std::string, std::unique_ptr<Planner>> planners;
  auto& planner = planners[label];
  if (!planner) planner = grownPlanner(name, params);
  for (auto _ : state) planner->iterate();
  state.counters["tree_vertices"] = static_cast<double>(planner->graph().numVertices());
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
  const auto iteration = [](const std::string& label, const std::string& name, Params p) {
    benchmark::RegisterBenchmark(("iteration/" + label).c_str(), [label, name,
                                                                  p](benchmark::State& s) {
      iterationPerCall(s, label, name, p);
    })->Iterations(2000);
  };
  iteration("informed", "informed", {});
  iteration("relevant-region", "relevant-region", {});
  iteration("les/analytic/depth:2", "les", les("2", "analytic"));
  iteration("les/analytic/depth:exact", "les", les("exact", "analytic"));
  iteration("les/numeric/depth:2", "les", les("2", "numeric"));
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
