#pragma once
/// @file shortcut_refinement.h
/// Random shortcutting of a path.

#include <cstdint>

#include "lesplan/core/refinement.h"

namespace lesplan {

/// The parameters of ShortcutRefinement; names, ranges and docs in paramSet() (`lesplan list`).
struct ShortcutOptions {
  std::int64_t attempts = 100;  ///< attempts

  [[nodiscard]] static const ParamSet<ShortcutOptions>& paramSet();
};

/// Random shortcutting (Geraerts & Overmars, "Creating high-quality paths for motion planning",
/// IJRR 2007, the waypoint variant): `attempts` times, draw two waypoints i < j - 1 of the
/// current path uniformly (rng); when the straight edge from i to j is cheaper than the path
/// between them by more than the refinement margin and isValidMotion accepts it, the waypoints
/// strictly between them are removed. Each attempt costs at most one motion check. Works with
/// any objective; under path length it converges to the taut path of the homotopy class.
class ShortcutRefinement final : public Refinement {
 public:
  using Options = ShortcutOptions;
  /// Throws Error when an option is out of its declared range.
  explicit ShortcutRefinement(ShortcutOptions options = {});

 protected:
  void doRefine(std::vector<State>& path, const RefinementContext& context, Rng& rng,
                const Deadline& deadline) override;

 private:
  ShortcutOptions options_;
};

}  // namespace lesplan
