#include "lesplan/core/processing.h"

namespace lesplan {

void Processing::doSetup(GraphContext& context) {
  context.graph.setG(context.start, 0.0);
  context.graph.setLmc(context.start, 0.0);
}

}  // namespace lesplan
