// The time to a first solution on MoveIt problem sets, in one process: what the profile of the
// bidirectional phase runs (BENCHMARKS.md, "Where the first solution's microseconds go").
//
//   first_solution_profile SETS_DIR URDF SRDF GROUP GROWTH [ETA=1] [SEEDS=1] [REPEATS=3]
//                          [RESOLUTION=0.01] [GOAL_BIAS=0.05]
//                          [SAMPLER=informed, or NAME:KEY=VALUE]
//
// Every SETS_DIR/SCENARIO/sceneNNNN.yaml + requestNNNN.yaml pair is loaded once (collision
// `spheres`, resolution 0.01); per seed, a planner (informed sampler, rrt-sharp, goal bias 0.05,
// the growth module GROWTH) is built REPEATS times and run until its first solution (or 1 s;
// FIRST_SOLUTION_PROFILE_SECONDS=S in the environment sets another limit, e.g. under callgrind,
// where runs are slower), so that later runs see warm caches; the last run's planning time is
// kept. Prints one line per scenario (median, 95th percentile, worst, unsolved) and, under
// callgrind, only the planning runs are counted (FIRST_SOLUTION_PROFILE_ROWS=1 in the
// environment also prints one row per run on stderr: scenario,id,seed,us,iterations,motion
// checks,state checks): valgrind --tool=callgrind --toggle-collect='*measuredRun*' ...
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "lesplan/core/process_memory.h"
#include "lesplan/lesplan.h"
#include "lesplan/robot/moveit_environment.h"

namespace {

using namespace lesplan;
namespace fs = std::filesystem;

/// Runs until the first solution or `seconds`; not inlined, so that callgrind can count it
/// alone.
__attribute__((noinline)) double measuredRun(Planner& planner, double seconds) {
  Termination t;
  t.seconds = seconds;
  t.targetCost = 1e300;  // any solution ends the run
  return planner.run(t).firstSolutionTime;
}

/// Per-run counts: iterations, motion checks, state checks (a backend's kernel lanes).
struct Counts {
  std::vector<double> iterations, motions, states;
  void add(const PlannerStats& s) {
    iterations.push_back(static_cast<double>(s.iterations));
    motions.push_back(static_cast<double>(s.motionChecks));
    states.push_back(static_cast<double>(s.stateChecks));
  }
};

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}

}  // namespace

int main(int argc, char** argv) {
  retainFreedMemory();
  if (argc < 6) {
    std::fprintf(stderr,
                 "usage: first_solution_profile SETS_DIR URDF SRDF GROUP GROWTH [ETA] [SEEDS] "
                 "[REPEATS] [RESOLUTION] [GOAL_BIAS] [SAMPLER]\n");
    return 2;
  }
  const double eta = argc > 6 ? std::stod(argv[6]) : 1.0;
  const int seeds = argc > 7 ? std::stoi(argv[7]) : 1;
  const int repeats = argc > 8 ? std::stoi(argv[8]) : 3;
  const double resolution = argc > 9 ? std::stod(argv[9]) : 0.01;
  const double goalBias = argc > 10 ? std::stod(argv[10]) : 0.05;
  const std::string sampler = argc > 11 ? argv[11] : "informed";
  const char* limit = std::getenv("FIRST_SOLUTION_PROFILE_SECONDS");
  const double seconds = limit != nullptr ? std::stod(limit) : 1.0;
  std::vector<fs::path> scenarios;
  for (const auto& e : fs::directory_iterator(argv[1])) {
    if (e.is_directory()) scenarios.push_back(e.path());
  }
  std::sort(scenarios.begin(), scenarios.end());
  try {
    for (const fs::path& dir : scenarios) {
      std::vector<double> times;
      Counts counts;
      int unsolved = 0;
      for (const MoveItProblemFiles& files : listProblemSet(dir.string())) {
        MoveItProblemSpec spec;
        spec.urdf = argv[2];
        spec.srdf = argv[3];
        spec.group = argv[4];
        spec.scene = files.scene;
        spec.request = files.request;
        spec.collision = "spheres";
        spec.eta = eta;
        spec.resolution = resolution;
        const auto env = makeMoveItEnvironment(spec);
        for (int seed = 1; seed <= seeds; ++seed) {
          double t = 0.0;
          PlannerStats last;
          for (int r = 0; r < repeats; ++r) {
            PipelineSpec pipeline;
            pipeline.growth = {argv[5], {}};
            pipeline.sampler = {sampler.substr(0, sampler.find(':')), {}};
            if (const auto colon = sampler.find(':'); colon != std::string::npos) {
              const std::string kv = sampler.substr(colon + 1);
              pipeline.sampler.params.set(kv.substr(0, kv.find('=')),
                                          std::string(kv.substr(kv.find('=') + 1)));
            }
            pipeline.goalBias = goalBias;
            pipeline.seed = static_cast<std::uint64_t>(seed);
            auto planner = buildPlanner(builtinRegistries(), *env, pipeline);
            t = measuredRun(*planner, seconds);
            last = planner->stats();
          }
          counts.add(last);
          if (std::getenv("FIRST_SOLUTION_PROFILE_ROWS") != nullptr) {
            std::fprintf(stderr, "%s,%s,%d,%.1f,%llu,%llu,%llu\n", dir.filename().c_str(),
                         files.id.c_str(), seed, 1e6 * t,
                         static_cast<unsigned long long>(last.iterations),
                         static_cast<unsigned long long>(last.motionChecks),
                         static_cast<unsigned long long>(last.stateChecks));
          }
          if (t < 1e300) {
            times.push_back(t);
          } else {
            ++unsolved;
          }
        }
      }
      std::printf(
          "%-12s runs %4zu  median %8.1f us  p95 %8.1f us  max %9.1f us  unsolved %d  "
          "medians: iterations %.0f, motion checks %.0f, state checks %.0f\n",
          dir.filename().c_str(), times.size() + static_cast<std::size_t>(unsolved),
          1e6 * quantile(times, 0.5), 1e6 * quantile(times, 0.95), 1e6 * quantile(times, 1.0),
          unsolved, quantile(counts.iterations, 0.5), quantile(counts.motions, 0.5),
          quantile(counts.states, 0.5));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "first_solution_profile: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
