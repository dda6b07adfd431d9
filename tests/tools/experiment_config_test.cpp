#include "bench_lib/experiment_config.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "bench_lib/ompl_trial.h"
#include "lesplan/core/text_file.h"
#include "lesplan/lesplan.h"
#include "lesplan/robot/register_robot_environments.h"

namespace lesplan::bench {
namespace {

const Registries& testRegistries() { return builtinRegistries(); }

/// The message of the Error parseExperiment + validateExperiment throw for `yaml`.
std::string errorOf(const std::string& yaml) {
  try {
    const ExperimentConfig c = parseExperiment(yaml, "bad.yaml");
    validateExperiment(c, testRegistries());
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

constexpr const char* kGood = R"(name: t
time: 0.5
trials: 3
seed: 10
goal_bias: 0.1
environments:
  - potential-2d
  - {name: potential-4d, time: 1.5, eta: 0.7}
pipelines:
  - name: u
    sampler: uniform
  - name: inf
    sampler: {name: informed, params: {max_attempts: 50}}
    processing: rrt-sharp
    goal_bias: 0.0
    sweep: {sampler.max_attempts: [10, 20], growth.rewire_factor: [1.1, 2, 3]}
)";

TEST(ExperimentConfig, ParsesDefaultsOverridesAndSweeps) {
  const ExperimentConfig c = parseExperiment(kGood, "good.yaml");
  EXPECT_EQ(c.name, "t");
  EXPECT_EQ(c.trials, 3);
  EXPECT_EQ(c.seed, 10u);
  EXPECT_DOUBLE_EQ(c.period, 0.05);
  ASSERT_EQ(c.environments.size(), 2u);
  EXPECT_DOUBLE_EQ(c.environments[0].seconds, 0.5);
  EXPECT_DOUBLE_EQ(c.environments[1].seconds, 1.5);
  EXPECT_DOUBLE_EQ(*c.environments[1].eta, 0.7);
  ASSERT_EQ(c.pipelines.size(), 1u + 2u * 3u);
  EXPECT_EQ(c.pipelines[0].name, "u");
  EXPECT_DOUBLE_EQ(c.pipelines[0].spec.goalBias, 0.1);
  EXPECT_EQ(c.pipelines[1].name, "inf[max_attempts=10,rewire_factor=1.1]");
  EXPECT_DOUBLE_EQ(c.pipelines[1].spec.goalBias, 0.0);
  EXPECT_EQ(c.pipelines[6].name, "inf[max_attempts=20,rewire_factor=3]");
  EXPECT_NO_THROW(validateExperiment(c, testRegistries()));
}

TEST(ExperimentConfig, DefaultTrialCountIs100) {
  const ExperimentConfig c = parseExperiment(
      "name: x\ntime: 1\nenvironments: [potential-2d]\npipelines: [{sampler: uniform}]\n",
      "x.yaml");
  EXPECT_EQ(c.trials, 100);
  EXPECT_EQ(c.pipelines[0].name, "uniform");
}

TEST(ExperimentConfig, UnknownKeysNameFileLineKeyAndValidKeys) {
  const std::string e = errorOf(
      "name: x\ntime: 1\nenvironments: [potential-2d]\npipelines:\n  - name: a\n    samplr: "
      "uniform\n");
  EXPECT_NE(e.find("bad.yaml:6: key 'pipelines[].samplr': unknown key"), std::string::npos) << e;
  EXPECT_NE(e.find("valid keys: name, sampler, growth"), std::string::npos) << e;
  const std::string top =
      errorOf("name: x\ntime: 1\ntrails: 3\nenvironments: [a]\npipelines: [b]\n");
  EXPECT_NE(top.find("bad.yaml:3: key 'trails': unknown key"), std::string::npos) << top;
}

TEST(ExperimentConfig, BadValuesNameFileLineKey) {
  EXPECT_NE(
      errorOf("name: x\ntime: -1\nenvironments: [potential-2d]\npipelines: [{sampler: uniform}]\n")
          .find("bad.yaml:2: key 'time': expected a positive number, got '-1'"),
      std::string::npos);
  EXPECT_NE(errorOf("name: x\ntime: 1\ntrials: many\nenvironments: [potential-2d]\npipelines: "
                    "[{sampler: uniform}]\n")
                .find("bad.yaml:3: key 'trials': expected an integer in [1, 1000000]"),
            std::string::npos);
  EXPECT_NE(errorOf("name: x\ntime: 1\ngoal_bias: 2\nenvironments: [potential-2d]\npipelines: "
                    "[{sampler: uniform}]\n")
                .find("bad.yaml:3: key 'goal_bias'"),
            std::string::npos);
  EXPECT_NE(errorOf("name: x\ntime: 1\nenvironments: [potential-2d]\npipelines:\n  - sampler: "
                    "uniform\n    sweep: {sampler.x: []}\n")
                .find("bad.yaml:6: key 'sweep.sampler.x': expected a non-empty list"),
            std::string::npos);
  EXPECT_NE(errorOf("name: x\ntime: [1\n").find("bad.yaml:"), std::string::npos);
  EXPECT_NE(errorOf("time: 1\nenvironments: [potential-2d]\npipelines: [{sampler: uniform}]\n")
                .find("key 'name': missing"),
            std::string::npos);
}

// Every numeric key is range-checked where it is read: a period that would need more than
// kMaxProgressSamples progress samples in one trial (time / period) used to be accepted, and every
// trial then crashed allocating them; a trial count beyond an int used to wrap.
TEST(ExperimentConfig, NumericKeysAreRangeChecked) {
  const std::string tail = "environments: [potential-2d]\npipelines: [{sampler: uniform}]\n";
  const std::string period = errorOf("name: x\ntime: 1\nperiod: 1e-9\n" + tail);
  EXPECT_NE(period.find("bad.yaml:3: key 'period': 1e-09 s gives 1e+09 progress samples in a 1 s "
                        "trial (at most 100000); use a period >= 1e-05"),
            std::string::npos)
      << period;
  // An environment's own time budget counts too.
  const std::string env = errorOf(
      "name: x\ntime: 1\nperiod: 0.001\nenvironments:\n  - {name: potential-2d, time: 500}\n"
      "pipelines: [{sampler: uniform}]\n");
  EXPECT_NE(env.find("bad.yaml:5: key 'environments[].time': 500 s at a period of 0.001 s gives "
                     "500000 progress samples (at most 100000)"),
            std::string::npos)
      << env;
  EXPECT_EQ(errorOf("name: x\ntime: 1000\nperiod: 0.01\n" + tail), "no error");  // 100000
  const std::string trials = errorOf("name: x\ntime: 1\ntrials: 3000000000\n" + tail);
  EXPECT_NE(trials.find("bad.yaml:3: key 'trials': expected an integer in [1, 1000000]"),
            std::string::npos)
      << trials;
  for (const char* bad : {"time: .inf", "time: .nan", "time: 0"}) {
    EXPECT_NE(errorOf("name: x\n" + std::string(bad) + "\n" + tail), "no error") << bad;
  }
  for (const char* bad :
       {"period: -1", "period: .inf", "eta: .inf", "goal_bias: .nan", "seed: -1", "trials: 0"}) {
    EXPECT_NE(errorOf("name: x\ntime: 1\n" + std::string(bad) + "\n" + tail), "no error") << bad;
  }
}

// The base seed takes the full uint64 range, as `plan --seed` does.
TEST(ExperimentConfig, SeedTakesTheFullUint64Range) {
  const std::string tail = "environments: [potential-2d]\npipelines: [{name: a}]\n";
  const ExperimentConfig c =
      parseExperiment("name: x\ntime: 1\nseed: 18446744073709551615\n" + tail, "good.yaml");
  EXPECT_EQ(c.seed, std::numeric_limits<std::uint64_t>::max());
  const std::string over = errorOf("name: x\ntime: 1\nseed: 18446744073709551616\n" + tail);
  EXPECT_NE(over.find("bad.yaml:3: key 'seed': parameter 'seed' must be an integer in [0, "
                      "18446744073709551615], got '18446744073709551616'"),
            std::string::npos)
      << over;
  EXPECT_NE(errorOf("name: x\ntime: 1\nseed: 1.5\n" + tail).find("key 'seed'"), std::string::npos);
}

TEST(ExperimentConfig, ModulesAndParamsAreValidatedThroughTheRegistries) {
  const std::string unknown = errorOf(
      "name: x\ntime: 1\nenvironments: [potential-2d]\npipelines:\n  - name: a\n    sampler: "
      "nope\n");
  EXPECT_NE(unknown.find("bad.yaml:6: key 'pipelines[a].sampler': unknown sampler 'nope'"),
            std::string::npos)
      << unknown;
  const std::string param = errorOf(
      "name: x\ntime: 1\nenvironments: [potential-2d]\npipelines:\n  - name: a\n"
      "    sampler: {name: informed, params: {bogus: 1}}\n");
  EXPECT_NE(param.find("bad.yaml:6: key 'pipelines[a].sampler'"), std::string::npos) << param;
  EXPECT_NE(param.find("unknown parameter 'bogus'"), std::string::npos) << param;
  const std::string type = errorOf(
      "name: x\ntime: 1\nenvironments: [potential-2d]\npipelines:\n  - name: a\n"
      "    sampler: {name: informed, params: {max_attempts: lots}}\n");
  EXPECT_NE(type.find("max_attempts"), std::string::npos) << type;
  const std::string env = errorOf(
      "name: x\ntime: 1\nenvironments:\n  - potential-2d\n  - moon\npipelines: [{sampler: "
      "uniform}]\n");
  EXPECT_NE(env.find("bad.yaml:5: key 'environments[moon]': unknown environment 'moon'"),
            std::string::npos)
      << env;
}

TEST(ExperimentConfig, PipelinesTakeARefinementAsTheyTakeAGrowthModule) {
  const ExperimentConfig c = parseExperiment(R"(name: t
time: 1
environments: [potential-2d]
pipelines:
  - name: plain
  - name: r
    refinement: {name: shortcut+relax, params: {relax.sweeps: 20}}
    refine_share: 0.25
    sweep: {refinement.shortcut.attempts: [10, 30]}
)",
                                             "r.yaml");
  validateExperiment(c, testRegistries());
  ASSERT_EQ(c.pipelines.size(), 3u);
  EXPECT_EQ(c.pipelines[0].spec.refinement.name, "none");
  const PipelineConfig& r = c.pipelines[1];
  EXPECT_EQ(r.name, "r[shortcut.attempts=10]");
  EXPECT_EQ(r.spec.refinement.name, "shortcut+relax");
  EXPECT_DOUBLE_EQ(r.spec.refineShare, 0.25);
  const auto settings = pipelineSettings(r, testRegistries(), 0.4);
  const auto has = [&settings](const std::string& k, const std::string& v) {
    return std::find(settings.begin(), settings.end(), std::make_pair(k, v)) != settings.end();
  };
  EXPECT_TRUE(has("refinement", "shortcut+relax"));
  EXPECT_TRUE(has("refinement.relax.sweeps", "20"));
  EXPECT_TRUE(has("refinement.shortcut.attempts", "10"));
  EXPECT_TRUE(has("refine_share", "0.25"));
  // Without refinement the settings are what they were (no refinement keys).
  for (const auto& [k, v] : pipelineSettings(c.pipelines[0], testRegistries(), 0.4)) {
    EXPECT_EQ(k.find("refine"), std::string::npos) << k;
  }
  const std::string share = errorOf(
      "name: x\ntime: 1\nenvironments: [potential-2d]\npipelines:\n  - name: a\n"
      "    refinement: shortcut\n    refine_share: 0\n");
  EXPECT_NE(share.find("key 'pipelines[].refine_share'"), std::string::npos) << share;
  const std::string unknown = errorOf(
      "name: x\ntime: 1\nenvironments: [potential-2d]\npipelines:\n  - name: a\n"
      "    refinement: smooth\n");
  EXPECT_NE(unknown.find("bad.yaml:6: key 'pipelines[a].refinement': unknown refinement 'smooth'"),
            std::string::npos)
      << unknown;
}

// Every pipeline setting but the seed is a pipeline key, checked by its one declaration
// (PipelineOptions::paramSet()); one besides goal_bias, eta and refine_share enters the stored
// settings only when not at its default, so that the settings of other pipelines stay as they were.
TEST(ExperimentConfig, PipelinesTakeEveryPipelineSettingButTheSeed) {
  const ExperimentConfig c = parseExperiment(R"(name: t
time: 1
goal_bias: 0.2
environments: [potential-2d, {name: potential-4d, eta: default}]
pipelines:
  - name: plain
  - name: brute
    nearest_index: brute-force
    eta: 0.3
)",
                                             "n.yaml");
  validateExperiment(c, testRegistries());
  ASSERT_EQ(c.pipelines.size(), 2u);
  EXPECT_EQ(c.pipelines[0].spec.nearestIndex, NearestIndex::kBucketKdTree);
  EXPECT_EQ(c.pipelines[1].spec.nearestIndex, NearestIndex::kBruteForce);
  EXPECT_EQ(c.pipelines[1].spec.goalBias, 0.2);
  EXPECT_EQ(c.pipelines[1].spec.eta, 0.3);
  EXPECT_FALSE(c.environments[1].eta.has_value());
  const auto keys = [&](const PipelineConfig& p) {
    std::map<std::string, std::string> m;
    for (const auto& [k, v] : pipelineSettings(p, testRegistries(), 0.4)) m[k] = v;
    return m;
  };
  EXPECT_EQ(keys(c.pipelines[0]).count("nearest_index"), 0u);
  EXPECT_EQ(keys(c.pipelines[1]).at("nearest_index"), "brute-force");
  EXPECT_EQ(keys(c.pipelines[1]).at("goal_bias"), "0.2");
  const std::string bad = errorOf(
      "name: x\ntime: 1\nenvironments: [potential-2d]\npipelines:\n  - name: a\n"
      "    nearest_index: fast\n");
  EXPECT_NE(bad.find("bad.yaml:6: key 'pipelines[].nearest_index': parameter 'nearest_index' must "
                     "be one of bucket-kd-tree, nanoflann, brute-force; got 'fast'"),
            std::string::npos)
      << bad;
  const std::string seed = errorOf(
      "name: x\ntime: 1\nenvironments: [potential-2d]\npipelines:\n  - name: a\n"
      "    seed: 3\n");
  EXPECT_NE(seed.find("key 'pipelines[].seed': unknown key"), std::string::npos) << seed;
  EXPECT_NE(seed.find("refine_share, nearest_index, sweep"), std::string::npos) << seed;
}

TEST(ExperimentConfig, OmplPipelinesTakePlannerParamsAndSweeps) {
  const ExperimentConfig c = parseExperiment(R"(name: t
time: 1
environments: [potential-2d]
pipelines:
  - name: ompl:RRTsharp
  - name: ompl:RRTsharp-informed
    planner: RRTsharp
    params: {informed_sampling: true, range: 0.5}
    goal_bias: 0.1
    collision: none
  - name: ompl:BITstar
    sweep: {params.samples_per_batch: [50, 100]}
)",
                                             "o.yaml");
  ASSERT_EQ(c.pipelines.size(), 4u);
  EXPECT_TRUE(c.pipelines[0].isOmpl());
  EXPECT_EQ(c.pipelines[0].omplPlanner, "RRTsharp");
  EXPECT_EQ(c.pipelines[1].omplPlanner, "RRTsharp");
  EXPECT_EQ(std::get<std::string>(c.pipelines[1].omplParams.values().at("informed_sampling")),
            "true");
  EXPECT_DOUBLE_EQ(c.pipelines[1].spec.goalBias, 0.1);
  EXPECT_EQ(c.pipelines[1].spec.collision.name, "none");
  EXPECT_EQ(c.pipelines[2].name, "ompl:BITstar[samples_per_batch=50]");
  EXPECT_EQ(c.pipelines[3].omplPlanner, "BITstar");
  EXPECT_EQ(std::get<std::string>(c.pipelines[3].omplParams.values().at("samples_per_batch")),
            "100");

