#pragma once
/// @file rng.h
/// The seeded random generator every stochastic component draws from.

#include <cstdint>

#include "lesplan/core/types.h"

namespace lesplan {

/// xoshiro256** seeded through splitmix64, with its own distribution code so that a seed gives the
/// same stream on every platform and standard library. Not thread-safe: one generator per trial.
/// Reference: Blackman & Vigna, "Scrambled linear pseudorandom number generators", 2021.
class Rng final {
 public:
  explicit Rng(std::uint64_t seed);

  /// The next 64 random bits.
  std::uint64_t nextU64();
  /// Uniform in [0, 1), 53 bits of resolution.
  double uniform01() { return static_cast<double>(nextU64() >> 11) * 0x1.0p-53; }
  /// Uniform in [a, b).
  double uniform(double a, double b) { return a + (b - a) * uniform01(); }
  /// Uniform integer in [0, n) without modulo bias; n > 0.
  std::uint64_t uniformIndex(std::uint64_t n);
  /// Uniform integer in [lo, hi], lo <= hi.
  std::int64_t uniformInt(std::int64_t lo, std::int64_t hi);
  /// Standard normal (Marsaglia polar method; the second value is cached).
  double normal();
  /// A direction uniform on the unit sphere S^(d-1), written into out (size d >= 1).
  void unitDirection(StateRef out);
  /// A point uniform in the unit ball B^d, written into out.
  void unitBall(StateRef out);

 private:
  std::uint64_t s_[4];
  double cachedNormal_ = 0.0;
  bool hasCachedNormal_ = false;
};

}  // namespace lesplan
