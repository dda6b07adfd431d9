#include "lesplan/core/chain_refinement.h"

namespace lesplan {

ChainRefinement::ChainRefinement(std::vector<std::unique_ptr<Refinement>> stages)
    : stages_(std::move(stages)) {
  if (stages_.empty()) throw Error("refinement chain: no stage");
  for (const auto& s : stages_) {
    if (!s) throw Error("refinement chain: a stage is null");
  }
}

void ChainRefinement::doRefine(std::vector<State>& path, const RefinementContext& context, Rng& rng,
                               const Deadline& deadline) {
  for (const auto& stage : stages_) {
    RefinedPath out = stage->refine(path, context, rng, deadline);
    path = std::move(out.states);
  }
}

}  // namespace lesplan
