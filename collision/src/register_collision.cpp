#include "lesplan/collision/register_collision.h"

#include "lesplan/collision/bullet_collision_checker.h"
#include "lesplan/collision/cgal_collision_checker.h"
#include "lesplan/core/collision_checker.h"
#include "lesplan/core/problem.h"
#include "lesplan/robot/point_world.h"
#include "lesplan/robot/robot_world.h"

namespace lesplan {
namespace {

std::string geometryKind(const Environment& env) {
  return env.geometry ? env.geometry->kind() : std::string("none");
}

}  // namespace

void registerCollisionBackends(Registries& registries) {
  registries.collision.add(
      {"none",
       "obstacle-free space: every state and motion is valid",
       {},
       [](const Params&, const Environment&) { return std::make_unique<NoCollisionChecker>(); }});
  registries.collision.add(
      {"bullet",
       "Bullet: robot link volumes (URDF primitives, convex meshes) posed by forward kinematics "
       "against the scene, self-collision with an allowed-collision matrix; point robots as "
       "spheres; motions by bisection at `resolution`",
       {{"resolution", ParamType::kDouble, 0.0,
         "edge-check spacing in state units; 0 = the environment's stated resolution"},
        {"point_radius", ParamType::kDouble, 0.0, "point worlds: radius of the robot sphere"}},
       [](const Params& p, const Environment& env) -> std::unique_ptr<CollisionChecker> {
         const double given = p.getDouble("resolution");
         if (given < 0) throw Error("collision 'bullet': resolution must be >= 0 (0 = default)");
         if (const auto* robot = dynamic_cast<const RobotWorld*>(env.geometry.get())) {
           return std::make_unique<BulletCollisionChecker>(*robot,
                                                           given > 0 ? given : robot->resolution());
         }
         if (const auto* point = dynamic_cast<const PointWorld*>(env.geometry.get())) {
           return std::make_unique<BulletCollisionChecker>(
               *point, given > 0 ? given : point->resolution(), p.getDouble("point_radius"));
         }
         throw Error("collision 'bullet' needs robot or point geometry; environment '" + env.name +
                     "' has " + geometryKind(env));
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
