#pragma once
// Helpers of the robot-description tests: temporary folders, environment variables, the fixture
// package and comparing vertex sets.
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Core>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "test_util.h"

namespace lesplan::testing {

/// tests/data (compiled in).
inline std::filesystem::path testDataDir() { return LESPLAN_TEST_DATA_DIR; }
/// The fixture package tests/data/lesplan_test_description.
inline std::filesystem::path fixturePackage() { return testDataDir() / "lesplan_test_description"; }

/// Sets (or, with nullopt, unsets) an environment variable for the scope; restores it after.
class ScopedEnv final {
 public:
  ScopedEnv(std::string name, const std::optional<std::string>& value) : name_(std::move(name)) {
    if (const char* old = std::getenv(name_.c_str())) old_ = old;
    if (value) {
      ::setenv(name_.c_str(), value->c_str(), 1);
    } else {
      ::unsetenv(name_.c_str());
    }
  }
  ~ScopedEnv() {
    if (old_) {
      ::setenv(name_.c_str(), old_->c_str(), 1);
    } else {
      ::unsetenv(name_.c_str());
    }
  }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  std::string name_;
  std::optional<std::string> old_;
};

/// The 8 corners of the axis-aligned box [lo, hi].
inline std::vector<Eigen::Vector3d> boxCorners(const Eigen::Vector3d& lo,
                                               const Eigen::Vector3d& hi) {
  std::vector<Eigen::Vector3d> out;
  for (int i = 0; i < 8; ++i) {
    out.emplace_back((i & 4) ? hi.x() : lo.x(), (i & 2) ? hi.y() : lo.y(),
                     (i & 1) ? hi.z() : lo.z());
  }
  return out;
}

/// Expects `actual` to be `expected` as a set, each vertex within `tol` (files hold floats).
inline void expectSameVertices(const std::vector<Eigen::Vector3d>& actual,
                               const std::vector<Eigen::Vector3d>& expected,
                               const std::string& what, double tol = 1e-6) {
  ASSERT_EQ(actual.size(), expected.size()) << what;
  for (const auto& e : expected) {
    bool found = false;
    for (const auto& a : actual) found = found || (a - e).norm() < tol;
    EXPECT_TRUE(found) << what << ": no vertex near (" << e.transpose() << ")";
  }
}

}  // namespace lesplan::testing
