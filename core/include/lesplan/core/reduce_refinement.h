#pragma once
/// @file reduce_refinement.h
/// Greedy vertex reduction of a path.

#include <cstdint>

#include "lesplan/core/refinement.h"

namespace lesplan {

/// The parameters of ReduceRefinement; names, ranges and docs in paramSet() (`lesplan list`).
struct ReduceOptions {
  std::int64_t maxPasses = 1000;  ///< max_passes

  [[nodiscard]] static const ParamSet<ReduceOptions>& paramSet();
};

/// Vertex reduction (OMPL's PathSimplifier::reduceVertices in its deterministic form; Geraerts &
/// Overmars 2007): a pass walks the interior waypoints in order and drops waypoint i when the
/// edge from its predecessor to its successor is cheaper than the two edges through it by more
/// than the refinement margin and isValidMotion accepts it. Passes repeat until one changes
/// nothing (or max_passes). Deterministic: draws no random numbers.
class ReduceRefinement final : public Refinement {
 public:
  using Options = ReduceOptions;
  /// Throws Error when an option is out of its declared range.
  explicit ReduceRefinement(ReduceOptions options = {});

 protected:
  void doRefine(std::vector<State>& path, const RefinementContext& context, Rng& rng,
                const Deadline& deadline) override;

 private:
  /// One pass; true when it removed a waypoint.
  bool pass(std::vector<State>& path, const RefinementContext& context, double margin,
            const Deadline& deadline) const;

  ReduceOptions options_;
};

}  // namespace lesplan
