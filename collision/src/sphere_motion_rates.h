#pragma once
/// @file sphere_motion_rates.h
/// How fast the `spheres` robot can move along a straight motion in configuration space
/// (private to lesplan::collision).

#include <vector>

#include "sphere_kernel.h"

namespace lesplan::spheres {

/// Bounds on the speed of the robot's spheres along the motion q(t) = a + t (b - a), t in
/// [0, 1]: every point of link l (inside its bounding sphere) moves at most
/// sum_v |b_v - a_v| linkRate(l, v) metres per unit of t, and the distance between a point of
/// the first and one of the second link of checked pair p changes by at most
/// sum_v |b_v - a_v| pairRate(p, v).
///
/// A revolute joint turns a point at distance d from its axis at d metres per radian, and d is
/// at most the sum of the lengths of the fixed offsets from the joint to the link, the largest
/// travel of the prismatic joints between them and the link's bounding sphere's reach (the
/// triangle inequality); a prismatic joint moves it at one metre per metre. For a pair, only
/// the joints below the two links' common ancestor count: the others move both links as one.
/// So a stretch of the motion of parameter half-width h around t0 is free of collisions when
/// the robot at q(t0), with every radius grown by h times its rate, is (Kernel::screen).
/// Reference: Schwarzer, Saha & Latombe, "Adaptive dynamic collision checking for single and
/// multiple articulated robots in complex environments", IEEE Transactions on Robotics 21(3),
/// 2005 (the distance bound of Section III).
class SphereMotionRates {
 public:
  SphereMotionRates() = default;
  /// `travel[v]`: the largest |q_v| a prismatic variable v reaches (infinite when unbounded;
  /// unused for revolute variables). Pairs are taken in the view's order.
  SphereMotionRates(const RobotView& robot, int dof, const std::vector<double>& travel);

  /// The speed bounds of a motion whose variables change by absDelta[v] >= 0: link l's at
  /// speed[l], then pair p's at speed[numLinks + p], rounded up to float.
  void speeds(const double* absDelta, float* speed);

  [[nodiscard]] int numLinks() const { return numLinks_; }
  [[nodiscard]] int numPairs() const { return numPairs_; }

  /// The largest distance of a point of the robot from the root frame's origin.
  [[nodiscard]] double reach() const { return reach_; }

 private:
  /// Adds, for every joint on the path from body `body` up to (not including) body `stop`, the
  /// rate at which it moves the points of a ball of `radius` at `centre` in `body`'s frame.
  void addChain(const RobotView& robot, int body, int stop, const float* centre, float radius,
                const std::vector<double>& travel, double* rate);

  int dof_ = 0, numLinks_ = 0, numPairs_ = 0;
  /// rate_[v * (numLinks_ + numPairs_) + i]: of variable v for link i (i < numLinks_) or pair
  /// i - numLinks_, variable-major so that a motion's speeds are one pass per variable.
  std::vector<double> rate_;
  std::vector<double> sum_;  ///< speeds() scratch
  double reach_ = 0.0;
};

}  // namespace lesplan::spheres
