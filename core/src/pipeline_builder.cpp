#include "lesplan/core/pipeline_builder.h"

#include "lesplan/core/connect_growth.h"
#include "lesplan/core/extend_growth.h"
#include "lesplan/core/goal_bias_sampler.h"

namespace lesplan {

std::unique_ptr<Planner> buildPlanner(const Registries& registries, const Environment& environment,
                                      const PipelineSpec& spec) {
  PlannerModules modules;
  modules.sampler = registries.samplers.create(spec.sampler.name, spec.sampler.params);
  if (spec.goalBias != 0.0) {  // GoalBiasSampler refuses a probability outside [0, 1]
    modules.sampler = std::make_unique<GoalBiasSampler>(std::move(modules.sampler), spec.goalBias);
  }
  modules.growth = registries.growth.create(spec.growth.name, spec.growth.params);
  modules.processing = registries.processing.create(spec.processing.name, spec.processing.params);
  const std::string& collision =
      spec.collision.name.empty() ? environment.defaultCollision : spec.collision.name;
  modules.collision = registries.collision.create(collision, spec.collision.params, environment);
  PlannerOptions options;
  options.eta = spec.eta.value_or(environment.defaultEta);
  options.seed = spec.seed;
  return std::make_unique<Planner>(environment.problem, std::move(modules), options);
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
}

}  // namespace lesplan
