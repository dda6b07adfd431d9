// collision_count: a fixed amount of collision-checking work, for instruction counts under
// callgrind (which the machine's load does not change):
//   valgrind --tool=callgrind --toggle-collect='*measured*'
//     build/release/collision/bench/collision_count ENV states|edges [COUNT] [bullet|spheres]
//     [deadline]
// states: COUNT uniform states within the joint limits (seeded); edges: COUNT edges of length
// eta from states valid for the backend that it finds collision-free, each checked in full.
// `deadline`: the measured checks run under a deadline that does not pass (as a planner's
// budget sets one), so motion checks poll the clock.
// Prints the answers' checksum, the work done and the backend's counters.
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "lesplan/collision/bullet_collision_checker.h"
#include "lesplan/collision/sphere_collision_checker.h"
#include "lesplan/core/rng.h"
#include "lesplan/robot/register_robot_environments.h"

namespace {

using namespace lesplan;

[[gnu::noinline]] std::size_t measuredStates(CollisionChecker& c, const std::vector<State>& s) {
  std::size_t ok = 0;
  for (const State& q : s) ok += c.isValid(q);
  return ok;
}

[[gnu::noinline]] std::size_t measuredEdges(CollisionChecker& c,
                                            const std::vector<std::pair<State, State>>& e) {
  std::size_t ok = 0;
  for (const auto& [a, b] : e) ok += c.isValidMotion(a, b);
  return ok;
}

std::unique_ptr<CollisionChecker> makeChecker(const RobotWorld& world, const std::string& kind) {
  if (kind == "bullet") return std::make_unique<BulletCollisionChecker>(world, world.resolution());
  return std::make_unique<SphereCollisionChecker>(world);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr,
                 "usage: collision_count ENV states|edges [COUNT] [bullet|spheres] [deadline]\n");
    return 2;
  }
  const std::string mode = argv[2];
  const std::size_t count = argc > 3 ? std::strtoul(argv[3], nullptr, 10) : 1000;
  const std::string kind = argc > 4 ? argv[4] : "spheres";
  auto env = loadRobotEnvironmentFile(robotDataDirectory() + "/" + argv[1] + ".yaml");
  const auto& world = dynamic_cast<const RobotWorld&>(*env->geometry);
  auto checker = makeChecker(world, kind);
  const RealVectorSpace& space = env->problem.space;
  Rng rng(2024);
  State q(space.dimension()), dir(space.dimension());
  std::vector<State> states;
  std::vector<std::pair<State, State>> edges;
  while (mode == "states" && states.size() < count) {
    space.sampleUniform(rng, q);
    states.push_back(q);
  }
  for (std::size_t tries = 0; mode == "edges" && edges.size() < count && tries < 1000 * count;
       ++tries) {
    space.sampleUniform(rng, q);
    if (!checker->isValid(q)) continue;
    rng.unitDirection(dir);
    State b = q + env->defaultEta * dir;
    space.clamp(b);
    if (checker->isValidMotion(q, b)) edges.emplace_back(q, b);
  }
  if (argc > 5 && std::string(argv[5]) == "deadline") checker->setDeadline(Deadline::after(1e6));
  const auto before = checker->counters();
  const std::size_t ok =
      mode == "states" ? measuredStates(*checker, states) : measuredEdges(*checker, edges);
  const auto after = checker->counters();
  std::printf("%s %s %s: %zu checks, %zu valid, %llu state checks\n", argv[1], kind.c_str(),
              mode.c_str(), mode == "states" ? states.size() : edges.size(), ok,
              static_cast<unsigned long long>(after.stateChecks - before.stateChecks));
  return 0;
}
