// `lesplan plan`: one planner run on one environment, with a printed summary and output files.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "bench_lib/csv_text.h"
#include "bench_lib/write_file_atomically.h"
#include "cli_common.h"
#include "process_clock.h"
#include "trajectory_output.h"
#include "view/view_data.h"

namespace lesplan::cli {
namespace {

using bench::writeFileAtomically;

struct PlanOptions {
  EnvironmentOptions environment;
  std::string sampler = "informed";
  std::vector<std::string> samplerParams;
  std::string growth = "extend";
  std::vector<std::string> growthParams;
  std::string processing = "rrt-sharp";
  std::vector<std::string> processingParams;
  std::string collision;
  std::vector<std::string> collisionParams;
  std::string refinement = "none";
  std::vector<std::string> refinementParams;
  /// The pipeline settings given (PipelineOptions: --goal-bias, --eta, --seed, ...), checked
  /// when parsed.
  Params settings;
  double seconds = 5.0;
  std::uint64_t iterations = 0;  // 0: no iteration budget
  double targetCost = -kInfinity;
  std::string out;
  std::vector<std::string> plugins;
  bool quiet = false;
  TrajectoryOptions trajectory;
  bool json = false;  // --json: summaryJson() on stdout instead of the text
};

nlohmann::json jsonNumber(double v) {
  if (std::isfinite(v)) return v;
  return nullptr;  // JSON has no infinity: "no solution" is null
}

std::vector<double> toVector(const State& x) { return {x.data(), x.data() + x.size()}; }

/// The refinement's settings and statistics (only with a refinement, so that summaries without
/// one stay as they were): best_unrefined_cost next to best_cost, and a "refinement" object.
void addRefinementJson(nlohmann::json& j, const Planner& planner, const PipelineSpec& spec) {
  const PlannerStats& s = planner.stats();
  const RefinementStats& r = s.refinement;
  j["best_unrefined_cost"] = jsonNumber(s.bestUnrefinedCost);
  nlohmann::json params = nlohmann::json::object();
  const Params resolved = resolvedRefinementParams(registries(), spec.refinement);
  for (const auto& [key, value] : resolved.values()) params[key] = displayParamValue(value);
  j["refinement"] = {{"name", spec.refinement.name},
                     {"params", params},
                     {"refine_share", spec.refineShare},
                     {"calls", r.calls},
                     {"improvements", r.improvements},
                     {"skipped", r.skipped},
                     {"deadline_hits", r.deadlineHits},
                     {"rejected", r.rejected},
                     {"inserted_vertices", r.insertedVertices},
                     {"motion_checks", r.motionChecks},
                     {"time", r.seconds},
                     {"improvement", r.improvement}};
}

/// summary.json: the run's settings, statistics, module counters and best-cost trace, and the
/// process's wall time up to the end of planning (`processSeconds`, start-up included).
nlohmann::json summaryJson(const PlanOptions& o, const Environment& env, const Planner& planner,
                           const PipelineSpec& spec, double processSeconds,
                           const std::optional<TrajectorySetup>& setup,
                           const std::optional<TimedPath>& trajectory) {
  const PlannerStats& s = planner.stats();
  nlohmann::json j;
  j["env"] = env.name;
  j["dimension"] = env.problem.space.dimension();
  j["coordinates"] = env.coordinateNames();
  j["ignored_joints"] = env.ignoredJoints;
  j["warnings"] = env.warnings;
  j["sampler"] = o.sampler;
  j["growth"] = o.growth;
  j["processing"] = o.processing;
  j["collision"] = spec.collision.name.empty() ? env.defaultCollision : spec.collision.name;
  j["seed"] = planner.options().seed;
  j["eta"] = planner.options().eta;
  j["goal_bias"] = spec.goalBias;
  j["time_budget"] = jsonNumber(o.seconds);
  j["iteration_budget"] = o.iterations;
  j["first_solution_time"] = jsonNumber(s.firstSolutionTime);
  j["first_solution_iteration"] =
      std::isfinite(s.bestCost) ? nlohmann::json(s.firstSolutionIteration) : nlohmann::json();
  j["first_solution_cost"] = jsonNumber(s.firstSolutionCost);
  j["best_cost"] = jsonNumber(s.bestCost);
  j["path_cost"] = jsonNumber(planner.solutionPathCost());
  j["iterations"] = s.iterations;
  j["rewirings"] = s.rewirings;
  j["vertices"] = s.vertices;
  j["edges"] = s.edges;
  j["state_checks"] = s.stateChecks;
  j["motion_checks"] = s.motionChecks;
  j["planning_time"] = s.planningTime;
  j["process_seconds"] = processSeconds;
  j["start"] = toVector(env.problem.start);
  j["goal"] = toVector(env.problem.goal->representative());
  j["lower"] = toVector(env.problem.space.lower());
  j["upper"] = toVector(env.problem.space.upper());
  nlohmann::json counters = nlohmann::json::object();
  for (const auto& [name, value] : planner.moduleCounters()) counters[name] = value;
  j["counters"] = counters;
  nlohmann::json trace = nlohmann::json::array();
  for (const TracePoint& p : s.trace) {
    trace.push_back({{"time", p.time}, {"iteration", p.iteration}, {"cost", p.cost}});
  }
  j["trace"] = trace;
  if (spec.refinement.name != "none") addRefinementJson(j, planner, spec);
  if (setup) j["trajectory"] = trajectoryJson(*setup, trajectory);
  return j;
}

/// tree.csv: every vertex with its parent (-1 for none), cost-to-come g, lmc and state.
std::string treeCsv(const ConnectivityGraph& g, const std::vector<std::string>& names) {
  std::vector<std::string> header{"id", "parent", "g", "lmc"};
  header.insert(header.end(), names.begin(), names.end());
  std::string tree = bench::csvRecord(header);
  char buf[96];
  for (std::uint32_t i = 0; i < g.numVertices(); ++i) {
    const VertexId v(i);
    const VertexId p = g.parent(v);
    std::snprintf(buf, sizeof buf, "%u,%lld,%.17g,%.17g,", i,
                  p.valid() ? static_cast<long long>(p.value()) : -1LL, g.g(v), g.lmc(v));
    tree += buf;
    bench::appendCoordinates(tree, g.state(v));
    tree += "\n";
  }
  return tree;
}

/// costmap.csv of a 2-D environment: the state cost on a 200 x 200 grid of cell centres, for the
/// picture of the cost-map.
std::string costmapCsv(const Environment& env) {
  const int n = 200;
  const State& lo = env.problem.space.lower();
  const State& hi = env.problem.space.upper();
  std::string grid = "x0,x1,cost\n";
  char buf[96];
  State x(2);
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      x << lo[0] + (hi[0] - lo[0]) * (a + 0.5) / n, lo[1] + (hi[1] - lo[1]) * (b + 0.5) / n;
      std::snprintf(buf, sizeof buf, "%.9g,%.9g,%.9g\n", x[0], x[1],
                    env.problem.objective->stateCost(x));
      grid += buf;
    }
  }
  return grid;
}

