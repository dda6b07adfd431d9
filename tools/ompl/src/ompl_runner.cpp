#include "lesplan/ompl/ompl_runner.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <mutex>

#include "lesplan/lesplan.h"
#include "lesplan/ompl/ompl_adapter.h"

namespace lesplan::ompl_backend {

namespace ob = ::ompl::base;
namespace og = ::ompl::geometric;

namespace {

using Clock = std::chrono::steady_clock;

/// Serialises OMPL's process-wide seeding and everything that creates OMPL RNGs before solve().
std::mutex gSeedMutex;

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

void requireKnownPlanner(const std::string& name) {
  const auto& names = omplPlannerNames();
  if (std::find(names.begin(), names.end(), name) == names.end()) {
    throw Error("unknown OMPL planner '" + name + "'" + didYouMean(name, names) +
                " (known: " + joined(names) + ")");
  }
}

ob::PlannerPtr makePlanner(const std::string& name, const ob::SpaceInformationPtr& si) {
  requireKnownPlanner(name);
  if (name == "RRTsharp") return std::make_shared<og::RRTsharp>(si);
  if (name == "RRTXstatic") return std::make_shared<og::RRTXstatic>(si);
  if (name == "InformedRRTstar") return std::make_shared<og::InformedRRTstar>(si);
  if (name == "RRTstar") return std::make_shared<og::RRTstar>(si);
  if (name == "BITstar") return std::make_shared<og::BITstar>(si);
  if (name == "ABITstar") return std::make_shared<og::ABITstar>(si);
  return std::make_shared<og::AITstar>(si);
}

std::string formatDouble(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

/// OMPL's ParamSet takes strings; booleans are "0"/"1".
std::string toOmplValue(const ParamValue& value) {
  if (const auto* b = std::get_if<bool>(&value)) return *b ? "1" : "0";
  if (const auto* i = std::get_if<std::int64_t>(&value)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&value)) return formatDouble(*d);
  const std::string& s = std::get<std::string>(value);
  if (s == "true") return "1";
  if (s == "false") return "0";
  return s;
}

/// Applies `params` through the planner's ParamSet; with `onlyKnown`, silently skips keys the
/// planner does not have (the defaults), otherwise such keys are errors.
void applyParams(ob::Planner& planner, const Params& params, bool onlyKnown,
                 const std::string& context) {
  ob::ParamSet& set = planner.params();
  for (const auto& [key, value] : params.values()) {
    if (!set.hasParam(key)) {
      if (onlyKnown) continue;
      std::vector<std::string> names;
      set.getParamNames(names);
      std::sort(names.begin(), names.end());
      throw Error(context + ": unknown parameter '" + key + "'" + didYouMean(key, names) +
                  " (OMPL's parameters of " + planner.getName() + ": " + joined(names) + ")");
    }
    const std::string text = toOmplValue(value);
    bool accepted = false;
    std::string why;
    try {
      accepted = set.setParam(key, text);
    } catch (const std::exception& e) {  // OMPL's lexical conversions throw ompl::Exception
      why = std::string(" (") + e.what() + ")";
    }
    if (!accepted) throw Error(context + ": OMPL rejected " + key + " = '" + text + "'" + why);
  }
}

std::vector<std::pair<std::string, std::string>> settingsOf(const ob::Planner& planner) {
  std::map<std::string, std::string> values;
  // BIT*'s deprecated getters warn when read; reading every parameter is not a user error.
  const ::ompl::msg::LogLevel level = ::ompl::msg::getLogLevel();
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_ERROR);
  planner.params().getParams(values);
  ::ompl::msg::setLogLevel(level);
  return {values.begin(), values.end()};
}

/// Silences OMPL's "Random number generation already started" error of later setSeed calls.
void seedOmpl(std::uint32_t seed) {
  const ::ompl::msg::LogLevel level = ::ompl::msg::getLogLevel();
  ::ompl::msg::setLogLevel(::ompl::msg::LOG_NONE);
  ::ompl::RNG::setSeed(seed);
  ::ompl::msg::setLogLevel(level);
}

/// OMPL's INFORM messages ("Starting planning with ...") once per trial are noise in benchmarks.
void quietOmplOnce() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (::ompl::msg::getLogLevel() < ::ompl::msg::LOG_WARN) {
      ::ompl::msg::setLogLevel(::ompl::msg::LOG_WARN);
    }
  });
}

double parseCost(const std::string& text) {
  if (text.empty()) return kInfinity;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || std::isnan(v)) return kInfinity;
  return v;
}

