// With libompl loaded in the process (this executable links it), lesplan's libraries must still
// use their own instantiations of the templates they share with OMPL (Eigen, the standard
// library). Before the libraries were linked with -Bsymbolic-functions, OMPL's JacobiSVD
// interposed lesplan's and the Informed sampler's rotation came out zero: every hyperspheroid
// sample was the ellipsoid's centre, and `lesplan bench` (which links the OMPL backend) stalled.
#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "lesplan/lesplan.h"
#include "lesplan/samplers/informed_sampler.h"

namespace lesplan {
namespace {

TEST(SymbolIsolation, InformedHyperspheroidSamplesSpreadWithOmplLoaded) {
  for (const char* name : {"potential-2d", "potential-4d", "potential-6d"}) {
    SCOPED_TRACE(name);
    const Registries& r = builtinRegistries();
    const auto env = r.environments.create(name, {});
    PipelineSpec spec;
    const auto planner = buildPlanner(r, *env, spec);
    const PlannerView view = planner->view();
    InformedSampler sampler;
    sampler.setup(view);
    // A cost just above the lower bound: the hyperspheroid is much smaller than the box, so the
    // sampler draws from the hyperspheroid directly.
    const Problem& problem = env->problem;
    const double distance = (problem.goal->representative() - problem.start).norm();
    const double cost = 1.05 * distance * env->problem.objective->minStateCost();
    Rng rng(4);
    State x(problem.space.dimension());
    std::set<std::vector<double>> distinct;
    for (int i = 0; i < 200; ++i) {
      sampler.sampleInformed(view, cost, rng, x);
      ASSERT_TRUE(sampler.inInformedSet(view, x, cost * (1.0 + 1e-12))) << x.transpose();
      distinct.insert(std::vector<double>(x.data(), x.data() + x.size()));
    }
    EXPECT_EQ(distinct.size(), 200u);
    CounterList counters;
    sampler.counters(counters);
    for (const auto& [key, value] : counters) {
      if (key == "informed_fallbacks") {
        EXPECT_EQ(value, 0u);
      }
    }
  }
}

}  // namespace
}  // namespace lesplan