/// Whether the blended trajectory `t` is collision-free under `checker` (the run's own): its
/// states every 0.01 s, and the motions between them (the lines of the path are the planned,
/// checked edges; the arcs of the blends are new).
bool collisionFree(const Trajectory& t, CollisionChecker& checker) {
  const double step = 0.01;
  const auto n = static_cast<std::size_t>(std::ceil(t.duration() / step));
  State previous = t.sample(0).position;
  for (std::size_t k = 1; k <= n; ++k) {
    const State q = t.sample(std::min(t.duration(), static_cast<double>(k) * step)).position;
    if (!checker.isValidMotion(previous, q)) return false;
    previous = q;
  }
  return true;
}

/// The files `plan --out` may write (a run writes some of them).
const std::vector<std::string> kOutputFiles = {"summary.json",    "path.csv",    "tree.csv",
                                               "trajectory.yaml", "costmap.csv", "scene.json",
                                               "robot.json"};

/// Writes summary.json, path.csv, tree.csv, and trajectory.yaml for robots (coordinates with
/// names) or costmap.csv in 2-D, into `dir`; removes the other files of kOutputFiles an earlier
/// run left there, so that the directory describes this run only. Returns summary.json's
/// document.
nlohmann::json writeOutputs(const std::filesystem::path& dir, const PlanOptions& o,
                            const Environment& env, Planner& planner, const PipelineSpec& spec,
                            double processSeconds, const std::optional<TrajectorySetup>& setup) {
  std::filesystem::create_directories(dir);
  for (const std::string& f : kOutputFiles) {
    if (f == "trajectory.yaml" && setup) continue;
    if (f == "costmap.csv" && env.problem.space.dimension() == 2) continue;
    if (f == "robot.json" && dynamic_cast<const RobotWorld*>(env.geometry.get())) continue;
    std::filesystem::remove(dir / f);
  }
  const std::vector<std::string> names = env.coordinateNames();
  // The run's statistics are taken before the trajectory is checked with the run's checker.
  nlohmann::json summary = summaryJson(o, env, planner, spec, processSeconds, std::nullopt, {});
  const std::optional<TimedPath> trajectory =
      setup ? parameterizePath(
                  *setup, planner.solutionPath(),
                  [&](const Trajectory& t) { return collisionFree(t, planner.collisionChecker()); })
            : std::nullopt;
  if (trajectory && !o.quiet && !o.json) {
    std::printf("trajectory: %.4f s, corners blended within %g%s\n",
                trajectory->trajectory.duration(), trajectory->trajectory.maxDeviation(),
                trajectory->halvings > 0 ? " (halved until collision-free)" : "");
  }
  if (setup) summary["trajectory"] = trajectoryJson(*setup, trajectory);
  writeFileAtomically(dir / "summary.json", summary.dump(2) + "\n");
  writeFileAtomically(dir / "path.csv", bench::pathCsv(names, planner.solutionPath()));
  writeFileAtomically(dir / "tree.csv", treeCsv(planner.graph(), names));
  if (setup) writeFileAtomically(dir / "trajectory.yaml", trajectoryYaml(*setup, trajectory));
  if (env.problem.space.dimension() == 2) writeFileAtomically(dir / "costmap.csv", costmapCsv(env));
  // What `lesplan view` draws: scene.json, and robot.json for robots.
  view::writeViewData(dir, env, planner, registries(), spec.collision);
  return summary;
}

