// Every registered sampler (and the out-of-tree plugin) passes the conformance suite; the plugin
// plans through the registry like a built-in sampler.
#include "lesplan/testing/sampler_conformance.h"

#include "lesplan/lesplan.h"

namespace lesplan::testing {
namespace {

/// The built-in registries plus the example plugin, loaded once per process.
Registries& registries() {
  static Registries r = [] {
    Registries x;
    registerBuiltins(x);
    loadPlugin(LESPLAN_EXAMPLE_PLUGIN, x);
    return x;
  }();
  return r;
}

TEST(SamplerPlugin, LoadsAndPlansThroughTheRegistry) {
  Registries& r = registries();
  ASSERT_TRUE(r.samplers.contains("example-path-ball"));
  EXPECT_THROW((void)r.samplers.create("example-path-ball", {{"probability", 2.0}}), Error);
  auto env = r.environments.create("potential-2d", {});
  PipelineSpec spec;
  spec.sampler = {"example-path-ball", {{"probability", 0.5}}};
  spec.seed = 4;
  auto planner = buildPlanner(r, *env, spec);
  Termination t;
  t.iterations = 3000;
  planner->run(t);
  EXPECT_TRUE(planner->stats().bestCost < kInfinity);
  std::int64_t pathSamples = -1;
  for (const auto& [k, v] : planner->moduleCounters()) {
    if (k == "path_ball_samples") pathSamples = v;
  }
  EXPECT_GT(pathSamples, 100);
  Registries other;
  EXPECT_THROW(loadPlugin("/nonexistent/plugin.so", other), Error);
}

}  // namespace
}  // namespace lesplan::testing

/// The registries the conformance cases are created from.
const lesplan::Registries& conformanceRegistries() { return lesplan::testing::registries(); }

using lesplan::testing::SamplerCase;

LESPLAN_SAMPLER_CONFORMANCE(
    Registered, conformanceRegistries, SamplerCase{"uniform"}, SamplerCase{"informed"},
    SamplerCase{"informed", {{"uninformed", std::string("halton")}}},
    SamplerCase{"relevant-region"}, SamplerCase{"les"},
    SamplerCase{"les", {{"depth", std::string("exact")}, {"gradient", std::string("numeric")}}},
    SamplerCase{"les", {{"depth", std::string("3")}, {"children_subset", std::string("all")}}},
    SamplerCase{
        "les",
        {{"children_subset", std::string("bernoulli")}, {"gamma_rel_form", std::string("stable")}}},
    SamplerCase{"example-path-ball", {}, "plugin_example_path_ball"},
    SamplerCase{"example-path-ball", {{"probability", 0.9}, {"radius_factor", 0.5}}})
