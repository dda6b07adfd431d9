#pragma once
/// @file time_parameterization.h
/// Time-optimal time parameterisation of a piecewise-linear joint path under per-joint velocity
/// and acceleration limits: the trajectory a controller follows (positions, velocities,
/// accelerations over time), as MoveIt's time-optimal trajectory generation (TOTG) gives it.
/// Reference: Kunz & Stilman, "Time-Optimal Trajectory Generation for Path Following with
/// Bounded Acceleration and Velocity", RSS 2012.

#include <memory>
#include <vector>

#include "lesplan/core/types.h"

namespace lesplan {

/// Per-joint limits of a time parameterisation and the scaling applied to them (MoveIt's
/// max_velocity_scaling_factor and max_acceleration_scaling_factor).
struct MotionLimits {
  /// |q_dot_i| <= velocityScaling * maxVelocity[i]; finite and > 0.
  State maxVelocity;
  /// |q_ddot_i| <= accelerationScaling * maxAcceleration[i]; finite and > 0.
  State maxAcceleration;
  /// In (0, 1].
  double velocityScaling = 1.0;
  double accelerationScaling = 1.0;
};

/// One point of a trajectory: the state, its time derivatives and the time from the start.
struct TrajectoryPoint {
  double time = 0.0;
  State position;
  State velocity;
  State acceleration;
};

/// A time-parameterised path through waypoints: the path q(s) (s = arc length in joint space)
/// with a path velocity s_dot(t). Immutable.
///
/// Without blends (maxDeviation 0) the polyline is followed exactly. Its direction jumps at an
/// interior corner, so a finite acceleration needs s_dot = 0 there; each segment's phase-plane
/// constraints are then constant: s_dot <= v = min_i velocityScaling * maxVelocity[i] / |d_i|
/// and |s_ddot| <= a = min_i accelerationScaling * maxAcceleration[i] / |d_i| over the joints i
/// that move (d = the unit direction of the segment). The maximum velocity curve is the constant
/// v and the phase-plane solution of Kunz & Stilman (forward integration at +a from each rest
/// point, backward integration at -a from the next, the velocity limit between, the switching
/// points at the corners) is the trapezoidal profile s_dot(s) = min(sqrt(2 a s), v,
/// sqrt(2 a (L - s))), the time-optimal rest-to-rest motion along the segment: T = L / v + v / a
/// when L >= v^2 / a, T = 2 sqrt(L / a) otherwise. Collinear corners (the direction unchanged
/// within 1e-9 in cosine) are not stops: their segments merge.
///
/// With maxDeviation > 0 each corner is replaced by a circular arc tangent to both segments that
/// passes within maxDeviation (Euclidean, joint space) of the waypoint and uses at most half of
/// either segment (Kunz & Stilman, section IV); a reversal (the direction turning by more than
/// 179.9 degrees) stays a stop. The path is then C1 and followed without stopping; the path
/// velocity is the phase-plane solution on a grid of s (steps of at most 1e-3 rad, line-arc
/// junctions on the grid): the maximum velocity curve from the velocity and acceleration
/// constraints (the latter with the arc's curvature), the largest s_dot reachable by forward
/// integration at the largest feasible s_ddot from the start and by backward integration at the
/// smallest from the end (and from every stop), and their minimum; the switching points of
/// Kunz & Stilman are where the two meet or touch the limit curve. Each grid cell then has a
/// constant s_ddot, lowered where needed (repeated forward and backward sweeps) until it lies in
/// the range the acceleration limits allow at the cell's middle; arcs have cells of at most
/// 2e-3 rad of turn. The grid's profile holds its constraints to within 1 % between the grid's
/// points on the arcs (0.6 % at most in tests; exactly on the lines), so a blended trajectory is
/// planned with limits kBlendLimitMargin below the given ones, and the given limits hold at every
/// time. When the sweeps do not settle, or the blended motion is not shorter than the exact
/// polyline's, the corners are not blended (maxDeviation() is then 0).
/// Reference: Kunz & Stilman 2012, sections III-VI.
class Trajectory final {
 public:
  /// The share by which a blended trajectory's velocity and acceleration limits are lowered.
  static constexpr double kBlendLimitMargin = 0.02;
  /// The time-optimal trajectory along the polyline `waypoints` (at least one; all of one
  /// dimension d, finite) under `limits` (maxVelocity and maxAcceleration of dimension d,
  /// finite and > 0; scalings in (0, 1]), at rest at the first and the last waypoint. Repeated
  /// waypoints are kept (they are passed at the same time). Throws Error naming the first
  /// violated condition.
  /// With `maxDeviation` > 0 (finite) corners are blended (see the class comment).
  static Trajectory timeOptimal(const std::vector<State>& waypoints, const MotionLimits& limits,
                                double maxDeviation = 0.0);
  /// The blend deviation bound used (0: the exact polyline).
  [[nodiscard]] double maxDeviation() const { return maxDeviation_; }
  /// Whether waypoint i lies on the trajectory's path (false for a blended corner, whose time
  /// in waypointTimes() is that of the arc's middle, the point of the path nearest to it).
  [[nodiscard]] bool onPath(std::size_t i) const { return !blendedCorner_[i]; }

