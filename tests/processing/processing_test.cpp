// Every built-in graph-processing module passes the processing conformance suite (tree invariants,
// costs, determinism; RRT#'s g-values against Dijkstra after every Replan; convergence on the
// unit-cost square for the optimal modules), each created through the registry.
#include "lesplan/lesplan.h"
#include "lesplan/testing/processing_conformance.h"

namespace {

const lesplan::Registries& builtins() { return lesplan::builtinRegistries(); }

}  // namespace

using lesplan::testing::ProcessingCase;
using lesplan::testing::ProcessingClaims;

LESPLAN_PROCESSING_CONFORMANCE(
    Builtin, builtins, ProcessingCase{"none", {}, {}, "none"},
    ProcessingCase{"rrt-star", {}, ProcessingClaims{.convergesToTheOptimum = true}, "rrt_star"},
    ProcessingCase{"rrt-sharp",
                   {},
                   ProcessingClaims{.gEqualsLmc = false,
                                    .promisingVerticesHaveDijkstraCosts = true,
                                    .convergesToTheOptimum = true},
                   "rrt_sharp"});
