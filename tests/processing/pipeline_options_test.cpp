// The pipeline settings: their one declaration (PipelineOptions::paramSet()), its codecs, and
// buildPlanner() applying them (modules given as objects, the nearest-neighbour structure).
#include <gtest/gtest.h>

#include <limits>

#include "lesplan/lesplan.h"
#include "test_util.h"

namespace lesplan {
namespace {

using lesplan::testing::errorOf;

const ParamSpec& specOf(const std::string& name) {
  static const std::vector<ParamSpec> specs = PipelineOptions::paramSet().specs();
  for (const ParamSpec& s : specs) {
    if (s.name == name) return s;
  }
  throw Error("no setting " + name);
}

TEST(PipelineOptions, EachSettingIsDeclaredOnceAndReadsBackWhatItWrites) {
  const ParamSet<PipelineOptions>& set = PipelineOptions::paramSet();
  std::vector<std::string> names;
  for (const ParamSpec& s : set.specs()) names.push_back(s.name);
  EXPECT_EQ(names, (std::vector<std::string>{"goal_bias", "eta", "refine_share", "seed",
                                             "nearest_index"}));
  // The declared defaults are the struct's.
  const Params defaults = set.write(PipelineOptions{});
  for (const ParamSpec& s : set.specs()) EXPECT_EQ(s.defaultValue, defaults.values().at(s.name));
  EXPECT_EQ(std::get<std::string>(specOf("eta").defaultValue), "default");
  PipelineOptions o;
  o.goalBias = 0.2;
  o.eta = 0.1;
  o.refineShare = 0.5;
  o.seed = std::numeric_limits<std::uint64_t>::max();
  o.nearestIndex = NearestIndex::kNanoflann;
  const Params written = set.write(o);
  const PipelineOptions back = set.read(resolveParams(set.specs(), written, set.module()));
  EXPECT_EQ(back.goalBias, o.goalBias);
  EXPECT_EQ(back.eta, o.eta);  // 0.1 exactly: the codec's text reads back to the same double
  EXPECT_EQ(back.refineShare, o.refineShare);
  EXPECT_EQ(back.seed, o.seed);
  EXPECT_EQ(back.nearestIndex, o.nearestIndex);
  EXPECT_FALSE(
      set.read(resolveParams(set.specs(), {{"eta", std::string("default")}}, "x")).eta.has_value());
}

TEST(PipelineOptions, EtaAndSeedAreCheckedByTheirForms) {
  EXPECT_EQ(specOf("eta").typeSummary(), "double in (0, inf) or default");
  EXPECT_EQ(specOf("seed").typeSummary(), "integer in [0, 2^64 - 1]");
  EXPECT_EQ(specOf("nearest_index").typeSummary(), "enum {bucket-kd-tree, nanoflann, brute-force}");
  for (const char* bad : {"0", "-1", "nan", "inf", "fast", ""}) {
    const std::string e = errorOf([&] { (void)checkParamValue(specOf("eta"), std::string(bad)); });
    EXPECT_NE(e.find("parameter 'eta' must be a number in (0, inf) or default"), std::string::npos)
        << bad << ": " << e;
  }
  EXPECT_EQ(checkParamValue(specOf("eta"), 0.25), ParamValue(std::string("0.25")));
  for (const char* bad : {"-1", "18446744073709551616", "1.5", "+1", ""}) {
    EXPECT_NE(errorOf([&] {
                (void)checkParamValue(specOf("seed"), std::string(bad));
              }).find("parameter 'seed' must be an integer in [0, 18446744073709551615]"),
              std::string::npos)
        << bad;
  }
  EXPECT_NO_THROW((void)checkParamValue(specOf("seed"), std::string("18446744073709551615")));
}

/// The graph after `iterations` (states, lmc, parents) and the best cost.
std::vector<double> fingerprint(Planner& planner, std::uint64_t iterations) {
  Termination t;
  t.iterations = iterations;
  planner.run(t);
  std::vector<double> f;
  const ConnectivityGraph& g = planner.graph();
  for (std::uint32_t v = 0; v < g.numVertices(); ++v) {
    for (double x : g.state(VertexId(v))) f.push_back(x);
    f.push_back(g.lmc(VertexId(v)));
    f.push_back(static_cast<double>(g.parent(VertexId(v)).value()));
  }
  f.push_back(planner.stats().bestCost);
  return f;
}

TEST(BuildPlanner, EveryNearestIndexGivesTheSameGraph) {
  const Registries& r = builtinRegistries();
  const auto env = r.environments.create("potential-2d", {});
  auto run = [&](NearestIndex index) {
    PipelineSpec spec;
    spec.sampler = {"les", {}};
    spec.seed = 5;
    spec.nearestIndex = index;
    const auto planner = buildPlanner(r, *env, spec);
    EXPECT_EQ(planner->options().nearestIndex, index);
    return fingerprint(*planner, 600);
  };
  const std::vector<double> kd = run(NearestIndex::kBucketKdTree);
  EXPECT_EQ(kd, run(NearestIndex::kNanoflann));
  EXPECT_EQ(kd, run(NearestIndex::kBruteForce));
}

TEST(BuildPlanner, ModulesGivenAsObjectsReplaceTheNamedOnes) {
  const Registries& r = builtinRegistries();
  const auto env = r.environments.create("potential-2d", {});
  PipelineSpec byName;
  byName.sampler = {"les", {{"p_les", 0.3}}};
  byName.refinement = {"shortcut", {}};
  byName.seed = 3;
  const std::vector<double> expected = fingerprint(*buildPlanner(r, *env, byName), 400);
  PipelineSpec spec = byName;
  spec.sampler = {"uniform", {}};  // not read: the given sampler replaces it
  spec.refinement = {"none", {}};
  PlannerModules given;
  given.sampler = r.samplers.create("les", {{"p_les", 0.3}});
  given.refinement = makeRefinement(r, {"shortcut", {}});
  // The goal bias wraps the given sampler too, and the refinement runs as the named one does.
  EXPECT_EQ(fingerprint(*buildPlanner(r, *env, spec, std::move(given)), 400), expected);
}

TEST(BuildPlanner, RefusesBadSettingsAndParametersOfNoRefinement) {
  const Registries& r = builtinRegistries();
  const auto env = r.environments.create("potential-2d", {});
  const auto message = [&](const PipelineSpec& spec) {
    return errorOf([&] { (void)buildPlanner(r, *env, spec); });
  };
  PipelineSpec spec;
  spec.goalBias = 1.5;
  EXPECT_NE(message(spec).find("pipeline: parameter 'goal_bias' must be in [0, 1], got 1.5"),
            std::string::npos)
      << message(spec);
  spec = {};
  spec.refineShare = 0.0;  // checked with or without a refinement
  EXPECT_NE(message(spec).find("parameter 'refine_share' must be in (0, 1]"), std::string::npos);
  spec = {};
  spec.eta = -1.0;
  EXPECT_NE(message(spec).find("parameter 'eta'"), std::string::npos);
  spec = {};
  spec.refinement.params.set("sweeps", std::int64_t{3});  // "none" has no parameters
  EXPECT_NE(message(spec).find("unknown parameter 'sweeps'"), std::string::npos) << message(spec);
}

}  // namespace
}  // namespace lesplan
