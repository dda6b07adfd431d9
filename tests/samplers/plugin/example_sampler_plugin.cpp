// An out-of-tree sampler plugin: built as its own shared module against the installed-style
// public headers only, and loaded at run time with lesplan::loadPlugin().
//
// "example-path-ball": with probability p once a solution exists, a uniform sample of the ball of
// radius radius_factor * eta around a random vertex of the current best path (local biasing in
// the spirit of Akgun & Stilman 2011); otherwise a uniform sample of the bounds. It keeps a count
// of the tree changes it was told about, as any sampler may.
#include <lesplan/core/params.h>
#include <lesplan/core/registry.h>
#include <lesplan/core/sampler.h>

#include <cmath>
#include <memory>
#include <vector>

namespace example {

/// Each parameter declared once, with its default, range and doc (the registry entry and
/// `lesplan list` come from it).
struct PathBallOptions {
  double probability = 0.3;
  double radiusFactor = 1.0;

  static const lesplan::ParamSet<PathBallOptions>& paramSet() {
    static const lesplan::ParamSet<PathBallOptions> set =
        lesplan::ParamSet<PathBallOptions>("sampler 'example-path-ball'")
            .add("probability", &PathBallOptions::probability, lesplan::ParamRange::closed(0, 1),
                 "probability of a path-ball sample")
            .add("radius_factor", &PathBallOptions::radiusFactor,
                 lesplan::ParamRange::greaterThan(0.0), "ball radius in units of eta");
    return set;
  }
};

class PathBallSampler final : public lesplan::Sampler {
 public:
  using Options = PathBallOptions;
  explicit PathBallSampler(PathBallOptions options)
      : options_(PathBallOptions::paramSet().validated(options)) {}

 protected:
  void doSetup(const lesplan::PlannerView& view) override { ball_.resize(view.space.dimension()); }
  void doSample(const lesplan::PlannerView& view, lesplan::Rng& rng,
                lesplan::StateRef out) override {
    if (rng.uniform01() < options_.probability && view.bestGoal.valid()) {
      path_.clear();
      for (lesplan::VertexId v = view.bestGoal;
           v.valid() && path_.size() <= view.graph.numVertices(); v = view.graph.parent(v)) {
        path_.push_back(v);
      }
      const lesplan::VertexId centre = path_[rng.uniformIndex(path_.size())];
      rng.unitBall(ball_);
      out = view.graph.state(centre) + options_.radiusFactor * view.eta * ball_;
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
  PathBallOptions options_;
  lesplan::State ball_;
  std::vector<lesplan::VertexId> path_;
  std::int64_t pathSamples_ = 0, changesSeen_ = 0;
};

}  // namespace example

extern "C" __attribute__((visibility("default"))) void lesplan_register_plugin(
    lesplan::Registries& registries) {
  registries.samplers.addModule<example::PathBallSampler>(
      "example-path-ball",
      "plugin example: uniform in a ball around a random vertex of the best path, else uniform");
}
