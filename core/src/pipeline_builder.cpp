#include "lesplan/core/pipeline_builder.h"

#include <algorithm>

#include "lesplan/core/chain_refinement.h"
#include "lesplan/core/connect_growth.h"
#include "lesplan/core/extend_growth.h"
#include "lesplan/core/goal_bias_sampler.h"
#include "lesplan/core/lean_connect_growth.h"
#include "lesplan/core/partial_shortcut_refinement.h"
#include "lesplan/core/reduce_refinement.h"
#include "lesplan/core/relax_refinement.h"
#include "lesplan/core/shortcut_refinement.h"

namespace lesplan {
namespace {

/// The stage names of a refinement spec ("a+b" -> a, b); throws Error for an empty stage.
std::vector<std::string> refinementStages(const std::string& name) {
  std::vector<std::string> stages;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t end = name.find('+', begin);
    stages.push_back(name.substr(begin, end == std::string::npos ? end : end - begin));
    if (stages.back().empty()) throw Error("refinement '" + name + "': empty stage name");
    if (end == std::string::npos) return stages;
    begin = end + 1;
  }
}

/// The parameters of stage `stage` of a chain: the keys STAGE.KEY of `given`, prefix removed.
Params stageParams(const std::string& chain, const std::vector<std::string>& stages,
                   const std::string& stage, const Params& given) {
  Params out;
  for (const auto& [key, value] : given.values()) {
    const std::size_t dot = key.find('.');
    const std::string prefix = dot == std::string::npos ? std::string() : key.substr(0, dot);
    if (std::find(stages.begin(), stages.end(), prefix) == stages.end()) {
      throw Error("refinement '" + chain + "': parameter '" + key +
                  "' should be STAGE.KEY with STAGE one of its stages" +
                  didYouMean(prefix, stages));
    }
    if (prefix == stage) out.set(key.substr(dot + 1), value);
  }
  return out;
}

}  // namespace

std::unique_ptr<Refinement> makeRefinement(const Registries& registries, const ModuleSpec& spec) {
  const std::vector<std::string> stages = refinementStages(spec.name);
  if (stages.size() == 1) return registries.refinement.create(spec.name, spec.params);
  std::vector<std::unique_ptr<Refinement>> modules;
  for (const std::string& stage : stages) {
    modules.push_back(
        registries.refinement.create(stage, stageParams(spec.name, stages, stage, spec.params)));
  }
  return std::make_unique<ChainRefinement>(std::move(modules));
}

Params resolvedRefinementParams(const Registries& registries, const ModuleSpec& spec) {
  const std::vector<std::string> stages = refinementStages(spec.name);
  const auto resolved = [&](const std::string& stage, const Params& given) {
    const auto& entry = registries.refinement.entry(stage);
    return resolveParams(entry.params, given, "refinement '" + stage + "'");
  };
  if (stages.size() == 1) return resolved(spec.name, spec.params);
  Params out;
  for (const std::string& stage : stages) {
    const Params p = resolved(stage, stageParams(spec.name, stages, stage, spec.params));
    for (const auto& [key, value] : p.values()) out.set(stage + "." + key, value);
  }
  return out;
}

std::unique_ptr<Planner> buildPlanner(const Registries& registries, const Environment& environment,
                                      const PipelineSpec& spec) {
  return buildPlanner(registries, environment, spec, {});
}

std::unique_ptr<Planner> buildPlanner(const Registries& registries, const Environment& environment,
                                      const PipelineSpec& spec, PlannerModules given) {
  PipelineOptions::paramSet().validate(spec);
  PlannerModules modules = std::move(given);
  if (!modules.sampler)
    modules.sampler = registries.samplers.create(spec.sampler.name, spec.sampler.params);
  if (spec.goalBias != 0.0) {
    modules.sampler = std::make_unique<GoalBiasSampler>(std::move(modules.sampler), spec.goalBias);
  }
  if (!modules.growth)
    modules.growth = registries.growth.create(spec.growth.name, spec.growth.params);
  if (!modules.processing) {
    modules.processing = registries.processing.create(spec.processing.name, spec.processing.params);
  }
  if (!modules.collision) {
    const std::string& collision =
        spec.collision.name.empty() ? environment.defaultCollision : spec.collision.name;
    modules.collision = registries.collision.create(collision, spec.collision.params, environment);
  }
  // "none" with parameters is created, so that its registry refuses them.
  if (!modules.refinement && (spec.refinement.name != "none" || !spec.refinement.params.empty())) {
    modules.refinement = makeRefinement(registries, spec.refinement);
  }
  PlannerOptions options;
  options.eta = spec.eta.value_or(environment.defaultEta);
  options.seed = spec.seed;
  options.nearestIndex = spec.nearestIndex;
  options.refineShare = spec.refineShare;
  try {
    return std::make_unique<Planner>(environment.problem, std::move(modules), options);
  } catch (const Error& e) {
    if (environment.source.empty()) throw;
    throw Error(environment.source + ": " + e.what());
  }
}

void registerGrowth(Registries& registries) {
  registries.growth.addModule<ExtendGrowth>(
      "extend",
      "RRG Extend: nearest, steer by eta, validate, near set (radius or k-nearest), goal "
      "connection; connect=true repeats the step until blocked or reached");
  registries.growth.addModule<ConnectGrowth>(
      "connect",
      "RRT-Connect (Kuffner & LaValle 2000) with RRG near sets: a goal tree and the graph "
      "alternate extend and greedy connect until they meet, then Extend");
  registries.growth.addModule<LeanConnectGrowth>(
      "lean-connect",
      "RRT-Connect in flat trees outside the graph (balanced, dynamic domain: VAMP's RRTC) until "
      "they meet; the joined path enters the graph, then Extend");
}

void registerRefinement(Registries& registries) {
  registries.refinement.addModule<NoRefinement>("none", "no refinement: the path is kept");
  registries.refinement.addModule<ShortcutRefinement>(
      "shortcut", "random shortcuts between waypoint pairs (Geraerts & Overmars 2007)");
  registries.refinement.addModule<PartialShortcutRefinement>(
      "partial-shortcut",
      "random shortcuts in a few coordinates between points anywhere on the path (Geraerts & "
      "Overmars 2007's partial shortcut)");
  registries.refinement.addModule<ReduceRefinement>(
      "reduce", "greedy vertex reduction: drop a waypoint when skipping it is valid and cheaper");
  registries.refinement.addModule<RelaxRefinement>(
      "relax",
      "gradient descent on the interior waypoints under the exact edge cost (objectives with an "
      "analytic gradient; a no-op otherwise)");
}

}  // namespace lesplan
