#pragma once
// The small-budget mode of the slow tests in sanitizer builds.
#include <cstdint>

namespace lesplan::testing {

/// True in sanitizer builds (LESPLAN_SANITIZED: LESPLAN_SANITIZE=ON, the debug and sanitize
/// presets), where slow tests run a small budget so that the sanitizer pass fits CI's time.
#ifdef LESPLAN_SANITIZED
inline constexpr bool kSanitizedBuild = true;
#else
inline constexpr bool kSanitizedBuild = false;
#endif

/// A test's amount of work: n in a normal build, n / divisor (at least 1) in a sanitizer build.
/// The oracles stay the same; only the number of cases, iterations or trials shrinks.
inline std::uint64_t testBudget(std::uint64_t n, std::uint64_t divisor = 10) {
  if (!kSanitizedBuild) return n;
  return n / divisor > 0 ? n / divisor : 1;
}

}  // namespace lesplan::testing
