#pragma once
// The blended path of Trajectory (lines and circular arcs) and its path-velocity profile on a grid
// of s; internal to time_parameterization*.cpp. Reference: Kunz & Stilman 2012.

#include <memory>
#include <vector>

#include "lesplan/core/time_parameterization.h"

namespace lesplan {

namespace detail {
/// A line a + u x (u in [0, length]) or an arc a + r (x cos(u / r) + y sin(u / r)) (a the
/// centre, x and y orthonormal), starting at arc length s0 of the path.
struct BlendPiece {
  bool arc = false;
  State a, x, y;
  double r = 0.0;
  double length = 0.0;
  double s0 = 0.0;
};
}  // namespace detail

struct Trajectory::Blended {
  using Piece = detail::BlendPiece;
  std::vector<Piece> pieces;
  /// Grid nodes: arc length, squared path velocity, time; cellPiece[k] is the piece of the cell
  /// [node k, node k + 1].
  std::vector<double> s, z, t;
  std::vector<std::size_t> cellPiece;

  /// The blended path and its profile, or null when no corner of `waypoints` is blended (then
  /// the exact polyline applies). Sets `blendedCorner` and `waypointTimes` (sized as waypoints).
  static std::shared_ptr<const Blended> build(const std::vector<State>& waypoints,
                                              const MotionLimits& limits, double maxDeviation,
                                              std::vector<bool>& blendedCorner,
                                              std::vector<double>& waypointTimes);
  /// q, q' and q'' of piece `p` at path arc length `sPath`.
  void derivatives(const Piece& p, double sPath, State& q, State& dq, State& ddq) const;
  [[nodiscard]] TrajectoryPoint sample(double time) const;
  /// The time at which the profile reaches arc length `sPath`.
  [[nodiscard]] double timeAt(double sPath) const;
};

}  // namespace lesplan