  // lesplan's module keys do not apply to OMPL pipelines; nor do lesplan sweep axes.
  const std::string sampler = errorOf(
      "name: x\ntime: 1\nenvironments: [potential-2d]\npipelines:\n  - name: ompl:RRTstar\n"
      "    sampler: les\n");
  EXPECT_NE(sampler.find("bad.yaml:6: key 'pipelines[].sampler': unknown key (valid keys: name, "
                         "planner, params"),
            std::string::npos)
      << sampler;
  const std::string sweep = errorOf(
      "name: x\ntime: 1\nenvironments: [potential-2d]\npipelines:\n  - name: ompl:RRTstar\n"
      "    sweep: {sampler.p_les: [1]}\n");
  EXPECT_NE(sweep.find("key 'sweep.sampler.p_les': expected params.PARAM"), std::string::npos)
      << sweep;
  const std::string empty =
      errorOf("name: x\ntime: 1\nenvironments: [potential-2d]\npipelines:\n  - name: 'ompl:'\n");
  EXPECT_NE(empty.find("bad.yaml:5: key 'pipelines[].name': expected ompl:PLANNER"),
            std::string::npos)
      << empty;
}

/// The experiment file at `path` as text; experiments over the generated problem sets
/// (`../problems/SCENARIO`, generated by `lesplan generate-problems`, not shipped) are pointed at
/// the shipped small sets of the same generator (tests/data/moveit/arm-sets), with every relative
/// path made absolute, so that they validate without generating anything.
std::string experimentText(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string source = path.parent_path().parent_path().string();
  auto replaceAll = [&s](const std::string& from, const std::string& to) {
    for (std::size_t at = s.find(from); at != std::string::npos;
         at = s.find(from, at + to.size())) {
      s.replace(at, from.size(), to);
    }
  };
  replaceAll("../problems/", source + "/tests/data/moveit/arm-sets/");
  replaceAll("../tests/", source + "/tests/");
  return s;
}

