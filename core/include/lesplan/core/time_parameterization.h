#pragma once
/// @file time_parameterization.h
/// Time-optimal time parameterisation of a piecewise-linear joint path under per-joint velocity
/// and acceleration limits: the trajectory a controller follows (positions, velocities,
/// accelerations over time), as MoveIt's time-optimal trajectory generation (TOTG) gives it.
/// Reference: Kunz & Stilman, "Time-Optimal Trajectory Generation for Path Following with
/// Bounded Acceleration and Velocity", RSS 2012.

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

/// A time-parameterised polyline: the path q(s) (s = arc length in joint space) with a path
/// velocity s_dot(t) that stops at every waypoint where the direction changes. Immutable.
///
/// The path is followed exactly (no blends). A polyline's direction jumps at an interior corner,
/// so a finite acceleration needs s_dot = 0 there; each segment's phase-plane constraints are
/// then constant: s_dot <= v = min_i velocityScaling * maxVelocity[i] / |d_i| and |s_ddot| <= a
/// = min_i accelerationScaling * maxAcceleration[i] / |d_i| over the joints i that move (d = the
/// unit direction of the segment). The maximum velocity curve is the constant v and the
/// phase-plane solution of Kunz & Stilman (forward integration at +a from each rest point,
/// backward integration at -a from the next, the velocity limit between, the switching points
/// at the corners) is the trapezoidal profile s_dot(s) = min(sqrt(2 a s), v, sqrt(2 a (L - s))),
/// the time-optimal rest-to-rest motion along the segment: T = L / v + v / a when L >= v^2 / a,
/// T = 2 sqrt(L / a) otherwise. Collinear corners (the direction unchanged within 1e-9 in
/// cosine) are not stops: their segments merge. Reference: Kunz & Stilman 2012, sections III-V.
class Trajectory final {
 public:
  /// The time-optimal trajectory along the polyline `waypoints` (at least one; all of one
  /// dimension d, finite) under `limits` (maxVelocity and maxAcceleration of dimension d,
  /// finite and > 0; scalings in (0, 1]), at rest at the first and the last waypoint. Repeated
  /// waypoints are kept (they are passed at the same time). Throws Error naming the first
  /// violated condition.
  static Trajectory timeOptimal(const std::vector<State>& waypoints, const MotionLimits& limits);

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
  void addSegment(std::size_t first, std::size_t last, const MotionLimits& limits);
  [[nodiscard]] TrajectoryPoint sampleSegment(const Segment& g, double tau) const;

  std::vector<State> waypoints_;
  std::vector<double> waypointTimes_;
  std::vector<Segment> segments_;
};

/// The duration of the time-optimal rest-to-rest motion over `length` (>= 0) with path velocity
/// at most `maxSpeed` and path acceleration at most `maxAcceleration` in magnitude (both > 0):
/// the trapezoidal (or, when the velocity limit is not reached, triangular) bang-bang profile.
[[nodiscard]] double restToRestDuration(double length, double maxSpeed, double maxAcceleration);

}  // namespace lesplan
