// Linked into a program that carries the OMPL backend in-process (lesplan_bench_ompl_linked):
// before main() (or when the library holding this file is loaded), hands
// liblesplan_bench_ompl.so's entry points to the bench tools, which then load no file.
#include "bench_lib/ompl_backend_api.h"

namespace {

[[maybe_unused]] const bool kProvided =
    (lesplan::bench::provideOmplBackend(lesplan_bench_ompl_backend()), true);

}  // namespace
