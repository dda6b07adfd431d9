#pragma once
/// @file inverse_kinematics.h
/// Forward kinematics, the geometric Jacobian and inverse kinematics of one link of a RobotModel
/// (the serial chain from the root to the link), for pose goals.

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "lesplan/core/rng.h"
#include "lesplan/core/types.h"
#include "lesplan/robot/robot_model.h"

namespace lesplan {

/// The 6 x dof geometric Jacobian: rows 0-2 the linear velocity of the tip point, rows 3-5 the
/// angular velocity of the link, both in the root frame.
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// The serial chain from a model's root to one link, with a tip frame fixed to the link (the
/// link frame composed with `tipOffset`). It copies what it needs from the model, so it outlives
/// it; its methods are const and allocate nothing (thread-safe).
class KinematicChain final {
 public:
  /// Throws Error naming the link when the model has none of that name.
  KinematicChain(const RobotModel& model, const std::string& link,
                 const Eigen::Isometry3d& tipOffset = Eigen::Isometry3d::Identity());

  /// Number of the model's active joints (configuration size); joints off the chain have zero
  /// Jacobian columns.
  [[nodiscard]] int dof() const { return static_cast<int>(lower_.size()); }
  [[nodiscard]] const std::string& linkName() const { return linkName_; }
  [[nodiscard]] const State& lower() const { return lower_; }
  [[nodiscard]] const State& upper() const { return upper_; }
  [[nodiscard]] const Eigen::Isometry3d& tipOffset() const { return tipOffset_; }
  /// Active joints on the chain (the others do not move the tip).
  [[nodiscard]] int chainJoints() const { return chainJoints_; }
  /// Revolute active joints on the chain.
  [[nodiscard]] int revoluteJoints() const { return revoluteJoints_; }

  /// The tip pose in the root frame for configuration q (size dof(), unchecked): the products of
  /// RobotModel::forwardKinematics, a rotation about a coordinate axis applied to the two columns
  /// it changes (link poses agree to rounding).
  [[nodiscard]] Eigen::Isometry3d pose(ConstStateRef q) const;
  /// The geometric Jacobian of the tip at q into `jacobian` (6 x dof(), unchecked); returns the
  /// tip pose. Column j: revolute, (z_j x (p - o_j), z_j); prismatic, (z_j, 0); z_j the joint
  /// axis and o_j the joint origin in the root frame, p the tip position.
  /// Reference: Siciliano, Sciavicco, Villani & Oriolo, "Robotics", 2009, section 3.1.
  Eigen::Isometry3d jacobian(ConstStateRef q, Jacobian& jacobian) const;

  /// An upper bound, over every configuration, of the distance from each active chain joint's
  /// axis to the tip point, root-squared-summed with prismatic joints counted 1: a Lipschitz
  /// constant of the tip position in q (|p(q) - p(q')| <= L |q - q'|).
  [[nodiscard]] double positionLipschitz() const { return positionLipschitz_; }

 private:
  struct Step {
    Eigen::Isometry3d origin;
    Eigen::Vector3d axis;
    JointType type = JointType::kFixed;
    int variable = -1;
    double held = 0.0;
    /// k when the axis is +-e_k, else -1.
    int principal = -1;
  };
  std::string linkName_;
  std::vector<Step> steps_;  // root first
  Eigen::Isometry3d tipOffset_;
  State lower_, upper_;
  int chainJoints_ = 0;
  int revoluteJoints_ = 0;
  double positionLipschitz_ = 0.0;
};

/// What an inverse-kinematics solve constrains: the tip position, the link orientation, or both.
enum class IkMode { kPose, kPosition, kOrientation };

/// Settings of InverseKinematics (defaults in the comments).
struct IkSettings {
  /// Success: tip position within positionTolerance (metres; 1e-5) of the target and link
  /// rotation within angleTolerance (radians, the angle of R_target^T R; 1e-4).
  double positionTolerance = 1e-5;
  double angleTolerance = 1e-4;
  /// Iterations of one attempt (15); attempts: the seed, then random restarts (uniform in the
  /// joint limits; 50 attempts in all). On random Panda poses from random seeds, 15 iterations
  /// and steps of 1.5 gave the least median time (tools/bench/ik_bench.cpp).
  int maxIterations = 15;
  int maxAttempts = 50;
  /// Initial Levenberg-Marquardt damping (1e-3), multiplied by 10 on a rejected step and by 0.3
  /// on an accepted one, within [1e-9, 1e6] (an attempt stops when it would exceed the maximum).
  double damping = 1e-3;
  /// The largest step |dq| (radians or metres; 1.5): longer steps are scaled down.
  double maxStep = 1.5;
  /// Throws Error naming the first setting that is not finite and positive (counts >= 1).
  void validate() const;
};

/// The outcome of InverseKinematics::solve.
struct IkResult {
  bool success = false;
  int attempts = 0;
  int iterations = 0;  ///< over all attempts
  double positionError = kInfinity;
  double angleError = kInfinity;
};

/// Damped least squares (Levenberg-Marquardt) on the 6-vector error (target position - tip
/// position; rotation vector of R_target R^T), dq = J^T (J J^T + lambda I)^-1 e. Joints at a
/// limit that the step would push further are held (their columns removed, the step solved
/// again: the clamping loop of Baerlocher & Boulic 2004), the step is then clamped to the
/// limits; attempts restart from configurations drawn uniformly in the limits. A step is accepted
/// when it lowers the squared error; the attempt ends on success, after maxIterations or when
/// the damping exceeds its maximum. The workspace is allocated at construction: solve() does not
/// allocate. Not thread-safe (one solver per thread).
/// Reference: Buss, "Introduction to inverse kinematics with Jacobian transpose, pseudoinverse
/// and damped least squares methods", 2004; Sugihara, "Solvability-unconcerned inverse
/// kinematics by the Levenberg-Marquardt method", IEEE T-RO 2011.
class InverseKinematics final {
 public:
  explicit InverseKinematics(KinematicChain chain, IkSettings settings = {});

  [[nodiscard]] const KinematicChain& chain() const { return chain_; }
  [[nodiscard]] const IkSettings& settings() const { return settings_; }

  /// Solves for q within the joint limits with the tip at `target` (as `mode` says: in kPosition
  /// only its translation counts, in kOrientation only its rotation). The first attempt starts at
  /// `seed` clamped to the limits, restarts draw from `rng`. On success `out` holds the solution;
  /// otherwise the configuration of least error found. Throws Error for a seed or out of the
  /// wrong size.
  IkResult solve(const Eigen::Isometry3d& target, ConstStateRef seed, Rng& rng, StateRef out,
                 IkMode mode = IkMode::kPose);

 private:
  /// The weighted error of `pose` against the target, into e_; returns its squared norm.
  double error(const Eigen::Isometry3d& pose);
  /// The damped least-squares step at q_ into step_, joints held at their limits removed.
  void computeStep(double lambda);
  /// One attempt from q_; returns whether it succeeded.
  bool attempt(IkResult& result, StateRef best, double& bestError);

  KinematicChain chain_;
  IkSettings settings_;
  Eigen::Isometry3d target_;
  Eigen::Matrix<double, 6, 1> weights_;
  Jacobian jacobian_, free_, candidateJacobian_;
  State q_, candidate_, step_;
  Eigen::Matrix<double, 6, 1> e_, candidateError_;
  double lastPosition_ = 0.0, lastAngle_ = 0.0;
};

}  // namespace lesplan