void printSummary(const Environment& env, const PlanOptions& o, const Planner& planner,
                  double processSeconds) {
  const PlannerStats& s = planner.stats();
  std::printf("env %s  sampler %s  processing %s  seed %llu  eta %g\n", env.name.c_str(),
              o.sampler.c_str(), o.processing.c_str(),
              static_cast<unsigned long long>(planner.options().seed), planner.options().eta);
  if (std::isfinite(s.firstSolutionTime)) {
    std::printf("first solution: %.4f s (iteration %llu), cost %.6f\n", s.firstSolutionTime,
                static_cast<unsigned long long>(s.firstSolutionIteration), s.firstSolutionCost);
  } else {
    std::printf("first solution: none\n");
  }
  std::printf("best cost over time:\n");
  const std::size_t n = s.trace.size();
  const std::size_t stride = n > 20 ? (n + 19) / 20 : 1;
  for (std::size_t i = 0; i < n; ++i) {
    if (i % stride != 0 && i + 1 != n) continue;
    std::printf("  %10.4f s  iteration %8llu  cost %.6f\n", s.trace[i].time,
                static_cast<unsigned long long>(s.trace[i].iteration), s.trace[i].cost);
  }
  std::printf(
      "best cost %.6f  iterations %llu  rewirings %llu  vertices %llu  edges %llu  "
      "time %.3f s  (%.0f iterations/s)\n",
      s.bestCost, static_cast<unsigned long long>(s.iterations),
      static_cast<unsigned long long>(s.rewirings), static_cast<unsigned long long>(s.vertices),
      static_cast<unsigned long long>(s.edges), s.planningTime,
      s.planningTime > 0 ? static_cast<double>(s.iterations) / s.planningTime : 0.0);
  std::printf("process %.3f s wall since start (planning %.3f s of it)\n", processSeconds,
              s.planningTime);
  if (o.refinement != "none") {
    const RefinementStats& r = s.refinement;
    std::printf(
        "refinement %s: best unrefined cost %.6f  calls %llu  improvements %llu  skipped %llu  "
        "time %.3f s  improvement %.6f\n",
        o.refinement.c_str(), s.bestUnrefinedCost, static_cast<unsigned long long>(r.calls),
        static_cast<unsigned long long>(r.improvements), static_cast<unsigned long long>(r.skipped),
        r.seconds, r.improvement);
  }
}

