#pragma once
/// @file rrt_processing.h
/// Plain RRT: no rewiring.

#include "lesplan/core/processing.h"

namespace lesplan {

/// Plain RRT: the new vertex's parent is the vertex it was steered from; nothing is rewired.
/// Reference: LaValle & Kuffner, "Randomized kinodynamic planning", IJRR 2001.
class RrtProcessing final : public Processing {
 protected:
  void doProcess(std::span<const NewVertex> added, GraphContext& context) override;
};

}  // namespace lesplan
