#include "lesplan/robot/point_world.h"

#include <cmath>

namespace lesplan {

PointWorld::PointWorld(int dimension, std::vector<AxisBox> boxes,
                       std::vector<std::vector<Eigen::Vector2d>> polygons, double resolution)
    : dimension_(dimension),
      boxes_(std::move(boxes)),
      polygons_(std::move(polygons)),
      resolution_(resolution) {
  if (dimension != 2 && dimension != 3) {
    throw Error("point world: dimension must be 2 or 3, got " + std::to_string(dimension));
  }
  for (std::size_t i = 0; i < boxes_.size(); ++i) {
    const auto& b = boxes_[i];
    if (b.lower.size() != dimension || b.upper.size() != dimension || !b.lower.allFinite() ||
        !b.upper.allFinite() || !(b.lower.array() < b.upper.array()).all()) {
      throw Error("point world: box " + std::to_string(i) + " needs finite lower < upper of size " +
                  std::to_string(dimension));
    }
  }
  if (dimension != 2 && !polygons_.empty()) throw Error("point world: polygons need dimension 2");
  for (std::size_t i = 0; i < polygons_.size(); ++i) {
    if (polygons_[i].size() < 3) {
      throw Error("point world: polygon " + std::to_string(i) + " has fewer than 3 vertices");
    }
    for (const auto& v : polygons_[i]) {
      if (!v.allFinite()) throw Error("point world: polygon " + std::to_string(i) + " not finite");
    }
  }
  if (!(resolution > 0) || !std::isfinite(resolution)) {
    throw Error("point world: resolution must be > 0");
  }
}

}  // namespace lesplan
