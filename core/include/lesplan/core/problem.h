#pragma once
/// @file problem.h
/// A planning problem: space, start, goal and objective.

#include <memory>
#include <string>
#include <vector>

#include "lesplan/core/goal.h"
#include "lesplan/core/objective.h"
#include "lesplan/core/state_space.h"

namespace lesplan {

/// Geometry a collision backend may understand (robot model, obstacles). Concrete kinds are
/// defined by the environments that have them; collision backends cast to the kinds they support.
class WorldGeometry {
 public:
  virtual ~WorldGeometry() = default;
  [[nodiscard]] virtual std::string kind() const = 0;
  /// The names of a state's coordinates (a robot's joint names, in configuration order); empty
  /// when the coordinates have no names of their own.
  [[nodiscard]] virtual std::vector<std::string> coordinateNames() const { return {}; }
};

/// The optimal path planning problem (2) of the LES paper: minimise the objective from start to
/// the goal set inside the space. Validity (obstacles) comes from a CollisionChecker.
struct Problem {
  RealVectorSpace space;
  State start;
  std::unique_ptr<Goal> goal;
  std::unique_ptr<Objective> objective;

  /// Throws Error naming the first inconsistency: dimension mismatch between space, start, goal
  /// and objective; a start or goal state (every explicit one) outside the bounds or not finite.
  void validate() const;
};

/// A named, ready-to-plan environment: the problem plus the defaults of its experiment.
struct Environment {
  std::string name;
  Problem problem;
  /// The range eta (maximum edge length) of the paper's experiment.
  double defaultEta = 1.0;
  /// The collision backend used when the user names none ("none" for cost-maps).
  std::string defaultCollision = "none";
  /// Geometry for collision backends; null for obstacle-free environments.
  std::unique_ptr<WorldGeometry> geometry;
  /// The file the environment was read from, or empty; buildPlanner's errors about the problem
  /// (a start or goal in collision, ...) name it.
  std::string source = {};
  /// Joints whose values the problem's files give although the robot declares them fixed (a
  /// MoveIt start state or scene robot_state naming a joint the URDF declares `fixed`, as
  /// MotionBenchMaker's Panda problems do for the fingers): ignored when the environment was made,
  /// sorted, each once; empty when none. The library does not print them; programs may warn.
  std::vector<std::string> ignoredJoints = {};
  /// One line each (naming the file, line and field) for what the problem's files give that the
  /// environment ignored although it changes the problem (a MoveIt scene's non-zero
  /// link_padding, an SRDF written for another robot, ...); empty when none. The library does not
  /// print them; programs warn.
  std::vector<std::string> warnings = {};

  /// The names of the state's coordinates: the geometry's (a robot's joints) when it names every
  /// coordinate, x0, x1, ... otherwise.
  [[nodiscard]] std::vector<std::string> coordinateNames() const;
};

}  // namespace lesplan