/// --velocity-scaling, --acceleration-scaling, --joint-limits and --resample-dt.
void addTrajectoryOptions(CLI::App& cmd, TrajectoryOptions& t) {
  cmd.add_option("--velocity-scaling", t.velocityScaling,
                 "trajectory: fraction of the joints' velocity limits, in (0, 1] (default: the "
                 "request's max_velocity_scaling_factor, else 1)")
      ->check(realIn(0.0, 1.0, true));
  cmd.add_option("--acceleration-scaling", t.accelerationScaling,
                 "trajectory: fraction of the joints' acceleration limits, in (0, 1] (default: "
                 "the request's max_acceleration_scaling_factor, else 1)")
      ->check(realIn(0.0, 1.0, true));
  cmd.add_option("--joint-limits", t.jointLimits,
                 "trajectory: a MoveIt joint_limits.yaml (velocity and acceleration limits)");
  cmd.add_option("--path-tolerance", t.pathTolerance,
                 "trajectory: largest deviation of corner blends from the path (joint space; 0: "
                 "stop at each corner), halved until the trajectory is collision-free")
      ->capture_default_str()
      ->check(realIn(0.0, 10.0, false));
  cmd.add_option("--resample-dt", t.resampleDt,
                 "trajectory: time step of trajectory.yaml's points in seconds (besides every "
                 "waypoint)")
      ->capture_default_str()
      ->check(realIn(1e-6, kMaxFlagMagnitude, false));
}

/// A flag per pipeline setting of PipelineOptions::paramSet(): --NAME with '_' as '-', its doc
/// as help, its default shown; a value is checked by the setting's declaration when parsed.
void addPipelineSettings(CLI::App& cmd, const std::shared_ptr<PlanOptions>& o) {
  for (const ParamSpec& spec : PipelineOptions::paramSet().specs()) {
    std::string flag = "--" + spec.name;
    std::replace(flag.begin(), flag.end(), '_', '-');
    const auto check = [spec](std::string& text) -> std::string {
      return errorTextOf([&] { (void)checkParamValue(spec, text); });
    };
    cmd.add_option_function<std::string>(
           flag, [o, name = spec.name](const std::string& v) { o->settings.set(name, v); },
           spec.description)
        ->type_name(spec.type == ParamType::kDouble ? "FLOAT"
                    : spec.type == ParamType::kInt  ? "INT"
                    : spec.type == ParamType::kEnum ? "NAME"
                                                    : "VALUE")
        ->default_str(displayParamValue(spec.defaultValue))
        ->check(CLI::Validator(check, spec.typeSummary()));
  }
}