std::optional<std::uint64_t> parseCount(const std::string& text) {
  std::uint64_t v = 0;
  const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
  if (r.ec != std::errc()) return std::nullopt;
  return v;
}

/// Reads best cost, iterations and vertices of a running planner. Typed accessors where the
/// planner class has them (full precision: the progress properties print 6 decimals), otherwise
/// OMPL's progress properties ("best cost REAL|DOUBLE", "iterations INTEGER", "motions INTEGER",
/// "current graph vertices INTEGER"); a quantity the planner does not report stays unset.
/// BIT*/ABIT* report no "iterations" property: their public numIterations() (one pass of the edge
/// queue, not comparable to an RRT iteration) is used.
struct ProgressReaders {
  std::function<double()> bestCost;
  std::function<std::optional<std::uint64_t>()> iterations;
  std::function<std::optional<std::uint64_t>()> vertices;

  explicit ProgressReaders(const ob::Planner& planner) {
    const auto& props = planner.getPlannerProgressProperties();
    const auto find = [&props](std::initializer_list<const char*> keys) {
      for (const char* k : keys) {
        auto it = props.find(k);
        if (it != props.end()) return it->second;
      }
      return ob::Planner::PlannerProgressProperty{};
    };
    const auto countOf = [](ob::Planner::PlannerProgressProperty p)
        -> std::function<std::optional<std::uint64_t>()> {
      if (!p) return {};
      return [p] { return parseCount(p()); };
    };
    if (const auto* x = dynamic_cast<const og::RRTXstatic*>(&planner)) {
      bestCost = [x] { return x->bestCost().value(); };
      iterations = [x] { return std::optional<std::uint64_t>(x->numIterations()); };
    } else if (const auto* r = dynamic_cast<const og::RRTstar*>(&planner)) {
      bestCost = [r] { return r->bestCost().value(); };
      iterations = [r] { return std::optional<std::uint64_t>(r->numIterations()); };
    } else if (const auto* b = dynamic_cast<const og::BITstar*>(&planner)) {
      bestCost = [b] { return b->bestCost().value(); };
      iterations = [b] { return std::optional<std::uint64_t>(b->numIterations()); };
    } else if (const auto* a = dynamic_cast<const og::AITstar*>(&planner)) {
      bestCost = [a] { return a->bestCost().value(); };
    }
    if (!bestCost) {
      if (auto p = find({"best cost REAL", "best cost DOUBLE"})) {
        bestCost = [p] { return parseCost(p()); };
      }
    }
    if (!iterations) iterations = countOf(find({"iterations INTEGER"}));
    vertices = countOf(find({"motions INTEGER", "current graph vertices INTEGER"}));
  }

  [[nodiscard]] OmplProgress sample(double time, const CollisionChecker& checker) const {
    OmplProgress p;
    p.time = time;
    if (bestCost) p.bestCost = bestCost();
    if (!std::isfinite(p.bestCost)) p.bestCost = kInfinity;
    if (iterations) p.iterations = iterations();
    if (vertices) p.vertices = vertices();
    p.stateChecks = checker.counters().stateChecks;
    p.motionChecks = checker.counters().motionChecks;
    return p;
  }
};

std::unique_ptr<CollisionChecker> makeChecker(const Registries& registries,
                                              const Environment& environment,
                                              const ModuleSpec& collision) {
  const std::string name = collision.name.empty() ? environment.defaultCollision : collision.name;
  return registries.collision.create(name, collision.params, environment);
}

double resolveEta(const Environment& environment, const std::optional<double>& eta) {
  const double e = eta && *eta > 0.0 ? *eta : environment.defaultEta;
  if (!(e > 0.0) || !std::isfinite(e)) throw Error("ompl: the range eta must be positive");
  return e;
}

/// Creates and configures the planner on the adapter (defaults, then the user's parameters).
ob::PlannerPtr configuredPlanner(OmplAdapter& adapter, const OmplTrialSpec& spec, double eta) {
  const std::string context = std::string(kPipelinePrefix) + spec.planner;
  ob::PlannerPtr planner = makePlanner(spec.planner, adapter.spaceInformation());
  Params defaults = defaultOmplParams(eta);
  if (spec.goalBias) defaults.set("goal_bias", *spec.goalBias);
  applyParams(*planner, defaults, /*onlyKnown=*/true, context);
  applyParams(*planner, spec.params, /*onlyKnown=*/false, context);
  return planner;
}

