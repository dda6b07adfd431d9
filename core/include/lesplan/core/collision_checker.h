#pragma once
/// @file collision_checker.h
/// State and motion validity: the collision-checker interface and the `none` backend.

#include <cstdint>

#include "lesplan/core/types.h"

namespace lesplan {

/// Counters of a collision checker.
struct CollisionCounters {
  std::uint64_t stateChecks = 0;   ///< states checked (including those inside motion checks)
  std::uint64_t motionChecks = 0;  ///< motions (edges) checked
};

/// State validity and straight-motion validity. Contract:
/// - isValid(x): x is collision-free (bounds are the planner's business, not the checker's).
/// - isValidMotion(a, b): every state of the segment is valid, checked at spacing <= resolution()
///   (backends with exact segment tests ignore the resolution). Endpoints are assumed checked by
///   the caller (b is checked too, a is not). The default orders the checks by bisection
///   (VAMP-style raking: midpoint first, then quarter points, ...) so that a collision is found
///   early.
/// Thread safety: a checker is used by one planner thread (counters and scratch are
/// unsynchronised); make one per trial.
class CollisionChecker {
 public:
  virtual ~CollisionChecker() = default;
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  [[nodiscard]] bool isValid(ConstStateRef x) {
    ++counters_.stateChecks;
    return doIsValid(x);
  }
  [[nodiscard]] bool isValidMotion(ConstStateRef a, ConstStateRef b) {
    ++counters_.motionChecks;
    return doIsValidMotion(a, b);
  }
  [[nodiscard]] double resolution() const { return resolution_; }
  [[nodiscard]] const CollisionCounters& counters() const { return counters_; }

 protected:
  /// Throws Error unless resolution > 0 and finite.
  explicit CollisionChecker(double resolution);

  virtual bool doIsValid(ConstStateRef x) = 0;
  /// Default: bisection order over ceil(||b - a|| / resolution) segments, b included.
  virtual bool doIsValidMotion(ConstStateRef a, ConstStateRef b);
  /// For backends that count state checks done inside their own motion checks.
  void addStateChecks(std::uint64_t n) { counters_.stateChecks += n; }

 private:
  double resolution_;
  CollisionCounters counters_;
  State scratch_;
};

/// Obstacle-free space: every state and motion is valid.
class NoCollisionChecker final : public CollisionChecker {
 public:
  NoCollisionChecker() : CollisionChecker(1.0) {}

 protected:
  bool doIsValid(ConstStateRef) override { return true; }
  bool doIsValidMotion(ConstStateRef, ConstStateRef) override { return true; }
};

}  // namespace lesplan
