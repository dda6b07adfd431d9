#pragma once
/// @file chain_refinement.h
/// Several refinements run one after the other.

#include <memory>
#include <vector>

#include "lesplan/core/refinement.h"

namespace lesplan {

/// Runs its stages in order, each on the previous one's output, under the same deadline (a stage
/// that finds the deadline passed returns at once). It is what a refinement spec "a+b" builds
/// (makeRefinement(), pipeline_builder.h); it is not itself a registered name.
class ChainRefinement final : public Refinement {
 public:
  /// Throws Error when there is no stage or a stage is null.
  explicit ChainRefinement(std::vector<std::unique_ptr<Refinement>> stages);

 protected:
  void doRefine(std::vector<State>& path, const RefinementContext& context, Rng& rng,
                const Deadline& deadline) override;

 private:
  std::vector<std::unique_ptr<Refinement>> stages_;
};

}  // namespace lesplan
