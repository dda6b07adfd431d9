// Every shipped experiment's lesplan pipelines, run under an iteration budget, against fingerprints
// recorded in tests/tools/data/shipped_experiment_fingerprints.txt: a refactoring that changes no
// behaviour leaves every graph (states, costs, parents, edges), every module counter and the
// stats the same bit for bit.
//
// Every pipeline of every shipped experiment (about half a minute). In sanitizer builds
// (LESPLAN_SANITIZED: clang at -O1, where the whole set takes many minutes) the first lesplan
// pipeline of each experiment and environment but panda-shelf (10 of the 50 runs), compared with
// the recorded lines but for the graph's fingerprint: the lines were recorded by the GCC release
// build, and clang's build gives other graph fingerprints on the potential environments (8 of the
// 10 runs) with the same best cost bit for bit, so some computation there rounds differently in
// the last bits between the two compilers. To record the fingerprints
// anew after a deliberate change of behaviour, run the release test binary with
//   LESPLAN_WRITE_FINGERPRINTS=tests/tools/data/shipped_experiment_fingerprints.txt
// in the environment.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "bench_lib/experiment_config.h"
#include "lesplan/lesplan.h"
#include "test_budget.h"

namespace lesplan {
namespace {

/// 64-bit FNV-1a over the bytes of what it is fed.
class Fnv1a {
 public:
  void add(std::uint64_t word) {
    for (int i = 0; i < 8; ++i) {
      hash_ ^= (word >> (8 * i)) & 0xffU;
      hash_ *= 1099511628211ULL;
    }
  }
  void add(double x) { add(std::bit_cast<std::uint64_t>(x)); }
  void add(const std::string& s) {
    for (char c : s) add(static_cast<std::uint64_t>(static_cast<unsigned char>(c)));
  }
  [[nodiscard]] std::uint64_t value() const { return hash_; }

