#pragma once
/// @file allowed_collision_matrix.h
/// Link pairs exempt from self-collision checks.

#include <string>
#include <utility>
#include <vector>

#include "lesplan/robot/robot_model.h"

namespace lesplan {

/// A symmetric matrix over the links of a robot: allowed(i, j) means the pair (i, j) is never
/// checked for self-collision (adjacent links, pairs that always or never touch). A pair is
/// checked unless allowed. Stored as YAML:
/// ```
/// robot: panda
/// samples: 10000
/// seed: 1
/// allowed:
///   - [panda_link0, panda_link1, adjacent]
///   - [panda_link0, panda_link5, never]
/// ```
class AllowedCollisionMatrix final {
 public:
  explicit AllowedCollisionMatrix(int numLinks = 0);

  [[nodiscard]] int numLinks() const { return n_; }
  /// Exempts the pair (i, j) (either order) from checks; `reason` is kept for saving.
  void allow(int i, int j, const std::string& reason = "");
  [[nodiscard]] bool allowed(int i, int j) const {
    return i == j || bits_[static_cast<std::size_t>(i * n_ + j)] != 0;
  }
  /// The allowed pairs (i < j) with their reasons.
  [[nodiscard]] const std::vector<std::pair<std::pair<int, int>, std::string>>& entries() const {
    return entries_;
  }

  /// Reads the matrix for `robot` from a YAML file. Throws Error for an unreadable file or a link
  /// name the robot does not have.
  static AllowedCollisionMatrix fromYamlFile(const std::string& path, const RobotModel& robot);
  /// Writes the matrix (with header fields samples and seed) to `path`; throws Error on failure.
  void saveYamlFile(const std::string& path, const RobotModel& robot, int samples,
                    unsigned long long seed) const;

 private:
  int n_;
  std::vector<char> bits_;
  std::vector<std::pair<std::pair<int, int>, std::string>> entries_;
};

/// Links exempt by construction: each link with collision geometry and its nearest ancestor with
/// collision geometry (links without geometry are skipped over), plus pairs of links rigidly
/// attached to each other (no movable joint between them).
[[nodiscard]] AllowedCollisionMatrix adjacentLinkPairs(const RobotModel& robot);

}  // namespace lesplan