/// Every experiment file the project ships parses and validates: module names, parameters,
/// environments, start and goal validity, and OMPL planners with their parameters (skipped for
/// files with OMPL pipelines in a build without the backend).
TEST(ExperimentConfig, ShippedExperimentFilesValidate) {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(LESPLAN_EXPERIMENTS_DIR)) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const ExperimentConfig c = parseExperiment(experimentText(entry.path()), entry.path().string());
    const bool needsOmpl = std::any_of(c.pipelines.begin(), c.pipelines.end(),
                                       [](const PipelineConfig& p) { return p.isOmpl(); });
    if (needsOmpl && !omplBackendAvailable()) continue;
    EXPECT_NO_THROW(validateExperiment(c, testRegistries()));
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

TEST(ExperimentConfig, HashIgnoresTrialCountAndPipelines) {
  ExperimentConfig a = parseExperiment(kGood, "good.yaml");
  ExperimentConfig b = a;
  b.trials = 50;
  b.pipelines.pop_back();
  const Registries& r = testRegistries();
  EXPECT_EQ(configHash(resolvedConfigJson(a, a.environments[0], r)),
            configHash(resolvedConfigJson(b, b.environments[0], r)));
  b.environments[0].seconds = 2.0;
  EXPECT_NE(configHash(resolvedConfigJson(a, a.environments[0], r)),
            configHash(resolvedConfigJson(b, b.environments[0], r)));
}

