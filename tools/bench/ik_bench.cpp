// Inverse kinematics of the Panda hand (7 joints): the time of one InverseKinematics::solve to the
// pose of a random configuration within the joint limits, from a random seed, with the default
// settings (1e-5 m, 1e-4 rad, restarts as needed). 1,000 (target, seed) pairs of a fixed seed are
// solved in turn; each solve is timed alone and the counters report the median and the 90th
// percentile of those times (microseconds), the fraction solved, and the mean iterations and
// attempts per solve.
// Run:  ik_bench --benchmark_min_time=2
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "lesplan/robot/inverse_kinematics.h"
#include "lesplan/robot/register_robot_environments.h"

namespace lesplan {
namespace {

State randomState(const RobotModel& m, Rng& rng) {
  State q(m.dof());
  for (int j = 0; j < q.size(); ++j) q[j] = rng.uniform(m.lower()[j], m.upper()[j]);
  return q;
}

void solvePandaPose(benchmark::State& state) {
  const RobotModel m =
      RobotModel::fromUrdfFile(robotDataDirectory() + "/panda.urdf",
                               {"panda_joint1", "panda_joint2", "panda_joint3", "panda_joint4",
                                "panda_joint5", "panda_joint6", "panda_joint7"});
  InverseKinematics ik(KinematicChain(m, "panda_hand"));
  Rng rng(1);
  constexpr std::size_t kPairs = 1000;
  std::vector<Eigen::Isometry3d> targets;
  std::vector<State> seeds;
  for (std::size_t k = 0; k < kPairs; ++k) {
    targets.push_back(ik.chain().pose(randomState(m, rng)));
    seeds.push_back(randomState(m, rng));
  }
  std::vector<double> micros;
  State q(m.dof());
  std::size_t k = 0, solved = 0, iterations = 0, attempts = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    const IkResult r = ik.solve(targets[k], seeds[k], rng, q);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(q.data());
    micros.push_back(std::chrono::duration<double, std::micro>(t1 - t0).count());
    solved += r.success ? 1 : 0;
    iterations += static_cast<std::size_t>(r.iterations);
    attempts += static_cast<std::size_t>(r.attempts);
    iterations += static_cast<std::size_t>(r.iterations);
    attempts += static_cast<std::size_t>(r.attempts);
    k = (k + 1) % kPairs;
  }
  std::sort(micros.begin(), micros.end());
  state.counters["median_us"] = micros[micros.size() / 2];
  state.counters["p90_us"] = micros[micros.size() * 9 / 10];
  const auto n = static_cast<double>(micros.size());
  state.counters["solved"] = static_cast<double>(solved) / n;
  state.counters["iterations"] = static_cast<double>(iterations) / n;
  state.counters["attempts"] = static_cast<double>(attempts) / n;
}
BENCHMARK(solvePandaPose)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace lesplan

BENCHMARK_MAIN();
