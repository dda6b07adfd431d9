#pragma once
// Small helpers shared by the tests.
#include <functional>
#include <string>

#include "lesplan/core/types.h"

namespace lesplan::testing {

/// The message of the lesplan::Error that f throws, or "" when it throws none.
inline std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace lesplan::testing
