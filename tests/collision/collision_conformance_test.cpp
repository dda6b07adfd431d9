// Every built-in backend passes the collision conformance suite, created through the registry
// like any plugin's backend: point worlds for all; robot worlds for bullet and spheres. Bullet's
// tolerance, 2 mm, covers its 1 mm shape margins (box and cylinder edges rounded inwards) and its
// GJK/EPA depth tolerance: it misses penetrations of up to 1.5 mm on the suite's arm.
#include "lesplan/testing/collision_conformance.h"

#include "lesplan/lesplan.h"

namespace {

const lesplan::Registries& builtins() { return lesplan::builtinRegistries(); }

}  // namespace

using lesplan::testing::CollisionCase;

LESPLAN_COLLISION_CONFORMANCE(Builtin, builtins,
                              CollisionCase{.backend = "bullet", .robotShell = 2e-3},
                              CollisionCase{.backend = "bullet",
                                            .params = {{"point_radius", 0.001}},
                                            .label = "bullet_sphere",
                                            .robotShell = 2e-3},
                              CollisionCase{.backend = "cgal", .robotWorlds = false},
                              CollisionCase{.backend = "spheres"},
                              CollisionCase{.backend = "spheres", .params = {{"isa", "scalar"}}},
                              CollisionCase{.backend = "spheres",
                                            .params = {{"point_radius", 0.001}},
                                            .label = "spheres_sphere"});