// The identity of a robot environment lists every file creating it reads, with the FNV-1a hash
// of each file's bytes (computed here from the files themselves), relative to the experiment
// file's folder: the environment file, the URDF, the allowed-collision file and the scene.
TEST(ExperimentConfig, IdentityCoversTheContentsOfEveryFileRead) {
  const std::string data = robotDataDirectory();
  ExperimentConfig c = parseExperiment(
      "name: id\ntime: 1\nenvironments: [panda-shelf]\npipelines:\n  - {name: u, sampler: "
      "uniform}\n",
      data + "/experiment.yaml");
  const ExperimentIdentity id = experimentIdentity(c, c.environments[0], testRegistries());
  const nlohmann::json files = nlohmann::json::parse(id.config).at("files");
  for (const char* f : {"panda-shelf.yaml", "panda.urdf", "panda-acm.yaml", "shelf.yaml"}) {
    ASSERT_TRUE(files.contains(f)) << f << " not in " << files.dump();
    EXPECT_EQ(files[f], fnv1aHex(readTextFile(data + "/" + f, "file"))) << f;
  }
  EXPECT_EQ(id.hash, configHash(id.config));
  ASSERT_NE(id.environment, nullptr);
  EXPECT_EQ(id.environment->problem.space.dimension(), 7);
  // Without files (a built-in cost-map), the identity is the settings alone, as before.
  ExperimentConfig p = parseExperiment(kGood, "good.yaml");
  EXPECT_EQ(experimentIdentity(p, p.environments[0], testRegistries()).config,
            resolvedConfigJson(p, p.environments[0], testRegistries()));
}