/// Throws unless the planner is known and the time budget and progress period are positive.
void requireRunnable(const OmplTrialSpec& spec) {
  requireKnownPlanner(spec.planner);
  if (!(spec.seconds > 0.0) || std::isnan(spec.seconds)) {
    throw Error("ompl:" + spec.planner + ": the time budget must be positive");
  }
  if (!(spec.period > 0.0) || !std::isfinite(spec.period)) {
    throw Error("ompl:" + spec.planner + ": the progress period must be positive");
  }
}

/// The adapter and the configured, set-up planner of one run.
struct SeededPlanner {
  std::unique_ptr<OmplAdapter> adapter;
  ob::PlannerPtr planner;
};

/// Seeds OMPL with `omplSeed`, then creates everything that owns an OMPL RNG (see the header's
/// caveat), under the process-wide seeding lock.
SeededPlanner seededPlanner(const Registries& registries, const Environment& environment,
                            const OmplTrialSpec& spec, double eta, std::uint32_t omplSeed) {
  std::lock_guard<std::mutex> lock(gSeedMutex);
  seedOmpl(omplSeed);
  SeededPlanner out;
  out.adapter = std::make_unique<OmplAdapter>(environment,
                                              makeChecker(registries, environment, spec.collision));
  out.planner = configuredPlanner(*out.adapter, spec, eta);
  out.adapter->simpleSetup().setPlanner(out.planner);
  out.adapter->simpleSetup().setup();
  return out;
}

/// Runs solve() for spec.seconds of planning time, sampling progress on the spec.period grid
/// (and once at the end) into `result.progress` and `progress`; the planning-time stopwatch is
/// paused while a sample is taken. Records the first solution (from the intermediate-solution
/// callback, or first seen on the grid), the planning time and the status.
class SampledSolve final {
 public:
  SampledSolve(const SeededPlanner& run, const OmplTrialSpec& spec, const OmplProgressFn& progress,
               OmplRunResult& result)
      : run_(run),
        spec_(spec),
        progress_(progress),
        result_(result),
        readers_(*run.planner),
        checker_(run.adapter->collision()) {}

  void solve() {
    const ob::ProblemDefinitionPtr& pdef = run_.adapter->problemDefinition();
    pdef->setIntermediateSolutionCallback(
        [this](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost cost) {
          if (!std::isfinite(result_.firstSolutionCost) && std::isfinite(cost.value())) {
            result_.firstSolutionTime = planningTime();
            result_.firstSolutionCost = cost.value();
          }
        });
    const ob::PlannerTerminationCondition ptc([this]() -> bool { return stopAt(planningTime()); });
    result_.progress.reserve(static_cast<std::size_t>(std::ceil(spec_.seconds / spec_.period)) + 8);
    start_ = Clock::now();
    ob::PlannerStatus status;
    try {
      status = run_.planner->solve(ptc);
    } catch (const ::ompl::Exception& e) {
      pdef->setIntermediateSolutionCallback({});
      throw Error("ompl:" + spec_.planner + ": " + e.what());
    }
    result_.planningTime = planningTime();
    takeSample(result_.planningTime);
    pdef->setIntermediateSolutionCallback({});
    result_.status =
        static_cast<OmplStatus>(static_cast<int>(ob::PlannerStatus::StatusType(status)));
  }

 private:
  [[nodiscard]] double planningTime() const {
    return std::chrono::duration<double>(Clock::now() - start_ - paused_).count();
  }

  /// The termination condition at planning time `t`: samples when `t` reached the grid.
  bool stopAt(double t) {
    if (t >= nextSample_) {
      takeSample(t);
      nextSample_ = (std::floor(t / spec_.period) + 1.0) * spec_.period;
    }
    return t >= spec_.seconds;
  }

  void takeSample(double time) {
    const Clock::time_point t0 = Clock::now();
    OmplProgress p = readers_.sample(time, checker_);
    if (std::isfinite(p.bestCost) && !std::isfinite(result_.firstSolutionCost)) {
      // Planners that do not report intermediate solutions: first seen on the grid.
      result_.firstSolutionTime = time;
      result_.firstSolutionCost = p.bestCost;
    }
    result_.progress.push_back(p);
    if (progress_) progress_(p);
    paused_ += Clock::now() - t0;
  }

  const SeededPlanner& run_;
  const OmplTrialSpec& spec_;
  const OmplProgressFn& progress_;
  OmplRunResult& result_;
  const ProgressReaders readers_;
  CollisionChecker& checker_;
  Clock::time_point start_;
  Clock::duration paused_{0};
  double nextSample_ = spec_.period;
};

