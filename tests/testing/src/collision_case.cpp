#include "lesplan/testing/collision_case.h"

namespace lesplan::testing {

std::unique_ptr<CollisionChecker> CollisionCase::make(const Environment& environment,
                                                      double resolution) const {
  const auto& registry = registriesOf(registries).collision;
  Params given = params;
  for (const ParamSpec& spec : registry.entry(backend).params) {
    if (spec.name == "resolution" && !given.has("resolution")) given.set("resolution", resolution);
  }
  return registry.create(backend, given, environment);
}

}  // namespace lesplan::testing
