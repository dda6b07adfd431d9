#pragma once
/// @file deadline.h
/// A point in time after which work stops: refinements return what they have, motion checks
/// give up (CollisionChecker::setDeadline).

#include <chrono>

namespace lesplan {

/// A point in time on the steady clock, or never.
class Deadline {
 public:
  /// `seconds` from now; seconds <= 0 (or NaN) is already expired, infinity never expires.
  [[nodiscard]] static Deadline after(double seconds);
  [[nodiscard]] static Deadline never() { return Deadline(); }
  [[nodiscard]] bool expired() const;
  [[nodiscard]] bool isNever() const { return never_; }

 private:
  Deadline() = default;
  bool never_ = true;
  std::chrono::steady_clock::time_point at_{};
};

}  // namespace lesplan
