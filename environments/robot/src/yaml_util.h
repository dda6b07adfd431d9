#pragma once
// Internal helpers for reading YAML with one-line errors (not installed).

#include <yaml-cpp/yaml.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "lesplan/core/types.h"

namespace lesplan::yaml_util {

inline double number(const YAML::Node& n, const std::string& what) {
  if (!n || !n.IsScalar()) throw Error(what + ": expected a number");
  try {
    return n.as<double>();
  } catch (const YAML::Exception&) {
    throw Error(what + ": '" + n.Scalar() + "' is not a number");
  }
}

inline std::vector<double> numbers(const YAML::Node& n, const std::string& what) {
  if (!n || !n.IsSequence()) throw Error(what + ": expected a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.push_back(number(n[i], what + "[" + std::to_string(i) + "]"));
  }
  return out;
}

inline Eigen::Vector3d vec3(const YAML::Node& n, const std::string& what) {
  const auto v = numbers(n, what);
  if (v.size() != 3) throw Error(what + ": expected 3 numbers, got " + std::to_string(v.size()));
  return {v[0], v[1], v[2]};
}

inline State state(const YAML::Node& n, const std::string& what) {
  const auto v = numbers(n, what);
  State s(static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) s[static_cast<Eigen::Index>(i)] = v[i];
  return s;
}

inline std::string string(const YAML::Node& n, const std::string& what) {
  if (!n || !n.IsScalar()) throw Error(what + ": expected a string");
  return n.Scalar();
}

/// URDF convention: R = Rz(yaw) Ry(pitch) Rx(roll).
inline Eigen::Matrix3d rpyMatrix(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

}  // namespace lesplan::yaml_util
