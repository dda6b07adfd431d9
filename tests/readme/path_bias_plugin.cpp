// The README's sampler plugin, verbatim (tests/readme/CMakeLists.txt keeps them in sync).
// path_bias_plugin.cpp -> add_library(path_bias MODULE path_bias_plugin.cpp)
//                         target_link_libraries(path_bias PRIVATE lesplan::lesplan)
#include "lesplan/lesplan.h"
#include "lesplan/samplers/informed_sampler.h"

namespace {

class PathBiasSampler final : public lesplan::Sampler {
 public:
  explicit PathBiasSampler(double sigma) : sigma_(sigma) {}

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
      out[i] = view.graph.state(v)[i] + sigma_ * rng.normal();
    view.space.clamp(out);
  }

 private:
  double sigma_;
  lesplan::InformedSampler informed_;
};

}  // namespace

extern "C" void lesplan_register_plugin(lesplan::Registries& registries) {
  registries.samplers.add(
      {"path-bias", "Gaussian samples around the best path, else Informed",
       {{"sigma", lesplan::ParamType::kDouble, 0.1, "standard deviation of the noise"}},
       [](const lesplan::Params& p) -> std::unique_ptr<lesplan::Sampler> {
         return std::make_unique<PathBiasSampler>(p.getDouble("sigma"));
       }});
}
