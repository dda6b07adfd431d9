#pragma once
/// @file collision_checker.h
/// State and motion validity: the collision-checker interface and the `none` backend.

#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include "lesplan/core/deadline.h"
#include "lesplan/core/types.h"

namespace lesplan {

/// The most states one motion check may test: a resolution that would need more on the longest
/// edge a planner can make is refused at set-up (requireResolutionFor). 10^6 states take about a
/// second with the slowest backend (Bullet, ~1 us per state on the Panda), so that no single
/// check outlasts a planning budget by much, and they keep the bisection's index arithmetic far
/// from overflow.
inline constexpr std::uint64_t kMaxStatesPerMotion = 1'000'000;

/// Counters of a collision checker.
struct CollisionCounters {
  std::uint64_t stateChecks = 0;   ///< states checked (including those inside motion checks)
  std::uint64_t motionChecks = 0;  ///< motions (edges) checked
};

/// The two bodies of a contact: robot link names, or a link and a scene obstacle (the obstacle's
/// name; "<cloud>[i]" names point i of a point cloud when the backend can tell which). Empty
/// names: the backend found the state invalid but cannot say which bodies meet.
using ContactPair = std::pair<std::string, std::string>;

/// State validity and straight-motion validity. Contract:
/// - isValid(x): x is collision-free (bounds are the planner's business, not the checker's).
/// - isValidMotion(a, b): every state of the segment is valid, checked at spacing <= resolution()
///   (backends with exact segment tests ignore the resolution). Endpoints are assumed checked by
///   the caller (b is checked too, a is not). The default orders the checks by bisection
///   (VAMP-style raking: midpoint first, then quarter points, ...) so that a collision is found
///   early. A motion needing more than kMaxStatesPerMotion states is an Error.
/// - contact(x): why x is invalid, for reports (not the planner's hot path): nullopt exactly when
///   isValid(x) would be true, else a colliding pair (ContactPair). Not counted in counters().
/// - setDeadline(d): motion checks that use the resolution stop once d has passed (the default
///   polls it every kDeadlinePollStates states) and report the motion invalid, so an expired
///   planning budget never waits for a long check and never accepts an edge it did not check.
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
  /// A colliding pair at x, or nullopt when x is valid (see the contract above).
  [[nodiscard]] std::optional<ContactPair> contact(ConstStateRef x) { return doContact(x); }
  [[nodiscard]] double resolution() const { return resolution_; }
  [[nodiscard]] const CollisionCounters& counters() const { return counters_; }

  /// States between two polls of the deadline in the default motion check.
  static constexpr std::uint64_t kDeadlinePollStates = 64;
  /// The deadline of motion checks (Deadline::never() by default; the planner sets its budget).
  void setDeadline(const Deadline& deadline) { deadline_ = deadline; }
  [[nodiscard]] const Deadline& deadline() const { return deadline_; }

  /// The number of states a motion of length `length` is checked at: ceil(length / resolution),
  /// at least 1. Throws Error for a length that is not finite and >= 0, or one that needs more
  /// than kMaxStatesPerMotion states.
  [[nodiscard]] std::uint64_t statesFor(double length) const;
  /// Throws Error (naming the resolution, the length and the limit) unless a motion of length
  /// `longestEdge` (the longest a planner makes: the diagonal of its space) needs at most
  /// kMaxStatesPerMotion states. Backends with exact motion tests accept every finite length.
  void requireResolutionFor(double longestEdge) const;

 protected:
  /// Throws Error unless resolution > 0 and finite. `sampledMotions`: whether motion checks test
  /// states at the resolution (false for backends with exact segment tests, whose motions need
  /// no limit on their number of states).
  explicit CollisionChecker(double resolution, bool sampledMotions = true);

  virtual bool doIsValid(ConstStateRef x) = 0;
  /// Default: bisection order over ceil(||b - a|| / resolution) segments, b included.
  virtual bool doIsValidMotion(ConstStateRef a, ConstStateRef b);
  /// Default: nullopt when doIsValid(x), else a pair of empty names (the backend names no bodies).
  virtual std::optional<ContactPair> doContact(ConstStateRef x);
  /// For backends that count state checks done inside their own motion checks.
  void addStateChecks(std::uint64_t n) { counters_.stateChecks += n; }

 private:
  double resolution_;
  bool sampledMotions_;
  CollisionCounters counters_;
  State scratch_;
  Deadline deadline_ = Deadline::never();
};

/// Obstacle-free space: every state and motion is valid.
class NoCollisionChecker final : public CollisionChecker {
 public:
  NoCollisionChecker() : CollisionChecker(1.0, false) {}

 protected:
  bool doIsValid(ConstStateRef) override { return true; }
  bool doIsValidMotion(ConstStateRef, ConstStateRef) override { return true; }
};

}  // namespace lesplan
