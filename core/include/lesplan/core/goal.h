#pragma once
/// @file goal.h
/// Goals: a state with a tolerance, several states, or an axis-aligned box region.

#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "lesplan/core/rng.h"
#include "lesplan/core/types.h"

namespace lesplan {

/// A goal set X_goal. Contract: distance(x) is a lower bound of the Euclidean distance from x to
/// X_goal (0 inside), so that C_min * distance(x) is an admissible cost-to-go heuristic.
class Goal {
 public:
  virtual ~Goal() = default;
  [[nodiscard]] bool isSatisfied(ConstStateRef x) const { return doDistance(x) <= 0.0; }
  [[nodiscard]] double distance(ConstStateRef x) const { return doDistance(x); }
  /// A state of X_goal (the goal-bias sample).
  void sample(Rng& rng, StateRef out) const { doSample(rng, out); }
  /// The goal's representative state: the goal state itself, or a region's centre.
  [[nodiscard]] virtual const State& representative() const = 0;
  /// True when X_goal is the single representative state (up to the tolerance): the informed set
  /// is then a prolate hyperspheroid with foci start and representative().
  [[nodiscard]] virtual bool isPointGoal() const = 0;
  [[nodiscard]] virtual int dimension() const = 0;
  /// The explicit goal states X_goal is built around (a GoalState's state, a GoalStates' states),
  /// each in X_goal; empty for a region known only through distance() and sample().
  [[nodiscard]] virtual std::span<const State> states() const { return {}; }
  /// True when distance() is the Euclidean distance to X_goal itself (a point, ball or box), false
  /// when it is only a lower bound of it (a pose goal's workspace distance over the arm's
  /// Lipschitz constant): samplers may then focus on goal states they know instead.
  [[nodiscard]] bool distanceIsExact() const { return doDistanceIsExact(); }
  /// Called by the Planner with its collision checker's isValid before it checks the goal, for
  /// goals that choose their states among collision-free ones (NearestIkGoal); the default does
  /// nothing. Throws Error when no valid choice exists.
  void prepare(const std::function<bool(ConstStateRef)>& isValid) const { doPrepare(isValid); }
  /// A state of X_goal near `seed` (a local search started at seed, e.g. inverse kinematics), for
  /// moving a path's end within the goal (shortenGoalEnd): true with `out` in X_goal, false when
  /// the goal offers no such search (the default) or it failed (then `out` is unspecified).
  /// Collisions are not checked. Draws random numbers only from rng.
  [[nodiscard]] bool sampleNear(ConstStateRef seed, Rng& rng, StateRef out) const {
    return doSampleNear(seed, rng, out) && isSatisfied(out);
  }

 protected:
  virtual double doDistance(ConstStateRef x) const = 0;
  virtual void doSample(Rng& rng, StateRef out) const = 0;
  virtual void doPrepare(const std::function<bool(ConstStateRef)>& /*isValid*/) const {}
  virtual bool doDistanceIsExact() const { return true; }
  virtual bool doSampleNear(ConstStateRef /*seed*/, Rng& /*rng*/, StateRef /*out*/) const {
    return false;
  }
};

/// X_goal = the closed ball of radius tolerance (>= 0) around a state. With tolerance 0 only the
/// state itself satisfies the goal (reached by goal connection or goal bias).
class GoalState final : public Goal {
 public:
  GoalState(State state, double tolerance);
  [[nodiscard]] const State& representative() const override { return state_; }
  [[nodiscard]] bool isPointGoal() const override { return true; }
  [[nodiscard]] int dimension() const override { return static_cast<int>(state_.size()); }
  [[nodiscard]] double tolerance() const { return tolerance_; }
  [[nodiscard]] std::span<const State> states() const override { return {&state_, 1}; }

 protected:
  double doDistance(ConstStateRef x) const override;
  void doSample(Rng&, StateRef out) const override { out = state_; }

 private:
  State state_;
  double tolerance_;
};

/// X_goal = the union of the closed balls of radius tolerance (>= 0) around several states (one
/// or more, of one dimension): e.g. several inverse-kinematics solutions of one end-effector pose.
/// The representative is the first state; it is a point goal only with a single state. sample()
/// picks one of the states uniformly.
class GoalStates final : public Goal {
 public:
  GoalStates(std::vector<State> states, double tolerance);
  [[nodiscard]] const State& representative() const override { return states_.front(); }
  [[nodiscard]] bool isPointGoal() const override { return states_.size() == 1; }
  [[nodiscard]] int dimension() const override { return static_cast<int>(states_.front().size()); }
  [[nodiscard]] double tolerance() const { return tolerance_; }
  [[nodiscard]] std::span<const State> states() const override { return states_; }

 protected:
  double doDistance(ConstStateRef x) const override;
  void doSample(Rng& rng, StateRef out) const override;

 private:
  std::vector<State> states_;
  double tolerance_;
};

/// X_goal = the box [lower, upper].
class GoalBox final : public Goal {
 public:
  GoalBox(State lower, State upper);
  [[nodiscard]] const State& representative() const override { return centre_; }
  [[nodiscard]] bool isPointGoal() const override { return false; }
  [[nodiscard]] int dimension() const override { return static_cast<int>(lower_.size()); }

 protected:
  double doDistance(ConstStateRef x) const override;
  void doSample(Rng& rng, StateRef out) const override;

 private:
  State lower_, upper_, centre_;
};

}  // namespace lesplan
