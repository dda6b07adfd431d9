#pragma once
/// @file pose_goal.h
/// Goals on the pose of a link: the position and orientation constraints of MoveIt
/// (moveit_msgs/PositionConstraint, OrientationConstraint), decided as MoveIt's
/// kinematic_constraints decide them, with goal states sampled by inverse kinematics.

#include <Eigen/Geometry>
#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "lesplan/core/goal.h"
#include "lesplan/robot/inverse_kinematics.h"

namespace lesplan {

/// One shape of a position constraint's region, posed in the robot's root frame. The closed
/// shapes of geometric_shapes' bodies::Body::containsPoint (padding 0, scale 1).
struct ConvexHull;

struct RegionShape {
  enum class Type { kBox, kSphere, kCylinder, kMesh };
  Type type = Type::kBox;
  /// Box: full edge lengths (x, y, z). Sphere: (radius, 0, 0). Cylinder (axis = local z):
  /// (radius, height, 0). Mesh: unused.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  /// Mesh: the convex hull of its vertices (shape frame), as geometric_shapes' bodies::ConvexMesh
  /// decides containment for a mesh region (MoveIt builds a mesh constraint_region so).
  std::shared_ptr<const ConvexHull> hull;

  /// A mesh region: the convex hull of `vertices` (in the shape's frame), posed by `pose`.
  /// Throws Error when the vertices do not span a solid.
  [[nodiscard]] static RegionShape mesh(const std::vector<Eigen::Vector3d>& vertices,
                                        const Eigen::Isometry3d& pose);
};

/// Whether the shape contains p (root frame): box |R^T (p - c)| <= size / 2 componentwise;
/// sphere |p - c|^2 <= r^2; cylinder |h| <= height / 2 and the radial part^2 <= r^2; mesh: in
/// every half-space of the hull (grown by its rounding slack).
[[nodiscard]] bool regionContains(const RegionShape& shape, const Eigen::Vector3d& p);
/// The Euclidean distance from p to the shape (0 inside); for a mesh a lower bound of it (the
/// largest violation of the hull's half-spaces).
[[nodiscard]] double regionDistance(const RegionShape& shape, const Eigen::Vector3d& p);

/// moveit_msgs/PositionConstraint: the point `offset` of link `link` (in the link frame) lies in
/// one of the region's shapes (MoveIt: the first shape containing it decides).
struct PositionGoal {
  std::string link;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::vector<RegionShape> region;
  double weight = 1.0;
};

/// moveit_msgs/OrientationConstraint parameterization values.
enum class OrientationParameterization { kXyzEulerAngles = 0, kRotationVector = 1 };

/// moveit_msgs/OrientationConstraint: the rotation diff = desired^T R_link (both in the root
/// frame) has, per axis, an error below tolerance + machine epsilon:
/// - kXyzEulerAngles: intrinsic XYZ Euler angles of diff (roll in [-pi, pi], pitch in
///   [-pi/2, pi/2], yaw in [-pi, pi]); at the pitch singularity (cos(pitch) ~ 0) roll holds the
///   combined angle and yaw 0, and when that angle exceeds the z tolerance it is taken as yaw
///   instead; each angle then wrapped to its absolute value in [0, pi];
/// - kRotationVector: |angle * axis| componentwise, of diff's angle-axis (angle in [0, pi]).
struct OrientationGoal {
  std::string link;
  /// The desired orientation of the link in the root frame (unit).
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
  /// absolute_x/y/z_axis_tolerance (radians, as absolute values).
  Eigen::Vector3d tolerance = Eigen::Vector3d::Zero();
  OrientationParameterization parameterization = OrientationParameterization::kXyzEulerAngles;
  double weight = 1.0;
};

/// The per-axis errors of MoveIt's OrientationConstraint::decide for a link rotation (root
/// frame), each in [0, pi].
[[nodiscard]] Eigen::Vector3d orientationError(const OrientationGoal& goal,
                                               const Eigen::Matrix3d& linkRotation);
/// MoveIt's decision: every orientationError component < tolerance + machine epsilon.
[[nodiscard]] bool orientationSatisfied(const OrientationGoal& goal,
                                        const Eigen::Matrix3d& linkRotation);

/// Settings of PoseGoal (defaults in the comments).
struct PoseGoalSettings {
  /// The solver of the goal samples (IkSettings' defaults).
  IkSettings ik;
  /// Inverse-kinematics solves per goal sample before it falls back to a known goal state (10).
  int sampleTries = 10;
  /// Seed of the generator that finds the representative goal state at construction (1).
  std::uint64_t seed = 1;
};

/// X_goal = the configurations (within the joint limits) meeting every position and orientation
/// constraint, decided exactly as MoveIt decides them. All constraints are on one link.
/// - sample(): inverse kinematics of the link from a random configuration (drawn from the
///   caller's generator) to a point drawn uniformly in the inner half of one of the first
///   position constraint's shapes (scaled by 1/2 about its centre) with the first orientation
///   constraint's orientation, until a solution meets every constraint (sampleTries solves);
///   when none does, the representative. A position-only or orientation-only goal solves for
///   position or orientation only. Collisions are not checked here: the growth modules and the
///   planner check the samples (connect's goal roots, extend's goal-biased targets).
/// - distance(x): 0 inside; outside, the largest over the constraints of the violation (distance
///   of the point to the region; rotation angle of diff minus the sum of the tolerances) divided
///   by a Lipschitz constant of the link point's position (KinematicChain::positionLipschitz) or
///   orientation (sqrt of the number of revolute joints): a lower bound of the joint-space
///   distance to X_goal (at least the smallest positive double, so isSatisfied is membership).
/// - representative(): a goal state found by inverse kinematics at construction (seeded by
///   settings.seed; not collision-checked). states() is empty, so connect and lean-connect draw
///   their goal roots through sample().
/// - sampleNear(seed): see doSampleNear.
/// sample() and sampleNear() are serialised by a mutex (one solver); distance() allocates
/// nothing.
class PoseGoal final : public Goal {
 public:
  /// Throws Error for no constraints, constraints on several links, an unknown link, a position
  /// constraint without shapes, a negative size or tolerance, a non-finite or non-positive
  /// weight, or when no goal state is found (the pose is out of reach within the limits).
  PoseGoal(const RobotModel& robot, std::vector<PositionGoal> positions,
           std::vector<OrientationGoal> orientations, PoseGoalSettings settings = {});

