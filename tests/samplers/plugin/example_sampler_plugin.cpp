// An out-of-tree sampler plugin: built as its own shared module against the installed-style
// public headers only, and loaded at run time with lesplan::loadPlugin().
//
// "example-path-ball": with probability p once a solution exists, a uniform sample of the ball of
// radius radius_factor * eta around a random vertex of the current best path (local biasing in
// the spirit of Akgun & Stilman 2011); otherwise a uniform sample of the bounds. It keeps a count
// of the tree changes it was told about, as any sampler may.
#include <lesplan/core/registry.h>
#include <lesplan/core/sampler.h>

#include <cmath>
#include <memory>
#include <vector>

namespace example {

class PathBallSampler final : public lesplan::Sampler {
 public:
  PathBallSampler(double probability, double radiusFactor)
      : probability_(probability), radiusFactor_(radiusFactor) {}

 protected:
  void doSetup(const lesplan::PlannerView& view) override { ball_.resize(view.space.dimension()); }
  void doSample(const lesplan::PlannerView& view, lesplan::Rng& rng,
                lesplan::StateRef out) override {
    if (rng.uniform01() < probability_ && view.bestGoal.valid()) {
      path_.clear();
      for (lesplan::VertexId v = view.bestGoal;
           v.valid() && path_.size() <= view.graph.numVertices(); v = view.graph.parent(v)) {
        path_.push_back(v);
      }
      const lesplan::VertexId centre = path_[rng.uniformIndex(path_.size())];
      rng.unitBall(ball_);
      out = view.graph.state(centre) + radiusFactor_ * view.eta * ball_;
      view.space.clamp(out);
      ++pathSamples_;
      return;
    }
    view.space.sampleUniform(rng, out);
  }
  void doUpdate(const lesplan::PlannerView&, const lesplan::ChangeLog& changes) override {
    changesSeen_ += static_cast<std::int64_t>(changes.reparented.size());
  }
  void doCounters(lesplan::CounterList& out) const override {
    out.emplace_back("path_ball_samples", pathSamples_);
    out.emplace_back("path_ball_parent_changes_seen", changesSeen_);
  }

 private:
  double probability_, radiusFactor_;
  lesplan::State ball_;
  std::vector<lesplan::VertexId> path_;
  std::int64_t pathSamples_ = 0, changesSeen_ = 0;
};

}  // namespace example

extern "C" __attribute__((visibility("default"))) void lesplan_register_plugin(
    lesplan::Registries& registries) {
  // The lower-level form of a registration: the specs written out (with their ranges, so the
  // registry refuses bad values) and a factory reading the resolved values.
  using lesplan::ParamRange;
  using lesplan::ParamType;
  lesplan::ParamSpec probability{"probability", ParamType::kDouble, 0.3,
                                 "probability of a path-ball sample"};
  probability.range = ParamRange::closed(0.0, 1.0);
  lesplan::ParamSpec radius{"radius_factor", ParamType::kDouble, 1.0,
                            "ball radius in units of eta"};
  radius.range = ParamRange::greaterThan(0.0);
  registries.samplers.add(
      {"example-path-ball",
       "plugin example: uniform in a ball around a random vertex of the best path, else uniform",
       {probability, radius},
       [](const lesplan::Params& p) -> std::unique_ptr<lesplan::Sampler> {
         return std::make_unique<example::PathBallSampler>(p.getDouble("probability"),
                                                           p.getDouble("radius_factor"));
       }});
}
