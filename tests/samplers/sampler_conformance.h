#pragma once
// The sampler conformance suite: properties every sampler of the framework must have, as a
// value-parameterised GoogleTest over sampler factories.
//
// Use (in exactly one .cpp file of a test executable that links lesplan::lesplan and GTest):
//   #include "sampler_conformance.h"
//   LESPLAN_SAMPLER_CONFORMANCE(MyPlugin,   // at global namespace scope
//       lesplan::testing::SamplerCase{"my_sampler", [] { return makeMySampler(); }});
// Each case is a name (letters, digits, '_') and a factory returning a fresh sampler. The suite
// drives the sampler through real planners (Extend + rrt-star / rrt-sharp, the unit-cost box) and
// checks: samples are finite and inside the bounds before and after the first solution; the same
// seed gives the same sample sequence; thousands of iterations of update() with the planners'
// ChangeLogs keep it working (tree invariants, direct sampling from the grown tree); counters()
// does not throw before setup, during and after planning.
#include <gtest/gtest.h>

#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lesplan/core/planner.h"
#include "lesplan/processing/rrt_sharp_processing.h"
#include "lesplan/processing/rrt_star_processing.h"
#include "test_problems.h"
#include "tree_checks.h"

namespace lesplan::testing {

struct SamplerCase {
  std::string name;
  std::function<std::unique_ptr<Sampler>()> make;
};
inline void PrintTo(const SamplerCase& c, std::ostream* os) { *os << c.name; }

/// Wraps a sampler inside a planner: checks and records every sample, forwards everything else.
class RecordingSampler final : public Sampler {
 public:
  explicit RecordingSampler(std::unique_ptr<Sampler> inner) : inner_(std::move(inner)) {}
  std::vector<double> samples;  ///< every sample, coordinates after coordinates
  std::size_t outOfBounds = 0;
  std::size_t samplesAfterSolution = 0;
  std::size_t updates = 0;
  Sampler& inner() { return *inner_; }

 protected:
  void doSetup(const PlannerView& view) override { inner_->setup(view); }
  void doSample(const PlannerView& view, Rng& rng, StateRef out) override {
    inner_->sample(view, rng, out);
    if (!out.allFinite() || !view.space.contains(out)) ++outOfBounds;
    if (view.hasSolution()) ++samplesAfterSolution;
    samples.insert(samples.end(), out.data(), out.data() + out.size());
  }
  void doUpdate(const PlannerView& view, const ChangeLog& changes) override {
    ++updates;
    inner_->update(view, changes);
  }
  void doCounters(CounterList& out) const override { inner_->counters(out); }

 private:
  std::unique_ptr<Sampler> inner_;
};

class SamplerConformance : public ::testing::TestWithParam<SamplerCase> {
 protected:
  struct Run {
    std::unique_ptr<Problem> problem;
    std::unique_ptr<Planner> planner;
    RecordingSampler* recorder = nullptr;
  };
  static std::unique_ptr<Processing> processing(const std::string& name) {
    if (name == "rrt-star") return std::make_unique<RrtStarProcessing>();
    return std::make_unique<RrtSharpProcessing>();
  }
  Run makeRun(int d, const std::string& processingName, std::uint64_t seed, double eta = 0.2) {
    Run r;
    r.problem = std::make_unique<Problem>(unitSquareProblem(d));
    auto recorder = std::make_unique<RecordingSampler>(GetParam().make());
    r.recorder = recorder.get();
    PlannerOptions options;
    options.eta = eta;
    options.seed = seed;
    r.planner = std::make_unique<Planner>(
        *r.problem, modules(std::move(recorder), processing(processingName)), options);
    return r;
  }
};

TEST_P(SamplerConformance, SamplesAreFiniteAndInBoundsBeforeAndAfterASolution) {
  for (int d : {2, 4}) {
    Run r = makeRun(d, "rrt-sharp", 3, d == 2 ? 0.05 : 0.2);
    Termination t;
    t.iterations = 3000;
    r.planner->run(t);
    ASSERT_TRUE(r.planner->stats().bestCost < kInfinity) << "d = " << d;
    EXPECT_GT(r.planner->stats().firstSolutionIteration, 0u);
    EXPECT_GT(r.recorder->samplesAfterSolution, 500u);
    EXPECT_EQ(r.recorder->outOfBounds, 0u) << "d = " << d;
    // Direct sampling from the grown tree, with another generator.
    const PlannerView view = r.planner->view();
    Rng rng(123);
    State x(d);
    for (int i = 0; i < 2000; ++i) {
      r.planner->sampler().sample(view, rng, x);
      ASSERT_TRUE(x.allFinite() && view.space.contains(x)) << x.transpose();
    }
  }
}

TEST_P(SamplerConformance, SameSeedGivesTheSameSampleSequence) {
  Run a = makeRun(3, "rrt-sharp", 7), b = makeRun(3, "rrt-sharp", 7),
      c = makeRun(3, "rrt-sharp", 8);
  Termination t;
  t.iterations = 2500;
  a.planner->run(t);
  b.planner->run(t);
  c.planner->run(t);
  ASSERT_EQ(a.recorder->samples.size(), b.recorder->samples.size());
  EXPECT_EQ(0, std::memcmp(a.recorder->samples.data(), b.recorder->samples.data(),
                           a.recorder->samples.size() * sizeof(double)));
  EXPECT_NE(a.recorder->samples, c.recorder->samples);
}

TEST_P(SamplerConformance, StaysConsistentWithRealChangeLogsOverThousandsOfIterations) {
  for (const char* name : {"rrt-star", "rrt-sharp"}) {
    Run r = makeRun(2, name, 11, 0.05);
    for (int block = 0; block < 5; ++block) {
      Termination t;
      t.iterations = 1000;
      r.planner->run(t);
      const ConnectivityGraph& g = r.planner->graph();
      expectChildrenConsistent(g);
      expectAcyclic(g, r.planner->startVertex());
      CounterList counters;
      EXPECT_NO_THROW(r.planner->sampler().counters(counters));
    }
    EXPECT_EQ(r.recorder->updates, 5000u) << name;
    EXPECT_EQ(r.recorder->outOfBounds, 0u) << name;
    EXPECT_TRUE(r.planner->stats().bestCost < kInfinity) << name;
    // The solution is a real path of the tree.
    EXPECT_NEAR(r.planner->solutionPathCost(), r.planner->stats().bestCost,
                1e-9 * r.planner->stats().bestCost)
        << name;
  }
}

TEST_P(SamplerConformance, CountersDoNotThrow) {
  std::unique_ptr<Sampler> fresh = GetParam().make();
  CounterList out;
  EXPECT_NO_THROW(fresh->counters(out));
  Run r = makeRun(2, "rrt-sharp", 1);
  EXPECT_NO_THROW(r.planner->sampler().counters(out));
  Termination t;
  t.iterations = 500;
  r.planner->run(t);
  out.clear();
  EXPECT_NO_THROW(out = r.planner->moduleCounters());
  for (const auto& [name, value] : out) EXPECT_FALSE(name.empty());
}

}  // namespace lesplan::testing

/// Instantiates the conformance suite for the given SamplerCase values under `prefix`. Use it at
/// global namespace scope (it opens namespace lesplan::testing itself).
#define LESPLAN_SAMPLER_CONFORMANCE(prefix, ...)                                       \
  namespace lesplan::testing {                                                         \
  INSTANTIATE_TEST_SUITE_P(prefix, SamplerConformance, ::testing::Values(__VA_ARGS__), \
                           [](const ::testing::TestParamInfo<SamplerCase>& info) {     \
                             return info.param.name;                                   \
                           });                                                         \
  }
