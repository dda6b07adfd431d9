// Counts heap allocations per planner iteration in steady state (after a warm-up), for
// BENCHMARKS.md. Replaces the global operator new of this program only.
#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <new>

#include "lesplan/core/rng.h"
#include "lesplan/lesplan.h"

namespace {
std::atomic<std::uint64_t> allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

/// Allocations per state check and per motion check of the collision backends on the arms.
void countCollisionChecks(const lesplan::Registries& registries) {
  using namespace lesplan;
  std::printf("\n%-22s %-8s %14s %15s\n", "env", "backend", "allocs/state", "allocs/motion");
  for (const char* env : {"panda-shelf-spheres", "baxter-pillar-spheres"}) {
    auto environment = registries.environments.create(env, {});
    for (const char* backend : {"spheres", "bullet"}) {
      auto checker = registries.collision.create(backend, {}, *environment);
      const RealVectorSpace& space = environment->problem.space;
      Rng rng(1);
      State a(space.dimension()), b(space.dimension()), dir(space.dimension());
      for (int i = 0; i < 100; ++i) {  // warm-up: scratch buffers reach their size
        space.sampleUniform(rng, a);
        (void)checker->isValid(a);
      }
      constexpr int kChecks = 2000;
      std::uint64_t before = allocations.load();
      for (int i = 0; i < kChecks; ++i) {
        space.sampleUniform(rng, a);
        (void)checker->isValid(a);
      }
      const std::uint64_t states = allocations.load() - before;
      before = allocations.load();
      for (int i = 0; i < kChecks; ++i) {
        space.sampleUniform(rng, a);
        rng.unitDirection(dir);
        b = a + environment->defaultEta * dir;
        space.clamp(b);
        (void)checker->isValidMotion(a, b);
      }
      const std::uint64_t motions = allocations.load() - before;
      std::printf("%-22s %-8s %14.3f %15.3f\n", env, backend, static_cast<double>(states) / kChecks,
                  static_cast<double>(motions) / kChecks);
    }
  }
}

int main(int argc, char** argv) {
  using namespace lesplan;
  Registries registries;
  registerBuiltins(registries);
  const char* envs[] = {"potential-2d", "potential-6d"};
  const char* samplers[] = {"uniform", "informed", "relevant-region", "les"};
  const char* processings[] = {"rrt-star", "rrt-sharp"};
  const std::uint64_t warmup = argc > 1 ? std::strtoull(argv[1], nullptr, 10) : 10000;
  const std::uint64_t measured = 2000;
  std::printf("%-14s %-16s %-10s %12s %14s %12s\n", "env", "sampler", "processing", "allocs/iter",
              "vertices/iter", "edges/iter");
  for (const char* env : envs) {
    for (const char* sampler : samplers) {
      if (!registries.samplers.contains(sampler)) continue;
      for (const char* processing : processings) {
        auto environment = registries.environments.create(env, {});
        PipelineSpec spec;
        spec.sampler = {sampler, {}};
        spec.processing = {processing, {}};
        auto planner = buildPlanner(registries, *environment, spec);
        Termination t;
        t.iterations = warmup;
        planner->run(t);
        const auto v0 = planner->graph().numVertices(), e0 = planner->graph().numEdges();
        const std::uint64_t before = allocations.load();
        for (std::uint64_t i = 0; i < measured; ++i) planner->iterate();
        const std::uint64_t n = allocations.load() - before;
        std::printf("%-14s %-16s %-10s %12.3f %14.3f %12.2f\n", env, sampler, processing,
                    static_cast<double>(n) / measured,
                    static_cast<double>(planner->graph().numVertices() - v0) / measured,
                    static_cast<double>(planner->graph().numEdges() - e0) / measured);
      }
    }
  }
  countCollisionChecks(registries);
  return 0;
}
