// Collision-checking cost on the paper's manipulator scenes (bullet backend):
//   FK             forward kinematics alone (Eigen, allocation-free)
//   Broadphase     FK + Bullet AABB updates + dynamic-tree pair search (no narrowphase)
//   StateCheck     isValid on uniform samples within the joint limits (mixed valid / invalid)
//   FreeStateCheck isValid on valid samples only (every broadphase pair goes to narrowphase)
//   EdgeCheck      isValidMotion on edges of length eta (1.2 Panda, 2.0 Baxter) from valid
//                  states, bisection order at the environment's resolution (0.05 rad)
//   spheres        the same on the spheres backend (generated spheres on the original volumes;
//                  *SphereModel: the shipped spherized robots); FreeEdgeCheck: edges of length
//                  eta that it finds collision-free, each checked in full
// Counters: states/edge = state checks per edge check; valid = fraction of valid answers.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "lesplan/collision/bullet_collision_checker.h"
#include "lesplan/collision/sphere_collision_checker.h"
#include "lesplan/core/rng.h"
#include "lesplan/robot/register_robot_environments.h"

namespace {

using namespace lesplan;

struct Fixture {
  std::unique_ptr<Environment> env;
  const RobotWorld* world = nullptr;
  std::unique_ptr<BulletCollisionChecker> checker;
  std::unique_ptr<SphereCollisionChecker> spheres;
  std::vector<State> uniform, valid;
  std::vector<std::pair<State, State>> edges;
};

Fixture& fixture(const std::string& name) {
  static std::map<std::string, Fixture> cache;
  auto it = cache.find(name);
  if (it != cache.end()) return it->second;
  Fixture f;
  f.env = loadRobotEnvironmentFile(robotDataDirectory() + "/" + name + ".yaml");
  f.world = dynamic_cast<const RobotWorld*>(f.env->geometry.get());
  f.checker = std::make_unique<BulletCollisionChecker>(*f.world, f.world->resolution());
  f.spheres = std::make_unique<SphereCollisionChecker>(*f.world);
  const RealVectorSpace& space = f.env->problem.space;
  Rng rng(2024);
  const int d = space.dimension();
  State q(d), dir(d);
  while (f.valid.size() < 1024) {
    space.sampleUniform(rng, q);
    if (f.uniform.size() < 1024) f.uniform.push_back(q);
    if (f.checker->isValid(q)) f.valid.push_back(q);
  }
  for (const State& a : f.valid) {
    rng.unitDirection(dir);
    State b = a + f.env->defaultEta * dir;
    space.clamp(b);
    f.edges.emplace_back(a, b);
  }
  return cache.emplace(name, std::move(f)).first->second;
}

void fk(benchmark::State& st, const std::string& name) {
  Fixture& f = fixture(name);
  std::vector<Eigen::Isometry3d> poses(static_cast<std::size_t>(f.world->robot().numLinks()));
  std::size_t i = 0;
  for (auto _ : st) {
    f.world->robot().forwardKinematics(f.uniform[i++ % f.uniform.size()], poses);
    benchmark::DoNotOptimize(poses.data());
  }
}

void broadphase(benchmark::State& st, const std::string& name) {
  Fixture& f = fixture(name);
  std::size_t i = 0;
  double pairs = 0;
  for (auto _ : st) pairs += f.checker->updateBroadphase(f.uniform[i++ % f.uniform.size()]);
  st.counters["pairs"] = pairs / static_cast<double>(st.iterations());
}

CollisionChecker& checkerOf(Fixture& f, bool spheres) {
  if (spheres) return *f.spheres;
  return *f.checker;
}

void stateCheck(benchmark::State& st, const std::string& name, bool freeOnly, bool spheres) {
  Fixture& f = fixture(name);
  const auto& states = freeOnly ? f.valid : f.uniform;
  CollisionChecker& c = checkerOf(f, spheres);
  std::size_t i = 0, ok = 0;
  for (auto _ : st) ok += c.isValid(states[i++ % states.size()]);
  st.counters["valid"] = static_cast<double>(ok) / static_cast<double>(st.iterations());
}

void edgeCheck(benchmark::State& st, const std::string& name, bool spheres) {
  Fixture& f = fixture(name);
  CollisionChecker& c = checkerOf(f, spheres);
  std::size_t i = 0, ok = 0;
  const auto before = c.counters();
  for (auto _ : st) {
    const auto& [a, b] = f.edges[i++ % f.edges.size()];
    ok += c.isValidMotion(a, b);
  }
  const auto after = c.counters();
  st.counters["valid"] = static_cast<double>(ok) / static_cast<double>(st.iterations());
  st.counters["states/edge"] = static_cast<double>(after.stateChecks - before.stateChecks) /
                               static_cast<double>(after.motionChecks - before.motionChecks);
}

/// Edges of length eta that the spheres backend finds collision-free, each checked in full.
void freeEdgeCheck(benchmark::State& st, const std::string& name) {
  Fixture& f = fixture(name);
  std::vector<std::pair<State, State>> free;
  for (const auto& e : f.edges) {
    if (f.spheres->isValid(e.first) && f.spheres->isValidMotion(e.first, e.second)) {
      free.push_back(e);
    }
  }
  if (free.empty()) {
    st.SkipWithError("no collision-free edge");
    return;
  }
  std::size_t i = 0, ok = 0;
  for (auto _ : st) {
    const auto& [a, b] = free[i++ % free.size()];
    ok += f.spheres->isValidMotion(a, b);
  }
  st.counters["valid"] = static_cast<double>(ok) / static_cast<double>(st.iterations());
  st.counters["edges"] = static_cast<double>(free.size());
}

}  // namespace

