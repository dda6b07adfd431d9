#pragma once
/// @file growth.h
/// The graph-growth interface (Extend and its relatives).

#include <span>

#include "lesplan/core/graph_context.h"
#include "lesplan/core/rng.h"

namespace lesplan {

/// Graph growth turns a sample into new vertices and edges of the graph. Contract of extend():
/// new vertices are added to the graph and to the nearest-neighbour structure, with g = lmc =
/// infinity and no parent (parents are the processing module's business); every edge added is
/// collision-free and has its cost cached; the returned span lists the new vertices in the order
/// they were added (a few for one Extend step, a whole path when a module joins two trees; empty
/// when the sample was rejected). The planner registers goal vertices and then hands the span to
/// the processing module.
class Growth {
 public:
  virtual ~Growth() = default;
  Growth(const Growth&) = delete;
  Growth& operator=(const Growth&) = delete;

  std::span<const NewVertex> extend(ConstStateRef sample, GraphContext& context, Rng& rng) {
    return doExtend(sample, context, rng);
  }

 protected:
  Growth() = default;
  virtual std::span<const NewVertex> doExtend(ConstStateRef sample, GraphContext& context,
                                              Rng& rng) = 0;
};

}  // namespace lesplan
