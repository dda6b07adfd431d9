#include "consumer_sampler.h"

#include <algorithm>
#include <memory>

#include "lesplan/core/sampler.h"

namespace consumer {
namespace {

class CorridorSampler final : public lesplan::Sampler {
 public:
  explicit CorridorSampler(double probability) : probability_(probability) {}

 protected:
  void doSample(const lesplan::PlannerView& view, lesplan::Rng& rng,
                lesplan::StateRef out) override {
    const bool corridor = rng.uniform01() < probability_;
    const lesplan::State goal = view.goal.representative();
    for (Eigen::Index i = 0; i < out.size(); ++i) {
      const double lo = corridor ? std::min(view.startState[i], goal[i]) : view.space.lower()[i];
      const double hi = corridor ? std::max(view.startState[i], goal[i]) : view.space.upper()[i];
      out[i] = rng.uniform(lo, hi);
    }
  }

 private:
  double probability_;
};

}  // namespace

void registerConsumerSampler(lesplan::Registries& registries) {
  registries.samplers.add(
      {"consumer-corridor",
       "uniform, or with probability `probability` uniform in the start-goal box",
       {{"probability", lesplan::ParamType::kDouble, 0.1,
         "probability of a start-goal box sample"}},
       [](const lesplan::Params& p) -> std::unique_ptr<lesplan::Sampler> {
         return std::make_unique<CorridorSampler>(p.getDouble("probability"));
       }});
}

}  // namespace consumer
