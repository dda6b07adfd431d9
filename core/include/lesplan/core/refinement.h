#pragma once
/// @file refinement.h
/// The path-refinement interface: post-processing of the best solution (shortcutting, vertex
/// reduction, gradient relaxation), run by the planner on each new best solution.

#include <chrono>
#include <span>
#include <vector>

#include "lesplan/core/collision_checker.h"
#include "lesplan/core/deadline.h"
#include "lesplan/core/objective.h"
#include "lesplan/core/params.h"
#include "lesplan/core/rng.h"
#include "lesplan/core/state_space.h"

namespace lesplan {

/// What a refinement works with: the space (bounds), the objective (edge costs and gradients) and
/// the collision checker that validates every edge it creates.
struct RefinementContext {
  const RealVectorSpace& space;
  const Objective& objective;
  CollisionChecker& collision;
};

/// The output of Refinement::refine().
struct RefinedPath {
  std::vector<State> states;
  /// pathCost(objective, states) and the same for the input path.
  double cost = kInfinity;
  double inputCost = kInfinity;
  /// The deadline had passed when the module returned (its result may depend on timing).
  bool deadlineReached = false;
};

/// Sum of the objective's edge costs along the polyline, left to right (0 for one state).
[[nodiscard]] double pathCost(const Objective& objective, std::span<const State> path);

/// Path refinement (post-processing) turns a solution path into one that is no costlier.
/// Contract of refine(): the input is a path of at least 2 finite states of the objective's
/// dimension inside the space, from the start to a goal state, whose every edge is collision-free.
/// The output starts and ends at the input's first and last states (bit for bit); every edge of
/// it that is not an edge of the input (or a piece of one) was validated with
/// context.collision.isValidMotion, and its new states lie inside the space; its cost is <= the
/// input's. The module draws random
/// numbers only from `rng` (the same input, rng state and untruncated run give the same output)
/// and returns soon after `deadline` (it checks the deadline at least once per candidate change).
/// refine() checks the input (throws Error naming the problem) and the output's endpoints and
/// dimension (Error: a module bug); when rounding made the output's cost exceed the input's, it
/// returns the input instead. Modules implement doRefine() (Drake's NVI style).
class Refinement {
 public:
  virtual ~Refinement() = default;
  Refinement(const Refinement&) = delete;
  Refinement& operator=(const Refinement&) = delete;

  [[nodiscard]] RefinedPath refine(std::span<const State> path, const RefinementContext& context,
                                   Rng& rng, const Deadline& deadline);

 protected:
  Refinement() = default;
  /// Refines `path` in place (at least 2 states, already checked).
  virtual void doRefine(std::vector<State>& path, const RefinementContext& context, Rng& rng,
                        const Deadline& deadline) = 0;
};

/// The `none` refinement: returns the path unchanged.
class NoRefinement final : public Refinement {
 protected:
  void doRefine(std::vector<State>&, const RefinementContext&, Rng&, const Deadline&) override {}
};

/// A relative cost margin: a change is an improvement when it lowers a cost by more than
/// kRefinementMargin times the path's cost (so that rounding never makes a path costlier).
inline constexpr double kRefinementMargin = 1e-12;

}  // namespace lesplan
