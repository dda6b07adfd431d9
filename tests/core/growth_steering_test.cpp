// Steering by every registered growth module, with samples placed at chosen distances from the
// graph (a little inside and a little beyond eta among them): each new vertex lies in the bounds
// and at most eta from the vertex it was steered from; while a module extends towards the sample
// (Extend; Connect and lean connect once their trees have met), the first new vertex is
// min(distance, eta) from the sample's nearest vertex, on the segment towards it; with the radius
// rule every edge is at most eta long.
#include <gtest/gtest.h>

#include <array>

#include "lesplan/core/connect_growth.h"
#include "lesplan/core/lean_connect_growth.h"
#include "lesplan/lesplan.h"
#include "lesplan/testing/test_problems.h"

namespace lesplan {
namespace {

constexpr std::array<double, 10> kDistanceFactors{0.3,  0.9,  0.999, 1.0001, 1.001,
                                                  1.01, 1.05, 1.2,   2.0,    5.0};

/// Samples at distance factor x eta from a random vertex, in a random direction, clamped to the
/// bounds (so sometimes nearer to another vertex: the checks use the true nearest vertex).
class DistanceSampler final : public Sampler {
 protected:
  void doSample(const PlannerView& view, Rng& rng, StateRef out) override {
    const VertexId v(static_cast<std::uint32_t>(rng.uniformIndex(view.graph.numVertices())));
    State direction(view.space.dimension());
    do {
      for (Eigen::Index i = 0; i < direction.size(); ++i) direction[i] = rng.normal();
    } while (direction.norm() < 1e-6);
    const double r = kDistanceFactors[rng.uniformIndex(kDistanceFactors.size())] * view.eta;
    out = view.graph.state(v) + r * direction.normalized();
    view.space.clamp(out);
  }
};

/// Forwards to the module under test and checks each call's new vertices.
class SteeringCheck final : public Growth {
 public:
  explicit SteeringCheck(std::unique_ptr<Growth> inner) : inner_(std::move(inner)) {}
  std::vector<std::string> failures;
  int exactSteps = 0;
  int beyondEta = 0;

 protected:
  std::span<const NewVertex> doExtend(ConstStateRef sample, GraphContext& context,
                                      Rng& rng) override {
    const ConnectivityGraph& graph = context.graph;
    const double eta = context.view.eta;
    VertexId nearest;
    double best = kInfinity;
    for (std::uint32_t i = 0; i < graph.numVertices(); ++i) {
      const double d = (graph.state(VertexId(i)) - sample).norm();
      if (d < best) {
        best = d;
        nearest = VertexId(i);
      }
    }
    const auto* connect = dynamic_cast<const ConnectGrowth*>(inner_.get());
    const auto* lean = dynamic_cast<const LeanConnectGrowth*>(inner_.get());
    const bool towardsSample = (connect == nullptr || !connect->bidirectional()) &&
                               (lean == nullptr || (!lean->bidirectional() && calls_ > 0));
    ++calls_;
    const std::span<const NewVertex> added = inner_->extend(sample, context, rng);
    for (const NewVertex& nv : added) {
      const auto x = graph.state(nv.id);
      if (!context.view.space.contains(x)) failures.push_back("a new vertex is out of bounds");
      const double step = (x - graph.state(nv.from)).norm();
      if (step > eta * (1.0 + 1e-12)) {
        failures.push_back("step " + std::to_string(step / eta) + " eta");
      }
    }
    if (towardsSample && !added.empty() && added.front().from == nearest && best > 1e-9) {
      const double want = std::min(best, eta);
      const State expected =
          graph.state(nearest) + (want / best) * (sample - graph.state(nearest)).eval();
      const double error = (graph.state(added.front().id) - expected).norm();
      if (error > 1e-12 * (1.0 + eta)) {
        failures.push_back("steered " + std::to_string(error) +
                           " away from min(d, eta) = " + std::to_string(want) +
                           " towards the sample (d = " + std::to_string(best) + ")");
      }
      ++exactSteps;
      if (best > eta) ++beyondEta;
    }
    return added;
  }

 private:
  std::unique_ptr<Growth> inner_;
  int calls_ = 0;
};

TEST(GrowthSteering, EveryModuleStepsAtMostEtaAndExactlyMinDistanceEta) {
  const Registries& r = builtinRegistries();
  for (const std::string& growth : r.growth.names()) {
    for (int d : {2, 3}) {
      SCOPED_TRACE(growth + ", d = " + std::to_string(d));
      const auto env = testing::boxWorld(d);
      auto check = std::make_unique<SteeringCheck>(r.growth.create(growth, {}));
      SteeringCheck& c = *check;
      PlannerModules modules;
      modules.sampler = std::make_unique<DistanceSampler>();
      modules.growth = std::move(check);
      modules.processing = r.processing.create("rrt-star", {});
      modules.collision = r.collision.create("cgal", {}, *env);
      PlannerOptions options;
      options.eta = env->defaultEta;
      options.seed = 4;
      Planner planner(env->problem, std::move(modules), options);
      Termination t;
      t.iterations = 1500;
      planner.run(t);
      for (std::size_t i = 0; i < c.failures.size() && i < 5; ++i) ADD_FAILURE() << c.failures[i];
      EXPECT_TRUE(c.failures.empty()) << c.failures.size() << " failures";
      // Connect's bidirectional phase is left out of the exact check (odd calls steer the main
      // graph towards the goal tree, not the sample), and so is lean connect's, whose trees
      // grow outside the graph: samples near the graph's one vertex may never let them meet;
      // Extend steers towards every sample.
      if (growth != "connect" && growth != "lean-connect") {
        EXPECT_GT(c.exactSteps, 300);
        EXPECT_GT(c.beyondEta, 10);
      }
      // The radius rule (the default) keeps every edge within eta.
      const ConnectivityGraph& graph = planner.graph();
      for (std::uint32_t i = 0; i < graph.numVertices(); ++i) {
        graph.forEachNeighbor(VertexId(i), [&](VertexId u, double) {
          EXPECT_LE((graph.state(u) - graph.state(VertexId(i))).norm(),
                    options.eta * (1.0 + 1e-12));
        });
      }
    }
  }
}

}  // namespace
}  // namespace lesplan