  [[nodiscard]] const State& representative() const override { return representative_; }
  [[nodiscard]] bool isPointGoal() const override { return false; }
  [[nodiscard]] int dimension() const override { return static_cast<int>(representative_.size()); }
  [[nodiscard]] const std::vector<PositionGoal>& positions() const { return positions_; }
  [[nodiscard]] const std::vector<OrientationGoal>& orientations() const { return orientations_; }
  /// Whether q meets every constraint (MoveIt's decide() of each, all true).
  [[nodiscard]] bool satisfies(ConstStateRef q) const;

 protected:
  bool doDistanceIsExact() const override { return false; }
  double doDistance(ConstStateRef x) const override;
  void doSample(Rng& rng, StateRef out) const override;
  /// Inverse kinematics started at `seed` towards the point of the first position constraint's
  /// inner half (its shapes scaled by 1/2) nearest to the seed's link point, with the first
  /// orientation constraint's orientation: a goal state near seed, for moving a path's end.
  bool doSampleNear(ConstStateRef seed, Rng& rng, StateRef out) const override;

 private:
  /// One IK solve towards a target drawn from rng; true when the solution meets the goal.
  bool trySample(Rng& rng, StateRef out) const;

  std::vector<PositionGoal> positions_;
  std::vector<OrientationGoal> orientations_;
  PoseGoalSettings settings_;
  std::vector<KinematicChain> positionChains_;  // tip = the constraint's offset
  KinematicChain linkChain_;
  double angleLipschitz_ = 0.0;
  IkMode mode_ = IkMode::kPose;
  State lower_, upper_, representative_;
  mutable std::mutex mutex_;
  mutable InverseKinematics ik_;
  mutable State seed_;
};

/// How a pose goal is planned to (MoveItProblemSpec::poseGoalMode; `pose_goal_mode` in a moveit
/// environment file, `lesplan plan --pose-goal`).
enum class PoseGoalMode {
  /// The goal region X_goal of PoseGoal, sampled by inverse kinematics while planning.
  kRegion,
  /// One configuration: of K inverse-kinematics solutions (NearestIkGoal), the collision-free one
  /// nearest the start, as a planner without pose goals is used (solve IK once, plan to a joint
  /// goal).
  kNearestIk
};
/// The names of the modes, in enum order: "region", "nearest-ik".
[[nodiscard]] const std::vector<std::string>& poseGoalModeNames();
/// The mode named `name`; throws Error naming it and listing the names (with "did you mean").
[[nodiscard]] PoseGoalMode parsePoseGoalMode(const std::string& name);
/// The default K of kNearestIk.
inline constexpr int kDefaultNearestIkSolutions = 32;

/// X_goal = one configuration: among `count` goal samples of a PoseGoal (inverse-kinematics
/// solutions, each drawn by PoseGoal::sample from one generator seeded by `seed`, kept when they
/// meet the goal's constraints), the collision-free one nearest (joint-space Euclidean distance;
/// the first drawn among equals) the start. The candidates are drawn at construction; prepare()
/// (called by the Planner with its collision checker) picks the nearest valid one, and before it
/// the nearest one stands. A point goal of tolerance 0, like GoalState.
class NearestIkGoal final : public Goal {
 public:
  /// Throws Error when count < 1 or no sample meets the constraints.
  NearestIkGoal(const PoseGoal& goal, ConstStateRef start, int count, std::uint64_t seed);

  [[nodiscard]] const State& representative() const override;
  [[nodiscard]] bool isPointGoal() const override { return true; }
  [[nodiscard]] int dimension() const override { return static_cast<int>(start_.size()); }
  [[nodiscard]] std::span<const State> states() const override { return {&representative(), 1}; }
  /// The solutions kept, in the order drawn.
  [[nodiscard]] const std::vector<State>& solutions() const { return solutions_; }

 protected:
  double doDistance(ConstStateRef x) const override;
  void doSample(Rng&, StateRef out) const override { out = representative(); }
  /// Throws Error when no solution is collision-free.
  void doPrepare(const std::function<bool(ConstStateRef)>& isValid) const override;

 private:
  /// The index of the nearest solution isValid accepts; solutions_.size() when none.
  std::size_t nearestOf(const std::function<bool(ConstStateRef)>& isValid) const;

  State start_;
  std::vector<State> solutions_;
  int draws_;
  mutable std::atomic<std::size_t> chosen_ = 0;  // planners may share the goal
};

}  // namespace lesplan