// An experiment file named without a folder ("experiment.yaml", as `lesplan bench
// experiment.yaml` in its folder gives it) is in the working directory: its files are relative
// to that.
TEST(ExperimentConfig, IdentityOfAnExperimentFileNamedWithoutAFolder) {
  ExperimentConfig c = parseExperiment(
      "name: id\ntime: 1\nenvironments: [panda-shelf]\npipelines:\n  - {name: u, sampler: "
      "uniform}\n",
      "experiment.yaml");
  const ExperimentIdentity id = experimentIdentity(c, c.environments[0], testRegistries());
  const nlohmann::json files = nlohmann::json::parse(id.config).at("files");
  EXPECT_EQ(files.size(), 4u) << files.dump();
}

// compareIdentities: equal settings with a file of other contents names the file; a stored text
// without files is the same experiment from before files were part of it; other settings are
// another experiment.
TEST(ExperimentConfig, CompareIdentitiesNamesTheChangedFile) {
  using Kind = IdentityMatch::Kind;
  const std::string a = R"({"files":{"a.urdf":"01","s.yaml":"02"},"seed":1})";
  EXPECT_EQ(compareIdentities(a, a).kind, Kind::kSame);
  const IdentityMatch m =
      compareIdentities(a, R"({"files":{"a.urdf":"01","s.yaml":"03"},"seed":1})");
  EXPECT_EQ(m.kind, Kind::kChangedFile);
  EXPECT_EQ(m.file, "s.yaml");
  EXPECT_EQ(compareIdentities(a, R"({"files":{"a.urdf":"01"},"seed":1})").file, "s.yaml");
  EXPECT_EQ(compareIdentities(R"({"files":{"a.urdf":"01"},"seed":1})", a).file, "s.yaml");
  EXPECT_EQ(compareIdentities(R"({"seed":1})", a).kind, Kind::kWithoutFiles);
  EXPECT_EQ(compareIdentities(a, R"({"files":{"a.urdf":"01","s.yaml":"02"},"seed":2})").kind,
            Kind::kOther);
}

}  // namespace
}  // namespace lesplan::bench
