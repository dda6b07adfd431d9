#include "lesplan/core/processing.h"

namespace lesplan {

void Processing::doSetup(GraphContext& context) {
  context.graph.setG(context.view.start, 0.0);
  context.graph.setLmc(context.view.start, 0.0);
}

}  // namespace lesplan
