#include "bullet_shapes.h"

namespace lesplan::bullet {

btTransform toBullet(const Eigen::Isometry3d& t) {
  const Eigen::Matrix3d& r = t.linear();
  return btTransform(
      btMatrix3x3(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2)),
      btVector3(t.translation().x(), t.translation().y(), t.translation().z()));
}

std::unique_ptr<btCollisionShape> makeShape(const CollisionPrimitive& p, double inflate) {
  using T = CollisionPrimitive::Type;
  std::unique_ptr<btCollisionShape> s;
  switch (p.type) {
    case T::kBox:
      s = std::make_unique<btBoxShape>(
          btVector3(p.size.x() / 2 + inflate, p.size.y() / 2 + inflate, p.size.z() / 2 + inflate));
      s->setMargin(kMargin);
      break;
    case T::kSphere:
      s = std::make_unique<btSphereShape>(p.size.x() + inflate);
      break;
    case T::kCylinder:
      s = std::make_unique<btCylinderShapeZ>(
          btVector3(p.size.x() + inflate, p.size.x() + inflate, p.size.y() / 2 + inflate));
      s->setMargin(kMargin);
      break;
    case T::kCapsule:
      // A capsule is a segment's Minkowski sum with a ball: padding grows its radius exactly.
      s = std::make_unique<btCapsuleShapeZ>(p.size.x() + inflate, p.size.y());
      break;
    case T::kCone:
      // btConeShapeZ is centred at half height with its apex at +z, as SolidPrimitive CONE. Its
      // margin lies outside the cone (as a hull's), so the padding goes there: the shape is the
      // exact Minkowski sum of the cone and a ball of radius `inflate`. Growing the radius and
      // height instead, as for the cylinder, would not cover the ball around the apex.
      s = std::make_unique<btConeShapeZ>(p.size.x(), p.size.y());
      s->setMargin(kMargin + inflate);
      break;
    case T::kConvexMesh: {
      auto hull = std::make_unique<btConvexHullShape>();
      for (const auto& v : p.vertices) hull->addPoint(btVector3(v.x(), v.y(), v.z()), false);
      hull->recalcLocalAabb();
      hull->optimizeConvexHull();
      hull->setMargin(kMargin + inflate);
      s = std::move(hull);
      break;
    }
  }
  return s;
}

}  // namespace lesplan::bullet
