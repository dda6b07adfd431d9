#pragma once
/// @file ompl_adapter.h
/// A lesplan Environment as an OMPL 1.5 problem: SimpleSetup, SpaceInformation, validity checker,
/// motion validator, optimization objective and goal that all call lesplan's modules, so that
/// OMPL planners see the same states, bounds, collision checks and costs as lesplan's planners.

#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>

#include <memory>

#include "lesplan/core/collision_checker.h"
#include "lesplan/core/problem.h"

namespace lesplan::ompl_backend {

/// The smallest goal threshold given to OMPL for a lesplan GoalState. lesplan's point goals have
/// tolerance 0 and are reached exactly (Extend's goal connection adds the goal state itself);
/// OMPL's GoalState needs a positive threshold, and its planners reach the goal by goal-biased
/// samples (RRT*, RRT#, RRTX: the steered state *is* the goal sample once it lies within range)
/// or by adding goal samples to the graph (BIT*, ABIT*, AIT*), so the exact goal state ends the
/// path in practice. The threshold is max(tolerance, kMinGoalThreshold).
inline constexpr double kMinGoalThreshold = 1e-9;

/// Read-only view of an OMPL RealVectorStateSpace state as a lesplan state (no copy).
[[nodiscard]] inline Eigen::Map<const Eigen::VectorXd> asLesplanState(const ::ompl::base::State* s,
                                                                      int dimension) {
  return {s->as<::ompl::base::RealVectorStateSpace::StateType>()->values, dimension};
}

/// OMPL's OptimizationObjective over lesplan's Objective and Goal:
///   stateCost = C(x), motionCost = edgeCost(a, b), motionCostHeuristic = heuristic(a, b)
///   (C_min ||a - b||), costToGo = C_min * goal.distance(x) (set as OMPL's cost-to-go heuristic),
///   combineCosts = +, identity 0, infinite inf, better = smaller (OMPL's defaults).
/// The cost threshold is 0: lesplan's costs are positive, so no planner stops early.
/// Informed sampling: for a point goal, OMPL's direct prolate-hyperspheroid sampler on the
/// scaled cost c / C_min (the set {x : ||x - s|| + ||x - g|| < c / C_min}, as lesplan's informed
/// sampler); otherwise OMPL's rejection sampler on the heuristics.
/// Not thread-safe (lesplan's objective is not): one per trial.
class LesplanObjective final : public ::ompl::base::OptimizationObjective {
 public:
  /// The objective and goal must outlive this object.
  LesplanObjective(const ::ompl::base::SpaceInformationPtr& si, const Objective& objective,
                   const lesplan::Goal& goal);

  ::ompl::base::Cost stateCost(const ::ompl::base::State* s) const override;
  ::ompl::base::Cost motionCost(const ::ompl::base::State* s1,
                                const ::ompl::base::State* s2) const override;
  ::ompl::base::Cost motionCostHeuristic(const ::ompl::base::State* s1,
                                         const ::ompl::base::State* s2) const override;
  /// C_min * lesplan goal distance of s (OMPL's `goal` argument is ignored: it is this problem's).
  [[nodiscard]] ::ompl::base::Cost lesplanCostToGo(const ::ompl::base::State* s) const;
  ::ompl::base::InformedSamplerPtr allocInformedStateSampler(
      const ::ompl::base::ProblemDefinitionPtr& probDefn,
      unsigned int maxNumberCalls) const override;

 private:
  const Objective& objective_;
  const lesplan::Goal& goal_;
  int dimension_;
};

/// Validity of states: inside the bounds and CollisionChecker::isValid.
class LesplanValidityChecker final : public ::ompl::base::StateValidityChecker {
 public:
  LesplanValidityChecker(const ::ompl::base::SpaceInformationPtr& si, CollisionChecker& checker);
  bool isValid(const ::ompl::base::State* state) const override;

 private:
  CollisionChecker& checker_;
  int dimension_;
};

/// Validity of straight motions, as lesplan's Extend validates its edges: s2 inside the bounds and
/// CollisionChecker::isValidMotion(s1, s2) (which checks s2 and the interior at the checker's
/// resolution; s1 is assumed valid, as OMPL's contract also says). The lastValid overload finds
/// the last valid state by walking the segment at the checker's resolution.
class LesplanMotionValidator final : public ::ompl::base::MotionValidator {
 public:
  LesplanMotionValidator(const ::ompl::base::SpaceInformationPtr& si, CollisionChecker& checker);
  bool checkMotion(const ::ompl::base::State* s1, const ::ompl::base::State* s2) const override;
  bool checkMotion(const ::ompl::base::State* s1, const ::ompl::base::State* s2,
                   std::pair<::ompl::base::State*, double>& lastValid) const override;

 private:
  CollisionChecker& checker_;
  int dimension_;
};

/// The whole OMPL problem for one lesplan environment. The environment must outlive the adapter;
/// the adapter owns the collision checker. shared_ptr (OMPL's ownership model) stays inside.
/// Thread safety: none; one adapter per trial (lesplan's objective and checker are per-thread).
class OmplAdapter final {
 public:
  /// Builds the space (RealVectorStateSpace, the environment's bounds), the validity checker,
  /// motion validator, objective, start and goal (GoalState with threshold
  /// max(tolerance, kMinGoalThreshold) for lesplan point goals; a sampleable region calling
  /// lesplan's goal otherwise), and calls SimpleSetup::setup(). Throws Error when the problem is
  /// inconsistent (Problem::validate) or checker is null.
  OmplAdapter(const Environment& environment, std::unique_ptr<CollisionChecker> checker);
  ~OmplAdapter();
  OmplAdapter(const OmplAdapter&) = delete;
  OmplAdapter& operator=(const OmplAdapter&) = delete;

  [[nodiscard]] ::ompl::geometric::SimpleSetup& simpleSetup() { return *setup_; }
  [[nodiscard]] const ::ompl::base::SpaceInformationPtr& spaceInformation() const;
  [[nodiscard]] const ::ompl::base::ProblemDefinitionPtr& problemDefinition() const;
  [[nodiscard]] const std::shared_ptr<LesplanObjective>& objective() const { return objective_; }
  [[nodiscard]] CollisionChecker& collision() { return *checker_; }
  [[nodiscard]] const Environment& environment() const { return environment_; }
  [[nodiscard]] int dimension() const { return dimension_; }
  /// The goal threshold given to OMPL.
  [[nodiscard]] double goalThreshold() const { return goalThreshold_; }

  /// Writes x into an OMPL state of this space.
  void toOmpl(ConstStateRef x, ::ompl::base::State* out) const;
  /// Copies an OMPL state of this space.
  [[nodiscard]] State fromOmpl(const ::ompl::base::State* s) const;

 private:
  const Environment& environment_;
  std::unique_ptr<CollisionChecker> checker_;
  int dimension_;
  double goalThreshold_ = 0.0;
  std::shared_ptr<::ompl::geometric::SimpleSetup> setup_;
  std::shared_ptr<LesplanObjective> objective_;
};

}  // namespace lesplan::ompl_backend
