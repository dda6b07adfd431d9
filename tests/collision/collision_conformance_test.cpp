// Every built-in backend that handles point worlds passes the conformance suite.
#include "lesplan/collision/collision_conformance.h"

#include "lesplan/collision/bullet_collision_checker.h"
#include "lesplan/collision/cgal_collision_checker.h"

namespace {

using lesplan::Environment;
using lesplan::PointWorld;
using lesplan::conformance::Backend;

const PointWorld& pointWorld(const Environment& env) {
  return dynamic_cast<const PointWorld&>(*env.geometry);
}

}  // namespace

LESPLAN_INSTANTIATE_COLLISION_CONFORMANCE(
    Builtin,
    Backend{"bullet",
            [](const Environment& env, double resolution) {
              return std::make_unique<lesplan::BulletCollisionChecker>(pointWorld(env), resolution);
            }},
    Backend{"bullet_sphere",
            [](const Environment& env, double resolution) {
              return std::make_unique<lesplan::BulletCollisionChecker>(pointWorld(env), resolution,
                                                                       0.001);
            }},
    Backend{"cgal", [](const Environment& env, double) {
              return std::make_unique<lesplan::CgalCollisionChecker>(pointWorld(env));
            }});
