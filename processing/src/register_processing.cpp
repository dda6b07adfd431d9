#include "lesplan/processing/register_processing.h"

#include "lesplan/processing/rrt_processing.h"
#include "lesplan/processing/rrt_sharp_processing.h"
#include "lesplan/processing/rrt_star_processing.h"

namespace lesplan {

void registerProcessing(Registries& registries) {
  registries.processing.addModule<RrtProcessing>(
      "rrt", "plain RRT: parent = the vertex steered from, no rewiring");
  registries.processing.addModule<RrtProcessing>("none", "plain RRT (the name 'rrt' also)");
  registries.processing.addModule<RrtStarProcessing>(
      "rrt-star", "RRT* local rewiring: choose parent, rewire the near set, propagate costs");
  registries.processing.addModule<RrtSharpProcessing>(
      "rrt-sharp", "RRT# global rewiring by value iteration (min-priority queue on (lmc+h, lmc))");
}

}  // namespace lesplan
