#pragma once
/// @file point_world.h
/// WorldGeometry of a point robot among obstacles in R^2 or R^3.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "lesplan/core/problem.h"

namespace lesplan {

/// An axis-aligned box [lower, upper] (closed), of the world's dimension.
struct AxisBox {
  State lower;
  State upper;
};

/// A point robot (the configuration is its position) among closed obstacles: axis-aligned boxes
/// (2-D or 3-D) and, in 2-D, simple polygons (vertices in order, either orientation; the edge from
/// the last vertex back to the first closes it). A state on an obstacle's boundary is in collision.
/// Immutable; share freely between threads.
class PointWorld final : public WorldGeometry {
 public:
  static constexpr const char* kKind = "point";

  /// Throws Error unless dimension is 2 or 3, every box has that dimension with lower < upper,
  /// polygons appear only in 2-D with >= 3 finite vertices, and resolution > 0 (the stated
  /// edge-check spacing for backends that sample motions).
  PointWorld(int dimension, std::vector<AxisBox> boxes,
             std::vector<std::vector<Eigen::Vector2d>> polygons, double resolution);

  [[nodiscard]] std::string kind() const override { return kKind; }
  [[nodiscard]] int dimension() const { return dimension_; }
  [[nodiscard]] const std::vector<AxisBox>& boxes() const { return boxes_; }
  [[nodiscard]] const std::vector<std::vector<Eigen::Vector2d>>& polygons() const {
    return polygons_;
  }
  [[nodiscard]] double resolution() const { return resolution_; }

 private:
  int dimension_;
  std::vector<AxisBox> boxes_;
  std::vector<std::vector<Eigen::Vector2d>> polygons_;
  double resolution_;
};

}  // namespace lesplan
