// The built-in growth module, Extend with each near-set rule, passes the growth conformance suite,
// created through the registry.
#include "lesplan/testing/growth_conformance.h"

#include "lesplan/lesplan.h"

namespace {

const lesplan::Registries& builtins() { return lesplan::builtinRegistries(); }

}  // namespace

using lesplan::testing::GrowthCase;

LESPLAN_GROWTH_CONFORMANCE(Builtin, builtins,
                           GrowthCase{"extend", {{"near", std::string("radius")}}, true},
                           GrowthCase{"extend", {{"near", std::string("k")}}},
                           GrowthCase{"extend",
                                      {{"near", std::string("k")}, {"rewire_factor", 2.0}}});
