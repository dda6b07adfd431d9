#include "lesplan/collision/cgal_collision_checker.h"

// CGAL's polygon code trips GCC 12's -Wmaybe-uninitialized in its own templates.
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/intersections.h>

#include <string>
#include <vector>

namespace lesplan {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point2 = Kernel::Point_2;
using Segment2 = Kernel::Segment_2;
using Rectangle = Kernel::Iso_rectangle_2;
using Polygon = CGAL::Polygon_2<Kernel>;
using Point3 = Kernel::Point_3;
using Segment3 = Kernel::Segment_3;
using Cuboid = Kernel::Iso_cuboid_3;

}  // namespace

class CgalCollisionChecker::Impl {
 public:
  explicit Impl(const PointWorld& world) : dimension_(world.dimension()) {
    for (const auto& b : world.boxes()) {
      if (dimension_ == 2) {
        rectangles_.emplace_back(Point2(b.lower[0], b.lower[1]), Point2(b.upper[0], b.upper[1]));
      } else {
        cuboids_.emplace_back(Point3(b.lower[0], b.lower[1], b.lower[2]),
                              Point3(b.upper[0], b.upper[1], b.upper[2]));
      }
    }
    for (std::size_t i = 0; i < world.polygons().size(); ++i) {
      Polygon p;
      for (const auto& v : world.polygons()[i]) p.push_back(Point2(v.x(), v.y()));
      if (!p.is_simple()) {
        throw Error("collision 'cgal': polygon " + std::to_string(i) + " is not simple");
      }
      polygons_.push_back(std::move(p));
    }
  }

  void requireDimension(ConstStateRef x) const {
    if (x.size() != dimension_) {
      throw Error("collision 'cgal': state has " + std::to_string(x.size()) +
                  " values, the point world has dimension " + std::to_string(dimension_));
    }
  }

  bool valid(ConstStateRef x) const {
    requireDimension(x);
    if (dimension_ == 3) {
      const Point3 p(x[0], x[1], x[2]);
      for (const auto& c : cuboids_) {
        if (!c.has_on_unbounded_side(p)) return false;
      }
      return true;
    }
    const Point2 p(x[0], x[1]);
    for (const auto& r : rectangles_) {
      if (!r.has_on_unbounded_side(p)) return false;
    }
    for (const auto& poly : polygons_) {
      if (poly.bounded_side(p) != CGAL::ON_UNBOUNDED_SIDE) return false;
    }
    return true;
  }

  bool validMotion(ConstStateRef a, ConstStateRef b) const {
    requireDimension(a);
    requireDimension(b);
    if (a == b) return valid(b);
    if (dimension_ == 3) {
      const Segment3 s(Point3(a[0], a[1], a[2]), Point3(b[0], b[1], b[2]));
      for (const auto& c : cuboids_) {
        if (CGAL::do_intersect(s, c)) return false;
      }
      return true;
    }
    const Segment2 s(Point2(a[0], a[1]), Point2(b[0], b[1]));
    for (const auto& r : rectangles_) {
      if (CGAL::do_intersect(s, r)) return false;
    }
    for (const auto& poly : polygons_) {
      // The closed segment meets the closed polygon iff it crosses or touches an edge, or lies
      // inside (then its endpoint a does).
      if (poly.bounded_side(s.source()) != CGAL::ON_UNBOUNDED_SIDE) return false;
      for (auto e = poly.edges_begin(); e != poly.edges_end(); ++e) {
        if (CGAL::do_intersect(s, *e)) return false;
      }
    }
    return true;
  }

 private:
  int dimension_;
  std::vector<Rectangle> rectangles_;
  std::vector<Polygon> polygons_;
  std::vector<Cuboid> cuboids_;
};

CgalCollisionChecker::CgalCollisionChecker(const PointWorld& world)
    : CollisionChecker(world.resolution(), false), impl_(std::make_unique<Impl>(world)) {}

CgalCollisionChecker::~CgalCollisionChecker() = default;

bool CgalCollisionChecker::doIsValid(ConstStateRef x) { return impl_->valid(x); }

bool CgalCollisionChecker::doIsValidMotion(ConstStateRef a, ConstStateRef b) {
  return impl_->validMotion(a, b);
}

}  // namespace lesplan
