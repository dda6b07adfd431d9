// The OMPL comparison backend of `lesplan bench` (liblesplan_bench_ompl.so): OMPL pipelines'
// settings and trials, mapped onto the bench's types. The bench tools load this library only for
// experiments with `ompl:*` pipelines (bench_lib/ompl_backend_api.h).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <mutex>

#include "bench_lib/ompl_backend_api.h"
#include "lesplan/ompl/ompl_runner.h"

namespace lesplan::bench {
namespace {

namespace ob = ompl_backend;

/// One OMPL trial at a time in the process (see ompl_trial.h on seeding).
std::mutex gOmplTrialMutex;

ob::OmplTrialSpec trialSpec(const PipelineConfig& pipeline, std::uint64_t seed, double eta,
                            double seconds, double period) {
  ob::OmplTrialSpec spec;
  spec.planner = pipeline.omplPlanner;
  spec.params = pipeline.omplParams;
  spec.collision = pipeline.spec.collision;
  spec.seconds = seconds;
  spec.seed = seed;
  spec.eta = eta;
  spec.goalBias = pipeline.spec.goalBias;
  spec.period = period;
  return spec;
}

RunStatus statusOf(ob::OmplStatus s) {
  const auto v = static_cast<std::int64_t>(s);
  // OMPL's ABORT has no counterpart in the logs' status enum of OMPL 1.5.2's benchmark tool.
  return v >= 0 && v <= static_cast<std::int64_t>(RunStatus::kCrash) ? static_cast<RunStatus>(v)
                                                                     : RunStatus::kUnknown;
}

ProgressSample sampleOf(const ob::OmplProgress& p) {
  return {p.time,        p.bestCost,    p.iterations.value_or(0), 0, p.vertices.value_or(0), 0,
          p.stateChecks, p.motionChecks};
}

std::string formatNumber(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", v);
  return buf;
}

void copyResult(const ob::OmplRunResult& o, TrialResult& r) {
  r.status = statusOf(o.status);
  r.iterationsKnown = o.iterations.has_value();
  r.rewiringsKnown = false;
  PlannerStats& st = r.stats;
  st.iterations = o.iterations.value_or(0);
  st.vertices = o.vertices;
  st.edges = o.edges;
  st.stateChecks = o.collision.stateChecks;
  st.motionChecks = o.collision.motionChecks;
  st.planningTime = o.planningTime;
  st.firstSolutionTime = o.firstSolutionTime;
  st.firstSolutionCost = o.firstSolutionCost;
  st.bestCost = o.finalCost;
  for (const ob::OmplProgress& p : o.progress) r.progress.push_back(sampleOf(p));
  if (!o.solutionPath.empty()) {
    r.solutionLength = o.solutionLength;
    r.solutionSegments = static_cast<std::int64_t>(o.solutionPath.size()) - 1;
    r.pathCost = o.finalCost;
  }
}

std::vector<std::pair<std::string, std::string>> omplSettings(const Registries& registries,
                                                              const Environment& environment,
                                                              const PipelineConfig& pipeline,
                                                              double eta) {
  const ob::OmplTrialSpec spec = trialSpec(pipeline, 1, eta, 1.0, PipelineOptions{}.goalBias);
  std::vector<std::pair<std::string, std::string>> out =
      ob::validateOmplPlanner(registries, environment, spec);
  out.emplace_back("collision",
                   pipeline.spec.collision.name.empty() ? "default" : pipeline.spec.collision.name);
  out.emplace_back("planner", "ompl:" + pipeline.omplPlanner);
  out.emplace_back("experiment_goal_bias", formatNumber(pipeline.spec.goalBias));
  std::sort(out.begin(), out.end());
  return out;
}

TrialResult omplTrial(const Registries& registries, const Environment& environment,
                      const PipelineConfig& pipeline, std::uint64_t seed, double eta,
                      double seconds, double period) {
  TrialResult r;
  r.seed = seed;
  const std::lock_guard<std::mutex> lock(gOmplTrialMutex);
  const auto wall0 = std::chrono::steady_clock::now();
  try {
    copyResult(ob::runOmplPlanner(registries, environment,
                                  trialSpec(pipeline, seed, eta, seconds, period)),
               r);
  } catch (const std::exception& e) {
    r.status = RunStatus::kCrash;
    r.error = e.what();
  }
  r.wallTime = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  return r;
}

/// The table lesplan_bench_ompl_backend() returns.
const OmplBackendApi kApi{kOmplBackendAbi, &omplSettings, &omplTrial};

}  // namespace
}  // namespace lesplan::bench

extern "C" const lesplan::bench::OmplBackendApi* lesplan_bench_ompl_backend() {
  return &lesplan::bench::kApi;
}
