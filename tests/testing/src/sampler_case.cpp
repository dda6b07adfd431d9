#include "lesplan/testing/sampler_case.h"

#include "lesplan/testing/test_problems.h"

namespace lesplan::testing {

SamplerConformance::Run SamplerConformance::makeRun(int d, const std::string& processing,
                                                    std::uint64_t seed, double eta) {
  const SamplerCase& c = GetParam();
  const Registries& registries = registriesOf(c.registries);
  Run r;
  r.environment = unitSquareEnvironment(d);
  auto recorder = std::make_unique<RecordingSampler>(c.make());
  r.recorder = recorder.get();
  PlannerOptions options;
  options.eta = eta;
  options.seed = seed;
  r.planner = std::make_unique<Planner>(
      r.environment->problem,
      registryModules(registries, *r.environment, std::move(recorder), {processing, {}}), options);
  return r;
}

}  // namespace lesplan::testing