  /// The total time; 0 when every waypoint is the same.
  [[nodiscard]] double duration() const { return waypointTimes_.back(); }
  /// The time at which waypoint i is passed (non-decreasing; 0 for the first).
  [[nodiscard]] const std::vector<double>& waypointTimes() const { return waypointTimes_; }
  [[nodiscard]] const std::vector<State>& waypoints() const { return waypoints_; }
  /// The state at time t (clamped to [0, duration()]). At a stop between two segments the
  /// acceleration is the one of the segment that starts there (the right-hand limit); at the
  /// end it is 0.
  [[nodiscard]] TrajectoryPoint sample(double t) const;
  /// Points at every multiple of `dt` (> 0, finite) below the duration and at every waypoint
  /// time (grid points within 1e-6 s of a waypoint time are left out; repeated waypoints give one
  /// point), in increasing time: the first point is the start, the last the end, each waypoint's
  /// position appears exactly. MoveIt resamples TOTG trajectories the same way at its
  /// resample_dt (default 0.1 s), without the waypoint times.
  [[nodiscard]] std::vector<TrajectoryPoint> resample(double dt) const;

 private:
  /// One straight piece between two stops: start point, unit direction, length, path-velocity
  /// and path-acceleration limits, and the start time.
  struct Segment {
    State start;
    State direction;
    double length = 0.0;
    double maxSpeed = 0.0;
    double maxAcceleration = 0.0;
    double startTime = 0.0;
    double duration = 0.0;
    /// Index of the waypoint the segment ends at.
    std::size_t endWaypoint = 0;
  };
  Trajectory() = default;
  /// The trajectory along the polyline itself, at rest at each corner.
  static Trajectory exactPolyline(const std::vector<State>& waypoints, const MotionLimits& limits);
  void addSegment(std::size_t first, std::size_t last, const MotionLimits& limits);
  [[nodiscard]] TrajectoryPoint sampleSegment(const Segment& g, double tau) const;

  std::vector<State> waypoints_;
  std::vector<double> waypointTimes_;
  std::vector<Segment> segments_;
  std::vector<bool> blendedCorner_;
  double maxDeviation_ = 0.0;
  /// The blended path and its path-velocity profile (null without blends).
  struct Blended;
  std::shared_ptr<const Blended> blended_;
};

/// The duration of the time-optimal rest-to-rest motion over `length` (>= 0) with path velocity
/// at most `maxSpeed` and path acceleration at most `maxAcceleration` in magnitude (both > 0):
/// the trapezoidal (or, when the velocity limit is not reached, triangular) bang-bang profile.
[[nodiscard]] double restToRestDuration(double length, double maxSpeed, double maxAcceleration);

}  // namespace lesplan