/// Iterations, vertices, edges and collision counters of the finished run.
void recordGraphSize(const SeededPlanner& run, OmplRunResult& result) {
  result.iterations = result.progress.back().iterations;
  ob::PlannerData data(run.adapter->spaceInformation());
  run.planner->getPlannerData(data);
  result.vertices = data.numVertices();
  result.edges = data.numEdges();
  if (!result.progress.back().vertices) result.progress.back().vertices = result.vertices;
  result.collision = run.adapter->collision().counters();
}

/// The exact solution, if any: its states, its cost under the environment's objective and its
/// length; the last progress sample and the first solution account for it.
void recordSolution(const SeededPlanner& run, const Environment& environment,
                    OmplRunResult& result) {
  const ob::ProblemDefinitionPtr& pdef = run.adapter->problemDefinition();
  if (!pdef->hasExactSolution()) return;
  const auto path = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
  if (!path) return;
  const Objective& objective = *environment.problem.objective;
  double cost = 0.0;
  double length = 0.0;
  for (const ob::State* s : path->getStates()) {
    result.solutionPath.push_back(run.adapter->fromOmpl(s));
    const std::size_t n = result.solutionPath.size();
    if (n >= 2) {
      cost += objective.edgeCost(result.solutionPath[n - 2], result.solutionPath[n - 1]);
      length += (result.solutionPath[n - 1] - result.solutionPath[n - 2]).norm();
    }
  }
  result.finalCost = cost;
  result.solutionLength = length;
  // RRTXstatic/RRT# update their best-cost member lazily; the final sample reports the
  // solution actually returned.
  OmplProgress& last = result.progress.back();
  last.bestCost = std::min(last.bestCost, cost);
  if (!std::isfinite(result.firstSolutionCost)) {
    result.firstSolutionTime = result.planningTime;
    result.firstSolutionCost = cost;
  }
}

}  // namespace

const std::vector<std::string>& omplPlannerNames() {
  static const std::vector<std::string> names{
      "RRTsharp", "RRTXstatic", "InformedRRTstar", "RRTstar", "BITstar", "ABITstar", "AITstar"};
  return names;
}

bool isOmplPipelineName(std::string_view pipelineName) {
  return pipelineName.size() > kPipelinePrefix.size() && pipelineName.starts_with(kPipelinePrefix);
}

std::string omplPlannerFromPipelineName(std::string_view pipelineName) {
  if (!isOmplPipelineName(pipelineName)) {
    throw Error("'" + std::string(pipelineName) + "' is not an OMPL pipeline name (ompl:NAME)");
  }
  return std::string(pipelineName.substr(kPipelinePrefix.size()));
}

std::uint32_t omplSeed(std::uint64_t seed) {
  const auto s = static_cast<std::uint32_t>(seed ^ (seed >> 32));
  return s == 0 ? 1u : s;
}

Params defaultOmplParams(double eta) {
  return Params{{"range", eta}, {"goal_bias", PipelineOptions{}.goalBias}};
}

std::vector<std::pair<std::string, std::string>> validateOmplPlanner(const Registries& registries,
                                                                     const Environment& environment,
                                                                     const OmplTrialSpec& spec) {
  requireKnownPlanner(spec.planner);
  const double eta = resolveEta(environment, spec.eta);
  quietOmplOnce();
  OmplAdapter adapter(environment, makeChecker(registries, environment, spec.collision));
  const ob::PlannerPtr planner = configuredPlanner(adapter, spec, eta);
  return settingsOf(*planner);
}

OmplRunResult runOmplPlanner(const Registries& registries, const Environment& environment,
                             const OmplTrialSpec& spec, const OmplProgressFn& progress) {
  requireRunnable(spec);
  const double eta = resolveEta(environment, spec.eta);
  quietOmplOnce();
  OmplRunResult result;
  result.planner = spec.planner;
  result.omplSeed = omplSeed(spec.seed);
  const SeededPlanner run = seededPlanner(registries, environment, spec, eta, result.omplSeed);
  result.settings = settingsOf(*run.planner);
  SampledSolve(run, spec, progress, result).solve();
  recordGraphSize(run, result);
  recordSolution(run, environment, result);
  return result;
}

OmplRunResult runOmplPlanner(const Environment& environment, const std::string& plannerName,
                             const Params& plannerParams, double seconds, std::uint64_t seed,
                             double eta, const OmplProgressFn& progress) {
  OmplTrialSpec spec;
  spec.planner = plannerName;
  spec.params = plannerParams;
  spec.seconds = seconds;
  spec.seed = seed;
  if (eta > 0.0) spec.eta = eta;
  return runOmplPlanner(builtinRegistries(), environment, spec, progress);
}

}  // namespace lesplan::ompl_backend