void runPlan(const PlanOptions& o) {
  loadPlugins(o.plugins);
  const std::unique_ptr<Environment> env = commandEnvironment(o.environment);
  PipelineSpec spec;
  spec.sampler = {o.sampler, parseAssignments(o.samplerParams)};
  spec.growth = {o.growth, parseAssignments(o.growthParams)};
  spec.processing = {o.processing, parseAssignments(o.processingParams)};
  spec.collision = {o.collision, parseAssignments(o.collisionParams)};
  spec.refinement = {o.refinement, parseAssignments(o.refinementParams)};
  const ParamSet<PipelineOptions>& settings = PipelineOptions::paramSet();
  static_cast<PipelineOptions&>(spec) =
      settings.read(resolveParams(settings.specs(), o.settings, settings.module()));
  if (!(o.seconds > 0.0)) throw Error("--time must be positive, got " + std::to_string(o.seconds));
  const std::unique_ptr<Planner> planner = buildPlanner(registries(), *env, spec);
  const std::optional<TrajectorySetup> setup = trajectorySetup(*env, o.trajectory);
  if (!o.out.empty()) prepareOutputDirectory(o.out, "--out");
  Termination t;
  t.seconds = o.seconds;
  if (o.iterations > 0) t.iterations = o.iterations;
  t.targetCost = o.targetCost;
  planner->run(t);
  const double processSeconds = cli::processSeconds();  // start-up to the end of planning
  const bool text = !o.quiet && !o.json;
  if (text) printSummary(*env, o, *planner, processSeconds);
  // --json prints what summary.json holds (with --out, the very document written there).
  nlohmann::json summary;
  if (!o.out.empty()) {
    summary = writeOutputs(o.out, o, *env, *planner, spec, processSeconds, setup);
    if (text)
      std::printf("wrote %s/{summary.json,path.csv,tree.csv%s%s,scene.json%s}\n", o.out.c_str(),
                  setup ? ",trajectory.yaml" : "",
                  env->problem.space.dimension() == 2 ? ",costmap.csv" : "",
                  dynamic_cast<const RobotWorld*>(env->geometry.get()) ? ",robot.json" : "");
  }
  if (o.json) {
    if (summary.is_null()) {
      summary = summaryJson(o, *env, *planner, spec, processSeconds, setup, std::nullopt);
    }
    std::cout << summary.dump(2) << "\n";
  }
  if (!std::isfinite(planner->stats().bestCost)) throw ExitStatus{1};  // no solution
}

}  // namespace

void addPlanCommand(CLI::App& app) {
  auto o = std::make_shared<PlanOptions>();
  auto* cmd = app.add_subcommand("plan", "plan once on an environment and report the result");
  addEnvironmentOptions(*cmd, std::shared_ptr<EnvironmentOptions>(o, &o->environment));
  cmd->add_option("--sampler", o->sampler, "sampler")->capture_default_str();
  cmd->add_option("--sampler-param", o->samplerParams, "sampler parameter key=value");
  cmd->add_option("--growth", o->growth, "graph-growth module")->capture_default_str();
  cmd->add_option("--growth-param", o->growthParams, "growth parameter key=value");
  cmd->add_option("--processing", o->processing, "graph-processing module")->capture_default_str();
  cmd->add_option("--processing-param", o->processingParams, "processing parameter key=value");
  cmd->add_option("--collision", o->collision, "collision backend (default: the environment's)");
  cmd->add_option("--collision-param", o->collisionParams, "collision parameter key=value");
  cmd->add_option("--refinement", o->refinement,
                  "path refinement on each new best solution: a module or stages joined by '+'")
      ->capture_default_str();
  cmd->add_option("--refinement-param", o->refinementParams,
                  "refinement parameter key=value (STAGE.key for a chain)");
  addPipelineSettings(*cmd, o);
  cmd->add_option("--time", o->seconds, "time budget in seconds (inf: none)")
      ->capture_default_str()
      ->check(realIn(0.0, kMaxFlagMagnitude, true, true));
  cmd->add_option("--iterations", o->iterations, "iteration budget (0: none)")
      ->check(unsignedAtLeast(0));
  cmd->add_option("--target-cost", o->targetCost,
                  "stop once the best cost is <= this (finite; default: no target)")
      ->check(realIn(-kMaxFlagMagnitude, kMaxFlagMagnitude, false));
  cmd->add_option("--out", o->out,
                  "directory for summary.json, path.csv, tree.csv and the data of `lesplan view`");
  addTrajectoryOptions(*cmd, o->trajectory);
  cmd->add_option("--plugin", o->plugins, "plugin shared library to load (repeatable)");
  cmd->add_flag("--quiet", o->quiet, "print nothing (warnings still go to stderr)");
  cmd->add_flag("--json", o->json,
                "print only the run's summary (what summary.json holds) as JSON on stdout");
  cmd->callback([o] { runPlan(*o); });
}

}  // namespace lesplan::cli
