#pragma once
/// @file cgal_collision_checker.h
/// The `cgal` backend: exact validity for a point robot among closed boxes (2-D, 3-D) and simple
/// polygons (2-D). CGAL is used only inside cgal_collision_checker.cpp.

#include <memory>

#include "lesplan/core/collision_checker.h"
#include "lesplan/robot/point_world.h"

namespace lesplan {

/// Exact predicates (CGAL::Exact_predicates_inexact_constructions_kernel) on the double inputs:
/// - isValid(x): x lies outside every obstacle; the boundary belongs to the obstacle.
/// - isValidMotion(a, b): the closed segment [a, b] meets no obstacle (do_intersect of the segment
///   with each box, each polygon edge, plus a point-in-polygon test), with no resolution: the
///   answer is exact, and a counts as well as b. resolution() reports the world's stated one.
///   Motion checks add no state checks to the counters.
/// Thread safety: the checker holds only immutable geometry besides the counters; one per thread.
class CgalCollisionChecker final : public CollisionChecker {
 public:
  /// Throws Error for a polygon that is not simple.
  explicit CgalCollisionChecker(const PointWorld& world);
  ~CgalCollisionChecker() override;

 protected:
  bool doIsValid(ConstStateRef x) override;
  bool doIsValidMotion(ConstStateRef a, ConstStateRef b) override;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lesplan
