#pragma once
/// @file halton_sequence.h
/// The Halton low-discrepancy sequence over a box.

#include <cstdint>
#include <vector>

#include "lesplan/core/rng.h"
#include "lesplan/core/state_space.h"

namespace lesplan {

/// The Halton sequence (Reference: Halton, "On the efficiency of certain quasi-random sequences
/// of points in evaluating multi-dimensional integrals", Numer. Math. 2, 1960): point i
/// (i = 1, 2, ...) has coordinate k equal to the radical inverse of i in the k-th prime from 3
/// (3, 5, 7, ...: VAMP's bases; Thomason, Kingston & Kavraki, ICRA 2024), shifted by a
/// per-coordinate offset modulo 1 (a Cranley-Patterson rotation, Cranley & Patterson 1976, that
/// keeps the low discrepancy and gives each seed its own sequence) and mapped to the box. The
/// offsets are drawn from the Rng given to the first next() call; with `shift` false they are 0
/// (VAMP's sequence exactly). Up to 64 dimensions. No allocation per point.
class HaltonSequence final {
 public:
  /// Throws Error for a dimension outside [1, 64].
  HaltonSequence(int dimension, bool shift);

  /// Writes the next point of the box [space.lower(), space.upper()] into out.
  void next(const RealVectorSpace& space, Rng& rng, StateRef out);
  /// The points written so far.
  [[nodiscard]] std::uint64_t index() const { return index_; }

 private:
  std::vector<std::uint32_t> bases_;
  std::vector<double> offsets_;
  bool shift_;
  bool drawn_ = false;
  std::uint64_t index_ = 0;
};

/// The radical inverse of i in base b: the digits of i in base b mirrored about the point.
[[nodiscard]] double radicalInverse(std::uint64_t i, std::uint32_t base);

}  // namespace lesplan
