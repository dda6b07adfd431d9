// The time to a first solution on MoveIt problem sets, in one process: what the profile of the
// bidirectional phase runs (BENCHMARKS.md, "Where the first solution's microseconds go").
//
//   first_solution_profile SETS_DIR URDF SRDF GROUP GROWTH [ETA=1] [SEEDS=1] [REPEATS=3]
//                          [RESOLUTION=0.01] [GOAL_BIAS]
//                          [SAMPLER=informed, or NAME:KEY=VALUE]
//
// Every SETS_DIR/SCENARIO/sceneNNNN.yaml + requestNNNN.yaml pair is loaded once (collision
// `spheres`, resolution 0.01); per seed, a planner (informed sampler, rrt-sharp, goal bias
// GOAL_BIAS (default: the pipelines'), the growth module GROWTH) is built REPEATS times and run
// until its first solution (or 1 s;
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

/// The command line: SETS_DIR URDF SRDF GROUP GROWTH [ETA] [SEEDS] [REPEATS] [RESOLUTION]
/// [GOAL_BIAS] [SAMPLER], and FIRST_SOLUTION_PROFILE_SECONDS (the run limit, default 1 s).
struct ProfileArgs {
  std::string urdf, srdf, group, growth;
  double eta = 1.0;
  int seeds = 1;
  int repeats = 3;
  double resolution = 0.01;
  double goalBias = PipelineOptions{}.goalBias;
  std::string sampler = "informed";
  double seconds = 1.0;
  bool rows = false;  ///< FIRST_SOLUTION_PROFILE_ROWS: one line per run on stderr
};

ProfileArgs parseArgs(int argc, char** argv) {
  ProfileArgs a;
  a.urdf = argv[2];
  a.srdf = argv[3];
  a.group = argv[4];
  a.growth = argv[5];
  if (argc > 6) a.eta = std::stod(argv[6]);
  if (argc > 7) a.seeds = std::stoi(argv[7]);
  if (argc > 8) a.repeats = std::stoi(argv[8]);
  if (argc > 9) a.resolution = std::stod(argv[9]);
  if (argc > 10) a.goalBias = std::stod(argv[10]);
  if (argc > 11) a.sampler = argv[11];
  if (const char* limit = std::getenv("FIRST_SOLUTION_PROFILE_SECONDS"))
    a.seconds = std::stod(limit);
  a.rows = std::getenv("FIRST_SOLUTION_PROFILE_ROWS") != nullptr;
  return a;
}

/// The pipeline of one run: the growth, the sampler (NAME or NAME:KEY=VALUE), the goal bias.
PipelineSpec pipelineOf(const ProfileArgs& a, int seed) {
  PipelineSpec pipeline;
  pipeline.growth = {a.growth, {}};
  pipeline.sampler = {a.sampler.substr(0, a.sampler.find(':')), {}};
  if (const auto colon = a.sampler.find(':'); colon != std::string::npos) {
    const std::string kv = a.sampler.substr(colon + 1);
    pipeline.sampler.params.set(kv.substr(0, kv.find('=')),
                                std::string(kv.substr(kv.find('=') + 1)));
  }
  pipeline.goalBias = a.goalBias;
  pipeline.seed = static_cast<std::uint64_t>(seed);
  return pipeline;
}

/// Every problem of one scenario's folder, each seed run `repeats` times (the last run kept);
/// prints the scenario's line on stdout (and with `rows` one line per run on stderr).
void profileScenario(const fs::path& dir, const ProfileArgs& a) {
  std::vector<double> times;
  Counts counts;
  int unsolved = 0;
  for (const MoveItProblemFiles& files : listProblemSet(dir.string())) {
    MoveItProblemSpec spec;
    spec.urdf = a.urdf;
    spec.srdf = a.srdf;
    spec.group = a.group;
    spec.scene = files.scene;
    spec.request = files.request;
    spec.collision = "spheres";
    spec.eta = a.eta;
    spec.resolution = a.resolution;
    const auto env = makeMoveItEnvironment(spec);
    for (int seed = 1; seed <= a.seeds; ++seed) {
      double t = 0.0;
      PlannerStats last;
      for (int r = 0; r < a.repeats; ++r) {
        auto planner = buildPlanner(builtinRegistries(), *env, pipelineOf(a, seed));
        t = measuredRun(*planner, a.seconds);
        last = planner->stats();
      }
      counts.add(last);
      if (a.rows) {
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
      1e6 * quantile(times, 0.5), 1e6 * quantile(times, 0.95), 1e6 * quantile(times, 1.0), unsolved,
      quantile(counts.iterations, 0.5), quantile(counts.motions, 0.5),
      quantile(counts.states, 0.5));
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
  const ProfileArgs args = parseArgs(argc, argv);
  std::vector<fs::path> scenarios;
  for (const auto& e : fs::directory_iterator(argv[1])) {
    if (e.is_directory()) scenarios.push_back(e.path());
  }
  std::sort(scenarios.begin(), scenarios.end());
  try {
    for (const fs::path& dir : scenarios) profileScenario(dir, args);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "first_solution_profile: error: %s\n", e.what());
    return 2;
  }
  return 0;
}
