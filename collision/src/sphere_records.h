#pragma once
/// @file sphere_records.h
/// How the `spheres` backend's data packs transforms and spheres into float records (private to
/// lesplan::collision; see sphere_kernel.h for the layouts).

#include <Eigen/Geometry>
#include <vector>

namespace lesplan::spheres {

/// 12 floats: row-major rotation, then translation.
inline void putTransform(const Eigen::Isometry3d& t, std::vector<float>& out) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out.push_back(static_cast<float>(t.linear()(i, j)));
  }
  for (int i = 0; i < 3; ++i) out.push_back(static_cast<float>(t.translation()[i]));
}

inline void putSphere(const Eigen::Vector3d& c, double r, std::vector<float>& out) {
  out.insert(out.end(), {static_cast<float>(c.x()), static_cast<float>(c.y()),
                         static_cast<float>(c.z()), static_cast<float>(r)});
}

}  // namespace lesplan::spheres
