#include "bench_lib/experiment_config.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string_view>

#include "bench_lib/ompl_trial.h"
#include "lesplan/core/nearest_name.h"
#include "lesplan/core/text_file.h"
#include "lesplan/environments/yaml_reader.h"
#include "lesplan/robot/moveit_environment.h"

namespace lesplan::bench {
namespace {

/// The reader of experiment file `file`: messages "FILE:LINE: key 'KEY': problem".
YamlReader contextOf(const std::string& file) {
  return YamlReader(file, YamlReader::KeyStyle::kQuoted);
}

[[nodiscard]] double positiveDouble(const YamlReader& ctx, const YAML::Node& node,
                                    const std::string& key) {
  const std::string s = ctx.readScalar(node, key);
  const std::optional<double> v = YamlReader::toNumber(node);
  if (!v || *v <= 0.0) ctx.fail(node, key, "expected a positive number, got '" + s + "'");
  return *v;
}

/// The pipeline setting `name` (PipelineOptions::paramSet(), its one declaration) at `node` (key
/// path `key`), checked and written into `into`.
void readSetting(const YamlReader& ctx, const YAML::Node& node, const std::string& name,
                 const std::string& key, PipelineOptions& into) {
  const std::string text = ctx.readScalar(node, key);
  const ParamSet<PipelineOptions>& settings = PipelineOptions::paramSet();
  for (const ParamSpec& spec : settings.specs()) {
    if (spec.name != name) continue;
    try {
      into = settings.read(Params{{name, checkParamValue(spec, text)}}, into);
    } catch (const Error& e) {
      ctx.fail(node, key, e.what());
    }
    return;
  }
  ctx.fail(node, key, "not a pipeline setting");
}

/// The names of the pipeline settings an experiment's pipelines take: every one of
/// PipelineOptions but the seed (a trial's seed is the experiment's seed + its index).
std::vector<std::string> pipelineSettingNames() {
  std::vector<std::string> names;
  for (const ParamSpec& spec : PipelineOptions::paramSet().specs()) {
    if (spec.name != "seed") names.push_back(spec.name);
  }
  return names;
}

[[nodiscard]] std::int64_t integer(const YamlReader& ctx, const YAML::Node& node,
                                   const std::string& key, std::int64_t min,
                                   std::int64_t max = std::numeric_limits<std::int64_t>::max()) {
  const std::string s = ctx.readScalar(node, key);
  const std::optional<std::int64_t> v = YamlReader::toInteger(node);
  if (!v || *v < min || *v > max) {
    const std::string range = max == std::numeric_limits<std::int64_t>::max()
                                  ? ">= " + std::to_string(min)
                                  : "in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
    ctx.fail(node, key, "expected an integer " + range + ", got '" + s + "'");
  }
  return *v;
}

std::string formatG(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// An environment's own time budget at the experiment's period: at most kMaxProgressSamples.
void checkEnvironmentSamples(const YamlReader& ctx, const YAML::Node& time, double seconds,
                             double period) {
  const double samples = seconds / period;
  if (samples <= kMaxProgressSamples) return;
  ctx.fail(time, "environments[].time",
           formatG(seconds) + " s at a period of " + formatG(period) + " s gives " +
               formatG(samples) + " progress samples (at most " + formatG(kMaxProgressSamples) +
               ")");
}

/// The top-level time budget at the period: at most kMaxProgressSamples (reported at `period`
/// when the file sets it, else at `time`).
void checkSamples(const YamlReader& ctx, const YAML::Node& root, const ExperimentConfig& c) {
  const double samples = c.seconds / c.period;
  if (samples <= kMaxProgressSamples) return;
  const std::string limit = " progress samples in a " + formatG(c.seconds) + " s trial (at most " +
                            formatG(kMaxProgressSamples) +
                            "); use a period >= " + formatG(c.seconds / kMaxProgressSamples);
  if (root["period"]) {
    ctx.fail(root["period"], "period", formatG(c.period) + " s gives " + formatG(samples) + limit);
  }
  ctx.fail(
      root["time"], "time",
      "at the default period of " + formatG(c.period) + " s gives " + formatG(samples) + limit);
}

Params parseParams(const YamlReader& ctx, const YAML::Node& node, const std::string& key) {
  if (!node.IsMap()) ctx.fail(node, key, "expected a mapping of parameter names to values");
  Params params;
  for (const auto& item : node) {
    const std::string name = item.first.as<std::string>();
    // Kept as strings: resolveParams() converts them to the declared types.
    params.set(name, ctx.readScalar(item.second, key + "." + name));
  }
  return params;
}

/// `sampler: informed` or `sampler: {name: informed, params: {...}}`.
ModuleSpec parseModule(const YamlReader& ctx, const YAML::Node& node, const std::string& key) {
  if (node.IsScalar()) return {node.Scalar(), {}};
  ctx.checkKeys(node, key, {"name", "params"});
  if (!node["name"]) ctx.fail(node, key + ".name", "missing (the module's registered name)");
  ModuleSpec m{ctx.readScalar(node["name"], key + ".name"), {}};
  if (node["params"]) m.params = parseParams(ctx, node["params"], key + ".params");
  return m;
}

/// The problems of `problem_set: DIR` (relative to the experiment file), each an environment
/// SET/NNNN of the `moveit-problem` kind.
std::vector<EnvironmentConfig> expandProblemSet(const YamlReader& ctx, const YAML::Node& node,
                                                const EnvironmentConfig& set,
                                                const std::filesystem::path& dir) {
  auto path = [&](const char* key) {
    const std::filesystem::path p(ctx.readString(ctx.require(node, "environments[]", key),
                                                 std::string("environments[].") + key));
    return (p.is_relative() ? dir / p : p).lexically_normal().string();
  };
  const std::string moveit = path("moveit");
  std::size_t maxProblems = 0;
  if (node["max_problems"]) {
    const std::int64_t n = ctx.readInt(node["max_problems"], "environments[].max_problems");
    if (n < 1) ctx.fail(node["max_problems"], "environments[].max_problems", "must be >= 1");
    maxProblems = static_cast<std::size_t>(n);
  }
  std::vector<EnvironmentConfig> out;
  try {
    for (const MoveItProblemFiles& p : listProblemSet(path("problem_set"), maxProblems)) {
      EnvironmentConfig e = set;
      e.name = set.name + "/" + p.id;
      e.module = "moveit-problem";
      e.problemSet = set.name;
      e.problemId = p.id;
      e.params =
          Params{{"file", moveit}, {"scene", p.scene}, {"request", p.request}, {"name", e.name}};
      out.push_back(std::move(e));
    }
  } catch (const Error& err) {
    ctx.fail(node["problem_set"], "environments[].problem_set", err.what());
  }
  return out;
}

/// `iterations: N`: a trial's iteration budget, N >= 1.
std::uint64_t iterationBudget(const YamlReader& ctx, const YAML::Node& node,
                              const std::string& key) {
  return static_cast<std::uint64_t>(integer(ctx, node, key, 1));
}

std::vector<EnvironmentConfig> parseEnvironment(const YamlReader& ctx, const YAML::Node& node,
                                                const ExperimentConfig& c,
                                                const PipelineOptions& top,
                                                const std::filesystem::path& dir) {
  EnvironmentConfig env;
  env.line = node.Mark().line + 1;
  env.seconds = c.seconds;
  env.iterations = c.iterations;
  env.eta = top.eta;
  if (node.IsScalar()) {
    env.name = node.Scalar();
    return {env};
  }
  ctx.checkKeys(
      node, "environments[]",
      {"name", "params", "time", "iterations", "eta", "problem_set", "moveit", "max_problems"});
  env.name = ctx.readScalar(ctx.require(node, "environments[]", "name"), "environments[].name");
  if (node["time"]) {
    env.seconds = positiveDouble(ctx, node["time"], "environments[].time");
    checkEnvironmentSamples(ctx, node["time"], env.seconds, c.period);
  }
  if (node["iterations"])
    env.iterations = iterationBudget(ctx, node["iterations"], "environments[].iterations");
  if (node["eta"]) {
    PipelineOptions options;
    readSetting(ctx, node["eta"], "eta", "environments[].eta", options);
    env.eta = options.eta;
  }
  if (node["problem_set"]) {
    if (node["params"]) ctx.fail(node["params"], "environments[].params", "not with problem_set");
    return expandProblemSet(ctx, node, env, dir);
  }
  for (const char* key : {"moveit", "max_problems"}) {
    if (node[key]) ctx.fail(node[key], std::string("environments[].") + key, "needs problem_set");
  }
  if (node["params"]) env.params = parseParams(ctx, node["params"], "environments[].params");
  return {env};
}

ModuleSpec& moduleOf(PipelineSpec& spec, int index) {
  switch (index) {
    case 0:
      return spec.sampler;
    case 1:
      return spec.growth;
    case 2:
      return spec.processing;
    case 3:
      return spec.collision;
    default:
      return spec.refinement;
  }
}

constexpr int kModuleCount = 5;
constexpr const char* kModuleKeys[kModuleCount] = {"sampler", "growth", "processing", "collision",
                                                   "refinement"};

struct SweepAxis {
  int module;
  std::string param;
  std::vector<std::string> values;
};

/// The sweep axis of an OMPL pipeline's `params` (a pseudo module index).
constexpr int kOmplParamsAxis = kModuleCount;

std::vector<SweepAxis> parseSweep(const YamlReader& ctx, const YAML::Node& node, bool ompl) {
  if (!node.IsMap()) ctx.fail(node, "sweep", "expected a mapping 'module.param: [values]'");
  std::vector<SweepAxis> axes;
  for (const auto& item : node) {
    const std::string key = item.first.as<std::string>();
    const auto dot = key.find('.');
    int module = -1;
    for (int m = 0; m < kModuleCount && dot != std::string::npos && !ompl; ++m) {
      if (key.substr(0, dot) == kModuleKeys[m]) module = m;
    }
    if (ompl && dot != std::string::npos && key.substr(0, dot) == "params") {
      module = kOmplParamsAxis;
    }
    if (module < 0 || dot + 1 >= key.size()) {
      const std::string prefix = key.substr(0, dot);
      ctx.fail(item.first, "sweep." + key,
               ompl ? "expected params.PARAM (an OMPL pipeline sweeps its OMPL parameters)" +
                          didYouMean(prefix, {"params"})
                    : "expected MODULE.PARAM with MODULE one of sampler, growth, processing, "
                      "collision, refinement" +
                          didYouMean(prefix, {std::begin(kModuleKeys), std::end(kModuleKeys)}));
    }
    SweepAxis axis{module, key.substr(dot + 1), {}};
    const YAML::Node& values = item.second;
    if (!values.IsSequence() || values.size() == 0) {
      ctx.fail(values, "sweep." + key, "expected a non-empty list of values");
    }
    for (const auto& v : values) axis.values.push_back(ctx.readScalar(v, "sweep." + key));
    axes.push_back(std::move(axis));
  }
  return axes;
}

/// a x b, or UINT64_MAX when it overflows.
std::uint64_t saturatingProduct(std::uint64_t a, std::uint64_t b) {
  std::uint64_t out = 0;
  return __builtin_mul_overflow(a, b, &out) ? UINT64_MAX : out;
}

/// Throws (at the sweep) unless its variants (the product of its axes' sizes) and the `have`
/// pipelines before it are at most kMaxPipelines; before any variant is made.
void checkSweepSize(const YamlReader& ctx, const YAML::Node& sweep,
                    const std::vector<SweepAxis>& axes, std::size_t have) {
  std::uint64_t variants = 1;
  std::string sizes;
  for (const SweepAxis& axis : axes) {
    variants = saturatingProduct(variants, axis.values.size());
    sizes += (sizes.empty() ? "" : " x ") + std::to_string(axis.values.size());
  }
  if (variants <= kMaxPipelines - std::min<std::uint64_t>(have, kMaxPipelines)) return;
  ctx.fail(sweep, "sweep",
           "expands to " + sizes + " = " +
               (variants == UINT64_MAX ? "2^64 or more" : std::to_string(variants)) + " pipelines" +
               (have > 0 ? ", with " + std::to_string(have) + " before it" : "") + "; at most " +
               std::to_string(kMaxPipelines) + " pipelines per experiment");
}

/// The cartesian product of the sweep axes over the base pipeline.
std::vector<PipelineConfig> expandSweep(const PipelineConfig& base,
                                        const std::vector<SweepAxis>& axes) {
  std::vector<PipelineConfig> out{base};
  for (const SweepAxis& axis : axes) {
    std::vector<PipelineConfig> next;
    for (const PipelineConfig& p : out) {
      for (const std::string& value : axis.values) {
        PipelineConfig q = p;
        if (axis.module == kOmplParamsAxis) {
          q.omplParams.set(axis.param, value);
        } else {
          moduleOf(q.spec, axis.module).params.set(axis.param, value);
        }
        const bool first = q.name.find('[') == std::string::npos;
        if (!first) q.name.pop_back();
        q.name += (first ? "[" : ",") + axis.param + "=" + value + "]";
        next.push_back(std::move(q));
      }
    }
    out = std::move(next);
  }
  return out;
}

constexpr std::string_view kOmplPrefix = "ompl:";

bool isOmplName(const std::string& name) { return name.rfind(kOmplPrefix, 0) == 0; }

/// `- name: ompl:PLANNER` with optional planner, params, collision, goal_bias, eta, sweep.
std::vector<PipelineConfig> parseOmplPipeline(const YamlReader& ctx, const YAML::Node& node,
                                              const PipelineOptions& top, std::size_t have) {
  ctx.checkKeys(node, "pipelines[]",
                {"name", "planner", "params", "collision", "goal_bias", "eta", "sweep"});
  PipelineConfig p;
  p.line = node.Mark().line + 1;
  for (int& line : p.moduleLines) line = p.line;
  p.spec.goalBias = top.goalBias;
  p.name = ctx.readScalar(node["name"], "pipelines[].name");
  if (p.name.size() == kOmplPrefix.size() || p.name.find_first_of(" \t\n;|") != std::string::npos) {
    ctx.fail(node["name"], "pipelines[].name",
             "expected ompl:PLANNER without spaces, ';' or '|', got '" + p.name + "'");
  }
  p.omplPlanner = node["planner"] ? ctx.readScalar(node["planner"], "pipelines[].planner")
                                  : p.name.substr(kOmplPrefix.size());
  if (p.omplPlanner.empty()) ctx.fail(node["planner"], "pipelines[].planner", "empty");
  if (node["params"]) p.omplParams = parseParams(ctx, node["params"], "pipelines[].params");
  if (const YAML::Node n = node["collision"]) {
    p.spec.collision = parseModule(ctx, n, "pipelines[].collision");
    p.moduleLines[3] = n.Mark().line + 1;
  }
  for (const char* key : {"goal_bias", "eta"}) {
    if (node[key]) readSetting(ctx, node[key], key, std::string("pipelines[].") + key, p.spec);
  }
  if (!node["sweep"]) return {p};
  const std::vector<SweepAxis> axes = parseSweep(ctx, node["sweep"], true);
  checkSweepSize(ctx, node["sweep"], axes, have);
  return expandSweep(p, axes);
}

std::vector<PipelineConfig> parsePipeline(const YamlReader& ctx, const YAML::Node& node,
                                          const PipelineOptions& top, std::size_t have) {
  if (node.IsMap() && node["name"] && node["name"].IsScalar() &&
      isOmplName(node["name"].Scalar())) {
    return parseOmplPipeline(ctx, node, top, have);
  }
  std::vector<std::string> keys = {"name",       "sampler",   "growth",
                                   "processing", "collision", "refinement"};
  const std::vector<std::string> settings = pipelineSettingNames();
  keys.insert(keys.end(), settings.begin(), settings.end());
  keys.push_back("sweep");
  ctx.checkKeys(node, "pipelines[]", keys);
  PipelineConfig p;
  p.line = node.Mark().line + 1;
  p.spec.goalBias = top.goalBias;
  for (int m = 0; m < kModuleCount; ++m) {
    p.moduleLines[m] = p.line;
    if (const YAML::Node n = node[kModuleKeys[m]]) {
      moduleOf(p.spec, m) = parseModule(ctx, n, std::string("pipelines[].") + kModuleKeys[m]);
      p.moduleLines[m] = n.Mark().line + 1;
    }
  }
  p.name = node["name"] ? ctx.readScalar(node["name"], "pipelines[].name") : p.spec.sampler.name;
  if (p.name.empty() || p.name.find_first_of(" \t\n;|") != std::string::npos) {
    ctx.fail(node, "pipelines[].name", "must be non-empty without spaces, ';' or '|'");
  }
  for (const std::string& key : settings) {
    if (node[key]) readSetting(ctx, node[key], key, "pipelines[]." + key, p.spec);
  }
  if (!node["sweep"]) return {p};
  const std::vector<SweepAxis> axes = parseSweep(ctx, node["sweep"], false);
  checkSweepSize(ctx, node["sweep"], axes, have);
  return expandSweep(p, axes);
}

/// Why `name` (of a pipeline or environment) cannot name the output files of `bench -o`: a '/', a
/// control character or a leading '.'; empty when it can.
std::string outputNameProblem(const std::string& name) {
  if (name.find('/') != std::string::npos) return "must not contain '/'";
  if (std::any_of(name.begin(), name.end(),
                  [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; })) {
    return "must not contain control characters";
  }
  if (!name.empty() && name.front() == '.') return "must not start with '.'";
  return {};
}

/// Throws (naming the file and line) for a pipeline or environment name that outputNameProblem()
/// refuses; a problem set is checked by its set name (its problems are SET/NNNN).
void checkOutputNames(const YamlReader& ctx, const ExperimentConfig& config) {
  for (const PipelineConfig& p : config.pipelines) {
    if (const std::string problem = outputNameProblem(p.name); !problem.empty())
      ctx.failAt(p.line, "pipelines[].name", "'" + p.name + "' " + problem);
  }
  for (const EnvironmentConfig& e : config.environments) {
    const std::string& name = e.problemSet.empty() ? e.name : e.problemSet;
    if (const std::string problem = outputNameProblem(name); !problem.empty())
      ctx.failAt(e.line, "environments[].name", "'" + name + "' " + problem);
  }
}

void parseTopLevel(const YamlReader& ctx, const YAML::Node& root, ExperimentConfig& config) {
  ctx.checkKeys(root, "",
                {"name", "time", "iterations", "trials", "seed", "goal_bias", "eta", "period",
                 "strict", "environments", "pipelines"});
  for (const char* required : {"name", "time", "environments", "pipelines"}) {
    (void)ctx.require(root, "", required);
  }
  config.name = ctx.readScalar(root["name"], "name");
  if (config.name.empty() || config.name.find_first_of(" \t\n|/;") != std::string::npos) {
    ctx.fail(root["name"], "name", "must be non-empty, without spaces, '/', ';' or '|'");
  }
  config.seconds = positiveDouble(ctx, root["time"], "time");
  if (root["trials"])
    config.trials = static_cast<int>(integer(ctx, root["trials"], "trials", 1, kMaxTrials));
  if (root["seed"]) {  // the base seed, by the declaration of plan --seed's
    PipelineOptions options;
    readSetting(ctx, root["seed"], "seed", "seed", options);
    config.seed = options.seed;
  }
  if (root["period"]) config.period = positiveDouble(ctx, root["period"], "period");
  if (root["iterations"])
    config.iterations = iterationBudget(ctx, root["iterations"], "iterations");
  if (root["strict"]) config.strict = ctx.readBool(root["strict"], "strict");
  checkSamples(ctx, root, config);
}

}  // namespace

ExperimentConfig parseExperiment(const std::string& yaml, const std::string& file) {
  const YamlReader ctx = contextOf(file);
  const YAML::Node root = YamlReader(file).load(yaml);
  if (!root.IsMap()) throw Error(file + ":1: an experiment file is a YAML mapping");
  ExperimentConfig config;
  config.file = file;
  config.fileHash = experimentFileHash(yaml);
  parseTopLevel(ctx, root, config);
  // The pipelines' goal bias and the environments' eta, unless they set their own.
  PipelineOptions top;
  for (const char* key : {"goal_bias", "eta"}) {
    if (root[key]) readSetting(ctx, root[key], key, key, top);
  }
  const YAML::Node envs = root["environments"];
  if (!envs.IsSequence() || envs.size() == 0)
    ctx.fail(envs, "environments", "expected a non-empty list");
  const std::filesystem::path dir = std::filesystem::path(file).parent_path();
  for (const auto& e : envs) {
    for (EnvironmentConfig& c : parseEnvironment(ctx, e, config, top, dir)) {
      config.environments.push_back(std::move(c));
    }
  }
  const YAML::Node pipes = root["pipelines"];
  if (!pipes.IsSequence() || pipes.size() == 0)
    ctx.fail(pipes, "pipelines", "expected a non-empty list");
  std::set<std::string> names;
  for (const auto& p : pipes) {
    if (config.pipelines.size() >= kMaxPipelines) {
      ctx.fail(p, "pipelines", "more than " + std::to_string(kMaxPipelines) + " pipelines");
    }
    for (PipelineConfig& q : parsePipeline(ctx, p, top, config.pipelines.size())) {
      if (!names.insert(q.name).second)
        ctx.failAt(q.line, "pipelines[].name", "duplicate pipeline name '" + q.name + "'");
      config.pipelines.push_back(std::move(q));
    }
  }
  std::set<std::string> envNames;
  for (const EnvironmentConfig& e : config.environments) {
    if (!envNames.insert(e.name).second)
      ctx.failAt(e.line, "environments[].name", "duplicate environment '" + e.name + "'");
  }
  checkOutputNames(ctx, config);
  checkTrialCount(config);
  return config;
}

void checkTrialCount(const ExperimentConfig& c) {
  const std::uint64_t trials =
      saturatingProduct(saturatingProduct(c.environments.size(), c.pipelines.size()),
                        static_cast<std::uint64_t>(std::max(c.trials, 0)));
  if (trials <= kMaxTotalTrials) return;
  throw Error(c.file + ": " + std::to_string(c.environments.size()) + " environment(s) x " +
              std::to_string(c.pipelines.size()) + " pipeline(s) x " + std::to_string(c.trials) +
              " trial(s) = " + std::to_string(trials) + " trials; at most " +
              std::to_string(kMaxTotalTrials) + " per experiment");
}

ExperimentConfig loadExperimentFile(const std::string& path) {
  return parseExperiment(readTextFile(path, "experiment file"), path);
}

namespace {

template <class R>
void validateModule(const YamlReader& ctx, const R& registry, const ModuleSpec& m, int line,
                    const std::string& key) {
  try {
    const auto& entry = registry.entry(m.name);
    (void)resolveParams(entry.params, m.params, registry.kind() + " '" + m.name + "'");
  } catch (const Error& e) {
    ctx.failAt(line, key, e.what());
  }
}

/// 'a', 'b', ... of `names`.
std::string quotedNames(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "'" : ", '") + n + "'";
  return s;
}

/// Creates environment `e` and builds every pipeline on it. An error of the environment (it does
/// not load, its start or goal is in collision, ...) is returned for a problem of a problem set
/// and thrown naming the file and line otherwise; an OMPL pipeline's error is always thrown.
/// Records the joints the environment ignored in `e`.
std::string checkEnvironment(const YamlReader& ctx, const ExperimentConfig& config,
                             EnvironmentConfig& e, const Registries& registries) {
  const bool problem = !e.problemSet.empty();
  const std::string key = "environments[" + e.name + "]";
  std::unique_ptr<Environment> env;
  try {
    env = registries.environments.create(e.registryName(), e.params);
  } catch (const Error& err) {
    if (problem) return err.what();
    ctx.failAt(e.line, key, err.what());
  }
  e.ignoredJoints = env->ignoredJoints;
  e.warnings = env->warnings;
  if (config.strict && !e.ignoredJoints.empty()) {
    ctx.failAt(e.line, key,
               "the start state gives values of joints the URDF declares fixed: " +
                   quotedNames(e.ignoredJoints) + " (strict)");
  }
  for (const PipelineConfig& p : config.pipelines) {
    if (p.isOmpl() && e.iterations > 0) {
      ctx.failAt(p.line, "pipelines[" + p.name + "]",
                 "an iteration budget (iterations) applies to lesplan pipelines only; OMPL's "
                 "planners stop at the time budget");
    }
    try {
      const double eta = resolvedEta(p, e, env->defaultEta);
      if (p.isOmpl()) {
        (void)omplPipelineSettings(registries, *env, p, eta);  // planner and its params
      } else {
        PipelineSpec spec = p.spec;
        spec.eta = eta;
        (void)buildPlanner(registries, *env, spec);  // collision backend, start/goal validity
      }
    } catch (const Error& err) {
      // An OMPL planner's parameters are the pipeline's; anything else is the environment's.
      if (p.isOmpl()) ctx.failAt(p.line, "pipelines[" + p.name + "]", err.what());
      if (problem) return err.what();
      ctx.failAt(e.line, key, err.what());
    }
  }
  return {};
}

/// Throws Error naming the first problem of a problem set none of whose problems is valid.
void requireValidProblems(const YamlReader& ctx, const ExperimentConfig& config) {
  std::map<std::string, const EnvironmentConfig*> firstInvalid;
  std::set<std::string> withValid;
  for (const EnvironmentConfig& e : config.environments) {
    if (e.problemSet.empty()) continue;
    if (e.invalid.empty()) {
      withValid.insert(e.problemSet);
    } else {
      firstInvalid.emplace(e.problemSet, &e);
    }
  }
  for (const auto& [set, e] : firstInvalid) {
    if (withValid.count(set)) continue;
    ctx.failAt(e->line, "environments[" + set + "]",
               "no problem of the problem set is valid (" + e->problemId + ": " + e->invalid + ")");
  }
}

void validatePipelines(const YamlReader& ctx, const ExperimentConfig& config,
                       const Registries& registries) {
  for (const PipelineConfig& p : config.pipelines) {
    const std::string k = "pipelines[" + p.name + "].";
    // OMPL pipelines are checked per environment below (omplPipelineSettings, which also says
    // when the build has no OMPL backend).
    if (!p.isOmpl()) {
      validateModule(ctx, registries.samplers, p.spec.sampler, p.moduleLines[0], k + "sampler");
      validateModule(ctx, registries.growth, p.spec.growth, p.moduleLines[1], k + "growth");
      validateModule(ctx, registries.processing, p.spec.processing, p.moduleLines[2],
                     k + "processing");
      try {
        (void)resolvedRefinementParams(registries, p.spec.refinement);
      } catch (const Error& e) {
        ctx.failAt(p.moduleLines[4], k + "refinement", e.what());
      }
    }
    if (!p.spec.collision.name.empty()) {
      validateModule(ctx, registries.collision, p.spec.collision, p.moduleLines[3],
                     k + "collision");
    }
  }
}

}  // namespace

void checkExperiment(ExperimentConfig& config, const Registries& registries) {
  const YamlReader ctx = contextOf(config.file);
  validatePipelines(ctx, config, registries);
  for (EnvironmentConfig& e : config.environments) {
    e.invalid = checkEnvironment(ctx, config, e, registries);
  }
  requireValidProblems(ctx, config);
}

void validateExperiment(const ExperimentConfig& config, const Registries& registries) {
  ExperimentConfig copy = config;
  checkExperiment(copy, registries);
}

double resolvedEta(const PipelineConfig& pipeline, const EnvironmentConfig& env,
                   double environmentDefault) {
  if (pipeline.spec.eta) return *pipeline.spec.eta;
  if (env.eta) return *env.eta;
  return environmentDefault;
}

namespace {

template <class R>
void appendSettings(const R& registry, const ModuleSpec& m, const std::string& key,
                    std::vector<std::pair<std::string, std::string>>& out) {
  out.emplace_back(key, m.name);
  const auto& entry = registry.entry(m.name);
  const Params resolved = resolveParams(entry.params, m.params, registry.kind());
  for (const auto& [name, value] : resolved.values()) {
    out.emplace_back(key + "." + name, formatParamValue(value));
  }
}

std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

/// The pipeline settings besides goal_bias, eta (range), refine_share and the seed (a trial's),
/// each only when not at its default, so that the settings of the pipelines that leave them
/// unset (and so their database identity) stay as they were.
void appendOtherSettings(const PipelineOptions& options,
                         std::vector<std::pair<std::string, std::string>>& out) {
  const ParamSet<PipelineOptions>& settings = PipelineOptions::paramSet();
  const Params values = settings.write(options);
  const Params defaults = settings.write(PipelineOptions{});
  for (const auto& [name, value] : values.values()) {
    if (name == "goal_bias" || name == "eta" || name == "refine_share" || name == "seed") continue;
    if (value != defaults.values().at(name)) out.emplace_back(name, formatParamValue(value));
  }
}

}  // namespace

std::vector<std::pair<std::string, std::string>> pipelineSettings(const PipelineConfig& p,
                                                                  const Registries& registries,
                                                                  double eta) {
  std::vector<std::pair<std::string, std::string>> out;
  appendSettings(registries.samplers, p.spec.sampler, "sampler", out);
  appendSettings(registries.growth, p.spec.growth, "growth", out);
  appendSettings(registries.processing, p.spec.processing, "processing", out);
  if (p.spec.collision.name.empty()) {
    out.emplace_back("collision", "default");
  } else {
    appendSettings(registries.collision, p.spec.collision, "collision", out);
  }
  out.emplace_back("goal_bias", formatNumber(p.spec.goalBias));
  out.emplace_back("range", formatNumber(eta));
  if (!p.isOmpl() && p.spec.refinement.name != "none") {  // settings without refinement unchanged
    out.emplace_back("refinement", p.spec.refinement.name);
    const Params params = resolvedRefinementParams(registries, p.spec.refinement);
    for (const auto& [name, value] : params.values()) {
      out.emplace_back("refinement." + name, formatParamValue(value));
    }
    out.emplace_back("refine_share", formatNumber(p.spec.refineShare));
  }
  appendOtherSettings(p.spec, out);
  std::sort(out.begin(), out.end());
  return out;
}

std::string resolvedConfigJson(const ExperimentConfig& config, const EnvironmentConfig& env,
                               const Registries& registries) {
  nlohmann::json j;
  j["experiment"] = config.name;
  j["environment"] = env.name;
  if (!env.problemSet.empty()) {
    j["problem_set"] = env.problemSet;
    j["problem"] = env.problemId;
  }
  nlohmann::json envParams = nlohmann::json::object();
  const Params resolved = resolveParams(registries.environments.entry(env.registryName()).params,
                                        env.params, "environment");
  for (const auto& [k, v] : resolved.values()) envParams[k] = formatParamValue(v);
  j["environment_params"] = envParams;
  j["time"] = env.seconds;
  if (env.iterations > 0) j["iterations"] = env.iterations;  // absent: hashes made before it hold
  j["seed"] = config.seed;
  j["period"] = config.period;
  return j.dump();
}

std::string experimentFileHash(const std::string& yaml) { return configHash(yaml); }

std::string configHash(const std::string& text) {
  // Not FNV-1a's basis (a digit short): every stored config_hash was made with this one.
  return fnv1aHex(text, 1469598103934665603ULL);
}

namespace {

/// `path` relative to `dir` when both are made absolute (lexically), else absolute.
std::string relativeTo(const std::filesystem::path& dir, const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path file = fs::absolute(path).lexically_normal();
  const fs::path rel = file.lexically_relative(fs::absolute(dir).lexically_normal());
  return rel.empty() ? file.string() : rel.generic_string();
}

}  // namespace

ExperimentIdentity experimentIdentity(const ExperimentConfig& config, const EnvironmentConfig& env,
                                      const Registries& registries) {
  ExperimentIdentity id;
  nlohmann::json j = nlohmann::json::parse(resolvedConfigJson(config, env, registries));
  {
    const FileReadLog log;
    try {
      id.environment = registries.environments.create(env.registryName(), env.params);
    } catch (const Error&) {
      if (env.invalid.empty()) throw;  // an invalid problem is recorded without its environment
    }
    // An experiment file named without a directory ("exp.yaml") is in the working directory.
    std::filesystem::path dir = std::filesystem::path(config.file).parent_path();
    if (dir.empty()) dir = ".";
    nlohmann::json files = nlohmann::json::object();
    for (const auto& [path, hash] : log.files()) files[relativeTo(dir, path)] = hash;
    if (!files.empty()) j["files"] = files;
  }
  id.config = j.dump();
  id.hash = configHash(id.config);
  return id;
}

IdentityMatch compareIdentities(const std::string& stored, const std::string& current) {
  using Kind = IdentityMatch::Kind;
  if (stored == current) return {Kind::kSame, {}};
  const nlohmann::json a = nlohmann::json::parse(stored, nullptr, false);
  const nlohmann::json b = nlohmann::json::parse(current, nullptr, false);
  if (!a.is_object() || !b.is_object()) return {Kind::kOther, {}};
  nlohmann::json settingsA = a, settingsB = b;
  settingsA.erase("files");
  settingsB.erase("files");
  if (settingsA != settingsB) return {Kind::kOther, {}};
  if (!a.contains("files")) return {b.contains("files") ? Kind::kWithoutFiles : Kind::kSame, {}};
  const nlohmann::json none = nlohmann::json::object();
  const nlohmann::json& fa = a["files"];
  const nlohmann::json& fb = b.contains("files") ? b["files"] : none;
  for (const auto& [path, hash] : fb.items()) {
    if (!fa.contains(path) || fa[path] != hash) return {Kind::kChangedFile, path};
  }
  for (const auto& [path, hash] : fa.items()) {
    if (!fb.contains(path)) return {Kind::kChangedFile, path};
  }
  return {Kind::kSame, {}};
}

}  // namespace lesplan::bench
