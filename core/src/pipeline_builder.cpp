#include "lesplan/core/pipeline_builder.h"

#include "lesplan/core/extend_growth.h"
#include "lesplan/core/goal_bias_sampler.h"

namespace lesplan {

std::unique_ptr<Planner> buildPlanner(const Registries& registries, const Environment& environment,
                                      const PipelineSpec& spec) {
  PlannerModules modules;
  modules.sampler = registries.samplers.create(spec.sampler.name, spec.sampler.params);
  if (spec.goalBias > 0.0) {
    modules.sampler = std::make_unique<GoalBiasSampler>(std::move(modules.sampler), spec.goalBias);
  } else if (spec.goalBias < 0.0 || !(spec.goalBias <= 1.0)) {
    throw Error("goal bias must be in [0, 1], got " + std::to_string(spec.goalBias));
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
  registries.growth.add(
      {"extend",
       "RRG Extend: nearest, steer by eta, validate, near set (radius or k-nearest), goal connection",
       {{"near", ParamType::kString, std::string("radius"),
         "near-set rule: 'radius' (min(eta, r(n))) or 'k' (k-nearest, k(n))"},
        {"rewire_factor", ParamType::kDouble, 1.1, "OMPL's rewire factor scaling r_rrt and k_rrt"},
        {"goal_connection", ParamType::kBool, true,
         "add the goal state once a new vertex is within eta of it"}},
       [](const Params& p) -> std::unique_ptr<Growth> {
         ExtendOptions o;
         const std::string& near = p.getString("near");
         if (near == "radius") {
           o.rule = NearRule::kRadius;
         } else if (near == "k") {
           o.rule = NearRule::kKNearest;
         } else {
           throw Error("growth 'extend': parameter 'near' must be 'radius' or 'k', got '" + near +
                       "'");
         }
         o.rewireFactor = p.getDouble("rewire_factor");
         o.goalConnection = p.getBool("goal_connection");
         return std::make_unique<ExtendGrowth>(o);
       }});
}

}  // namespace lesplan
