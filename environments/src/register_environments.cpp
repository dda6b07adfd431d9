#include "lesplan/environments/register_environments.h"

#include <string>

#include "lesplan/core/problem.h"
#include "lesplan/environments/potential_environments.h"

namespace lesplan {

void registerEnvironments(Registries& registries) {
  for (const PaperPotentialMap& map : paperPotentialMaps()) {
    const std::string d = std::to_string(map.dimension);
    registries.environments.add(
        {map.name,
         "potential cost-map of the LES paper, " + d +
             "-D: C(x) = 1 + A sum_i exp(-||x - c_i||^2 / w), bounds [0,10]^" + d +
             ", start (1,...,1), goal (9,...,9)",
         {{"closed_form", ParamType::kBool, true,
           "exact edge costs and gradients (false: numerical Simpson / central differences)"},
          {"width", ParamType::kDouble, map.width, "Gaussian width w"},
          {"amplitude", ParamType::kDouble, 9.0, "Gaussian amplitude A"}},
         [&map](const Params& params) {
           PotentialCostmapOptions cost;
           cost.closedForm = params.getBool("closed_form");
           cost.width = params.getDouble("width");
           cost.amplitude = params.getDouble("amplitude");
           return makePaperPotentialEnvironment(map, std::move(cost));
         }});
  }
}

}  // namespace lesplan