BENCHMARK_CAPTURE(fk, Panda, "panda-shelf");
BENCHMARK_CAPTURE(fk, Baxter, "baxter-pillar");
BENCHMARK_CAPTURE(broadphase, Panda, "panda-shelf");
BENCHMARK_CAPTURE(broadphase, Baxter, "baxter-pillar");
BENCHMARK_CAPTURE(stateCheck, Panda, "panda-shelf", false, false);
BENCHMARK_CAPTURE(stateCheck, PandaSpheres, "panda-shelf", false, true);
BENCHMARK_CAPTURE(stateCheck, Baxter, "baxter-pillar", false, false);
BENCHMARK_CAPTURE(stateCheck, BaxterSpheres, "baxter-pillar", false, true);
BENCHMARK_CAPTURE(stateCheck, PandaFree, "panda-shelf", true, false);
BENCHMARK_CAPTURE(stateCheck, PandaFreeSpheres, "panda-shelf", true, true);
BENCHMARK_CAPTURE(stateCheck, BaxterFree, "baxter-pillar", true, false);
BENCHMARK_CAPTURE(stateCheck, BaxterFreeSpheres, "baxter-pillar", true, true);
BENCHMARK_CAPTURE(stateCheck, PandaSphereModel, "panda-shelf-spheres", false, true);
BENCHMARK_CAPTURE(stateCheck, BaxterSphereModel, "baxter-pillar-spheres", false, true);
BENCHMARK_CAPTURE(freeEdgeCheck, PandaSphereModel, "panda-shelf-spheres");
BENCHMARK_CAPTURE(freeEdgeCheck, BaxterSphereModel, "baxter-pillar-spheres");
BENCHMARK_CAPTURE(edgeCheck, Panda, "panda-shelf", false);
BENCHMARK_CAPTURE(edgeCheck, PandaSpheres, "panda-shelf", true);
BENCHMARK_CAPTURE(edgeCheck, Baxter, "baxter-pillar", false);
BENCHMARK_CAPTURE(edgeCheck, BaxterSpheres, "baxter-pillar", true);

BENCHMARK_MAIN();
