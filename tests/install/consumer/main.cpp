// An outside project: composes a pipeline from the installed lesplan package.
#include <cstdio>

#include "lesplan/lesplan.h"

int main() {
  lesplan::Registries registries;
  lesplan::registerBuiltins(registries);
  auto environment = registries.environments.create("potential-2d", {});
  lesplan::PipelineSpec spec;
  spec.sampler = {"informed", {}};
  spec.processing = {"rrt-sharp", {}};
  auto planner = lesplan::buildPlanner(registries, *environment, spec);
  lesplan::Termination budget;
  budget.iterations = 2000;
  planner->run(budget);
  std::printf("consumer: best cost %.6f after %llu iterations\n", planner->stats().bestCost,
              static_cast<unsigned long long>(planner->stats().iterations));
  return planner->stats().bestCost < lesplan::kInfinity ? 0 : 1;
}
