#include "lesplan/environments/register_environments.h"

#include <string>

#include "lesplan/core/problem.h"
#include "lesplan/environments/potential_environments.h"

namespace lesplan {

void registerEnvironments(Registries& registries) {
  const auto& set = PotentialCostmapOptions::paramSet();
  for (const PaperPotentialMap& map : paperPotentialMaps()) {
    const std::string d = std::to_string(map.dimension);
    PotentialCostmapOptions defaults;
    defaults.width = map.width;
    registries.environments.add(
        {map.name,
         "potential cost-map of the LES paper, " + d +
             "-D: C(x) = 1 + A sum_i exp(-||x - c_i||^2 / w), bounds [0,10]^" + d +
             ", start (1,...,1), goal (9,...,9)",
         set.specs(defaults), [&map, &set, defaults](const Params& params) {
           return makePaperPotentialEnvironment(map, set.read(params, defaults));
         }});
  }
}

}  // namespace lesplan
