#include "lesplan/processing/register_processing.h"

#include "lesplan/processing/rrt_sharp_processing.h"
#include "lesplan/processing/rrt_star_processing.h"

namespace lesplan {

void registerProcessing(Registries& registries) {
  registries.processing.add({"none", "plain RRT: parent = the vertex steered from, no rewiring", {},
                             [](const Params&) -> std::unique_ptr<Processing> {
                               return std::make_unique<NoProcessing>();
                             }});
  registries.processing.add(
      {"rrt-star", "RRT* local rewiring: choose parent, rewire the near set, propagate costs", {},
       [](const Params&) -> std::unique_ptr<Processing> {
         return std::make_unique<RrtStarProcessing>();
       }});
  registries.processing.add(
      {"rrt-sharp", "RRT# global rewiring by value iteration (min-priority queue on (lmc+h, lmc))",
       {},
       [](const Params&) -> std::unique_ptr<Processing> {
         return std::make_unique<RrtSharpProcessing>();
       }});
}

}  // namespace lesplan
