#pragma once
/// @file state_space.h
/// The configuration space: an axis-aligned box of R^d with the Euclidean metric.

#include "lesplan/core/rng.h"
#include "lesplan/core/types.h"

namespace lesplan {

/// A box [lower, upper] of R^d, d >= 1 chosen at run time. Distance is Euclidean; interpolation is
/// the straight segment. The class is concrete (final, no virtual calls) because the planner's hot
/// path calls it per element.
class RealVectorSpace final {
 public:
  /// Throws Error when the bounds differ in size, are empty, NaN, infinite or lower >= upper.
  RealVectorSpace(State lower, State upper);

  [[nodiscard]] int dimension() const { return static_cast<int>(lower_.size()); }
  [[nodiscard]] const State& lower() const { return lower_; }
  [[nodiscard]] const State& upper() const { return upper_; }

  [[nodiscard]] double distance(ConstStateRef a, ConstStateRef b) const { return (a - b).norm(); }
  /// out = a + t (b - a).
  void interpolate(ConstStateRef a, ConstStateRef b, double t, StateRef out) const {
    out = a + t * (b - a);
  }
  /// True when x has the right size, is finite and lies in the closed box.
  [[nodiscard]] bool contains(ConstStateRef x) const;
  /// Projects x onto the box.
  void clamp(StateRef x) const { x = x.cwiseMax(lower_).cwiseMin(upper_); }
  /// A uniform sample of the box.
  void sampleUniform(Rng& rng, StateRef out) const;
  /// Lebesgue measure of the box.
  [[nodiscard]] double measure() const;
  /// Length of the box's diagonal.
  [[nodiscard]] double diagonal() const { return (upper_ - lower_).norm(); }

  /// Throws Error(what + ...) unless x is a finite state of this space inside the bounds.
  void requireContains(ConstStateRef x, const std::string& what) const;

 private:
  State lower_;
  State upper_;
};

}  // namespace lesplan
