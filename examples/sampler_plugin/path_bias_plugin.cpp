// A sampler plugin, as docs/cpp.md shows it (readme.ExamplesMatchTheReadme keeps them in sync).
// path_bias_plugin.cpp -> add_library(path_bias MODULE path_bias_plugin.cpp)
//                         target_link_libraries(path_bias PRIVATE lesplan::lesplan)
#include "lesplan/lesplan.h"
#include "lesplan/samplers/informed_sampler.h"

namespace {

// Each parameter is declared once: its default in the struct, its name, range, unit and doc in
// paramSet(). The registry entry and `lesplan list` are generated from them.
struct PathBiasOptions {
  double sigma = 0.1;

  static const lesplan::ParamSet<PathBiasOptions>& paramSet() {
    static const lesplan::ParamSet<PathBiasOptions> set =
        lesplan::ParamSet<PathBiasOptions>("sampler 'path-bias'")
            .add("sigma", &PathBiasOptions::sigma, lesplan::ParamRange::greaterThan(0.0),
                 "standard deviation of the noise", "state units");
    return set;
  }
};

class PathBiasSampler final : public lesplan::Sampler {
 public:
  using Options = PathBiasOptions;
  explicit PathBiasSampler(PathBiasOptions options)
      : options_(PathBiasOptions::paramSet().validated(options)) {}

 protected:
  void doSetup(const lesplan::PlannerView& view) override { informed_.setup(view); }
  void doSample(const lesplan::PlannerView& view, lesplan::Rng& rng,
                lesplan::StateRef out) override {
    if (!view.hasSolution() || rng.uniform01() < 0.5) {
      informed_.sample(view, rng, out);
      return;
    }
    // A random vertex of the best path, walked up from the goal, plus Gaussian noise.
    lesplan::VertexId v = view.bestGoal;
    for (int hops = static_cast<int>(rng.uniformIndex(32)); hops > 0; --hops) {
      if (!view.graph.parent(v).valid()) break;
      v = view.graph.parent(v);
    }
    for (Eigen::Index i = 0; i < out.size(); ++i)
      out[i] = view.graph.state(v)[i] + options_.sigma * rng.normal();
    view.space.clamp(out);
  }

 private:
  PathBiasOptions options_;
  lesplan::InformedSampler informed_;
};

}  // namespace

extern "C" void lesplan_register_plugin(lesplan::Registries& registries) {
  registries.samplers.addModule<PathBiasSampler>(
      "path-bias", "Gaussian samples around the best path, else Informed");
}
