#include "lesplan/collision/register_collision.h"

#include "lesplan/collision/bullet_collision_checker.h"
#include "lesplan/collision/cgal_collision_checker.h"
#include "lesplan/collision/sphere_collision_checker.h"
#include "lesplan/core/collision_checker.h"
#include "lesplan/core/problem.h"
#include "lesplan/robot/point_world.h"
#include "lesplan/robot/robot_world.h"

namespace lesplan {
namespace {

std::string geometryKind(const Environment& env) {
  return env.geometry ? env.geometry->kind() : std::string("none");
}

/// The parameters of the `bullet` backend.
struct BulletBackendOptions {
  double resolution = 0.0;   ///< resolution (0: the environment's)
  double pointRadius = 0.0;  ///< point_radius

  static const ParamSet<BulletBackendOptions>& paramSet() {
    static const ParamSet<BulletBackendOptions> set =
        ParamSet<BulletBackendOptions>("collision 'bullet'")
            .add("resolution", &BulletBackendOptions::resolution, ParamRange::atLeast(0.0),
                 "edge-check spacing; 0 = the environment's stated resolution", "state units")
            .add("point_radius", &BulletBackendOptions::pointRadius, ParamRange::atLeast(0.0),
                 "point worlds: radius of the robot sphere", "state units");
    return set;
  }
};

std::unique_ptr<CollisionChecker> makeBullet(const BulletBackendOptions& o,
                                             const Environment& env) {
  if (const auto* robot = dynamic_cast<const RobotWorld*>(env.geometry.get())) {
    return std::make_unique<BulletCollisionChecker>(
        *robot, o.resolution > 0 ? o.resolution : robot->resolution());
  }
  if (const auto* point = dynamic_cast<const PointWorld*>(env.geometry.get())) {
    return std::make_unique<BulletCollisionChecker>(
        *point, o.resolution > 0 ? o.resolution : point->resolution(), o.pointRadius);
  }
  throw Error("collision 'bullet' needs robot or point geometry; environment '" + env.name +
              "' has " + geometryKind(env));
}

std::unique_ptr<CollisionChecker> makeSpheres(const SphereCheckerOptions& o,
                                              const Environment& env) {
  if (const auto* robot = dynamic_cast<const RobotWorld*>(env.geometry.get())) {
    return std::make_unique<SphereCollisionChecker>(*robot, o);
  }
  if (const auto* point = dynamic_cast<const PointWorld*>(env.geometry.get())) {
    return std::make_unique<SphereCollisionChecker>(*point, o);
  }
  throw Error("collision 'spheres' needs robot or point geometry; environment '" + env.name +
              "' has " + geometryKind(env));
}

}  // namespace

void registerCollisionBackends(Registries& registries) {
  registries.collision.add(
      {"none",
       "obstacle-free space: every state and motion is valid",
       {},
       [](const Params&, const Environment&) { return std::make_unique<NoCollisionChecker>(); }});
  const auto& bullet = BulletBackendOptions::paramSet();
  registries.collision.add(
      {"bullet",
       "Bullet: robot link volumes (URDF primitives, convex meshes) posed by forward kinematics "
       "against the scene, self-collision with an allowed-collision matrix; point robots as "
       "spheres; motions by bisection at `resolution`",
       bullet.specs(),
       [&bullet](const Params& p, const Environment& env) -> std::unique_ptr<CollisionChecker> {
         return makeBullet(bullet.read(p), env);
       }});
  const auto& spheres = SphereCheckerOptions::paramSet();
  registries.collision.add(
      {"spheres",
       "SIMD spheres (float32, AVX2 8 lanes or scalar): the robot as spheres per link (the "
       "URDF's spheres, or generated to cover its other volumes) posed by vectorised forward "
       "kinematics against boxes, spheres, cylinders, capsules, convex polytopes and point "
       "clouds; motions 8 states per call in bisection order at `resolution`",
       spheres.specs(),
       [&spheres](const Params& p, const Environment& env) -> std::unique_ptr<CollisionChecker> {
         return makeSpheres(spheres.read(p), env);
       }});
  registries.collision.add(
      {"cgal",
       "CGAL exact predicates: a point robot among boxes (2-D, 3-D) and simple polygons (2-D); "
       "exact segment tests for motions (no resolution)",
       {},
       [](const Params&, const Environment& env) -> std::unique_ptr<CollisionChecker> {
         if (const auto* point = dynamic_cast<const PointWorld*>(env.geometry.get())) {
           return std::make_unique<CgalCollisionChecker>(*point);
         }
         throw Error("collision 'cgal' handles point worlds only; environment '" + env.name +
                     "' has " + geometryKind(env) + " geometry");
       }});
}

}  // namespace lesplan
