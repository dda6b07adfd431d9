// Every built-in backend that handles point worlds passes the collision conformance suite, created
// through the registry like any plugin's backend.
#include "lesplan/testing/collision_conformance.h"

#include "lesplan/lesplan.h"

namespace {

const lesplan::Registries& builtins() { return lesplan::builtinRegistries(); }

}  // namespace

using lesplan::testing::CollisionCase;

LESPLAN_COLLISION_CONFORMANCE(Builtin, builtins, CollisionCase{"bullet"},
                              CollisionCase{"bullet", {{"point_radius", 0.001}}, "bullet_sphere"},
                              CollisionCase{"cgal"});