 private:
  std::uint64_t hash_ = 14695981039346656037ULL;
};

/// The planner's whole observable result: graph, tree, costs, counters and stats.
std::uint64_t fingerprint(const Planner& planner) {
  Fnv1a h;
  const ConnectivityGraph& g = planner.graph();
  for (std::uint32_t i = 0; i < g.numVertices(); ++i) {
    const VertexId v(i);
    for (double x : g.state(v)) h.add(x);
    h.add(g.g(v));
    h.add(g.lmc(v));
    h.add(static_cast<std::uint64_t>(g.parent(v).value()));
    g.forEachNeighbor(v, [&](VertexId n, double c) {
      h.add(static_cast<std::uint64_t>(n.value()));
      h.add(c);
    });
  }
  const PlannerStats& s = planner.stats();
  h.add(s.iterations);
  h.add(s.rewirings);
  h.add(s.stateChecks);
  h.add(s.motionChecks);
  h.add(s.bestCost);
  h.add(s.firstSolutionIteration);
  // Counters by name: a module may list them in another order.
  CounterList counters = planner.moduleCounters();
  std::sort(counters.begin(), counters.end());
  for (const auto& [name, value] : counters) {
    h.add(name);
    h.add(static_cast<std::uint64_t>(value));
  }
  return h.value();
}

struct FingerprintRun {
  std::string key;   ///< experiment/environment/pipeline
  std::string line;  ///< key, iterations, fingerprint, best cost
};

std::uint64_t iterationsFor(const std::string& environment) {
  if (environment == "baxter-pillar") return 600;
  if (environment == "panda-shelf") return 8000;
  return 2500;
}

/// Runs trial 0 of each selected lesplan pipeline of the experiment file under an iteration budget
/// (at most `perEnvironment` pipelines per environment, the first ones listed).
std::vector<FingerprintRun> runExperiment(const std::string& file, const Registries& registries,
                                          const std::vector<std::string>& environments,
                                          const std::vector<std::string>& pipelines,
                                          std::size_t perEnvironment) {
  const bench::ExperimentConfig config =
      bench::loadExperimentFile(std::string(LESPLAN_EXPERIMENTS_DIR) + "/" + file);
  auto selected = [](const std::vector<std::string>& list, const std::string& name) {
    if (list.empty()) return true;
    for (const std::string& s : list) {
      if (s == name) return true;
    }
    return false;
  };
  std::vector<FingerprintRun> runs;
  for (const bench::EnvironmentConfig& e : config.environments) {
    if (!selected(environments, e.name)) continue;
    const auto env = registries.environments.create(e.name, e.params);
    std::size_t ran = 0;
    for (const bench::PipelineConfig& p : config.pipelines) {
      if (p.isOmpl() || !selected(pipelines, p.name)) continue;
      if (ran++ == perEnvironment) break;
      PipelineSpec spec = p.spec;
      spec.seed = config.seed;
      spec.eta = bench::resolvedEta(p, e, env->defaultEta);
      const auto planner = buildPlanner(registries, *env, spec);
      Termination t;
      t.iterations = iterationsFor(e.name);
      planner->run(t);
      std::ostringstream line;
      const std::string key = config.name + "/" + e.name + "/" + p.name;
      line << key << ' ' << t.iterations << ' ' << std::hex << fingerprint(*planner) << ' '
           << std::hexfloat << planner->stats().bestCost;
      runs.push_back({key, line.str()});
    }
  }
  return runs;
}

/// What no shipped experiment runs on a registered environment: the connect pipelines of the arm
/// sets' experiments (whose problem sets are generated, not shipped), and the lean-connect
/// pipeline docs/cli.md races VAMP with, with the arm refinement (its schedule counts motion
/// checks, so a refined run is reproducible too), on panda-shelf-spheres.
std::vector<FingerprintRun> runArmPipelines(const Registries& registries) {
  const ModuleSpec armRefinement{"reduce+partial-shortcut",
                                 Params{{"partial-shortcut.attempts", std::int64_t{1000}},
                                        {"partial-shortcut.joints", std::int64_t{0}}}};
  const auto pipeline = [&](const std::string& sampler, const std::string& growth, bool refined) {
    PipelineSpec spec;
    spec.sampler = {sampler, sampler == "les" ? Params{{"p_les", 0.5}, {"delta", 1e-4}} : Params{}};
    spec.growth = {growth, {}};
    if (refined) spec.refinement = armRefinement;
    spec.refineShare = 0.3;
    spec.seed = 1;
    return spec;
  };
  const std::vector<std::pair<std::string, PipelineSpec>> pipelines = {
      {"arm-sets/informed-connect", pipeline("informed", "connect", false)},
      {"arm-sets/les-connect", pipeline("les", "connect", false)},
      {"arm-sets/informed-connect-refined", pipeline("informed", "connect", true)},
      {"readme/lean-connect-refined", pipeline("informed", "lean-connect", true)}};
  const std::string envName = "panda-shelf-spheres";
  const auto env = registries.environments.create(envName, {});
  std::vector<FingerprintRun> runs;
  for (const auto& [name, pipelineSpec] : pipelines) {
    PipelineSpec spec = pipelineSpec;
    spec.eta = env->defaultEta;
    const auto planner = buildPlanner(registries, *env, spec);
    Termination t;
    t.iterations = iterationsFor(envName);
    planner->run(t);
    const std::size_t slash = name.find('/');
    const std::string key = name.substr(0, slash) + "/" + envName + name.substr(slash);
    std::ostringstream line;
    line << key << ' ' << t.iterations << ' ' << std::hex << fingerprint(*planner) << ' '
         << std::hexfloat << planner->stats().bestCost;
    runs.push_back({key, line.str()});
  }
  return runs;
}

std::map<std::string, std::string> recordedFingerprints() {
  std::ifstream in(LESPLAN_FINGERPRINTS_FILE);
  std::map<std::string, std::string> out;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    out[line.substr(0, line.find(' '))] = line;
  }
  return out;
}

/// The line without its third field (the graph's fingerprint).
std::string withoutFingerprint(const std::string& line) {
  std::istringstream in(line);
  std::string key, iterations, hash, cost;
  in >> key >> iterations >> hash >> cost;
  return key + ' ' + iterations + ' ' + cost;
}

void expectRecorded(const std::vector<FingerprintRun>& runs, bool compareFingerprints) {
  const auto recorded = recordedFingerprints();
  ASSERT_FALSE(recorded.empty()) << LESPLAN_FINGERPRINTS_FILE;
  for (const FingerprintRun& r : runs) {
    const auto it = recorded.find(r.key);
    ASSERT_NE(it, recorded.end()) << "no recorded fingerprint for " << r.key;
    if (compareFingerprints) {
      EXPECT_EQ(r.line, it->second);
    } else {
      EXPECT_EQ(withoutFingerprint(r.line), withoutFingerprint(it->second));
    }
  }
}

Registries builtins() {
  Registries r;
  registerBuiltins(r);
  return r;
}

TEST(ShippedExperiments, EveryPipelineGivesTheRecordedResultsBitForBit) {
  const Registries registries = builtins();
  const char* out = std::getenv("LESPLAN_WRITE_FINGERPRINTS");
  const bool write = out != nullptr && *out != '\0';
  const std::size_t perEnvironment =
      testing::kSanitizedBuild && !write ? 1 : std::numeric_limits<std::size_t>::max();
  const std::vector<std::string> environments =
      testing::kSanitizedBuild && !write ? std::vector<std::string>{"potential-2d", "potential-4d",
                                                                    "potential-6d", "baxter-pillar"}
                                         : std::vector<std::string>{};
  std::vector<FingerprintRun> runs;
  for (const char* file : {"quick.yaml", "les-paper.yaml", "ablation-les.yaml", "vs-ompl.yaml",
                           "refinement-maps.yaml"}) {
    for (FingerprintRun& r : runExperiment(file, registries, environments, {}, perEnvironment)) {
      runs.push_back(std::move(r));
    }
  }
  if (!testing::kSanitizedBuild || write) {
    for (FingerprintRun& r : runArmPipelines(registries)) runs.push_back(std::move(r));
  }
  if (write) {
    std::ofstream file(out);
    file << "# experiment/environment/pipeline iterations fingerprint best-cost (trial 0)\n";
    for (const FingerprintRun& r : runs) file << r.line << '\n';
    GTEST_SKIP() << "wrote " << runs.size() << " fingerprints to " << out;
  }
  EXPECT_EQ(runs.size(), testing::kSanitizedBuild ? 10u : recordedFingerprints().size());
  expectRecorded(runs, !testing::kSanitizedBuild);
}

}  // namespace
}  // namespace lesplan
