#include "lesplan/testing/processing_case.h"

#include "lesplan/testing/test_problems.h"

namespace lesplan::testing {

ProcessingConformance::Run ProcessingConformance::makeRun(int d, const std::string& sampler,
                                                          std::uint64_t seed, double eta) {
  const ProcessingCase& c = GetParam();
  const Registries& registries = registriesOf(c.registries);
  Run r;
  r.environment = unitSquareEnvironment(d);
  PlannerOptions options;
  options.eta = eta;
  options.seed = seed;
  r.planner = std::make_unique<Planner>(
      r.environment->problem,
      registryModules(registries, *r.environment, registries.samplers.create(sampler, {}),
                      {c.processing, c.params}),
      options);
  return r;
}

}  // namespace lesplan::testing
