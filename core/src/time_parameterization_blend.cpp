#include "time_parameterization_blend.h"

#include <algorithm>
#include <cmath>

namespace lesplan {
namespace {

using Piece = detail::BlendPiece;

/// Corners whose directions have a cosine above this are straight (no blend, no stop); below
/// kReversalCosine (a turn by more than 179.9 degrees) they stay stops.
constexpr double kStraightCosine = 1.0 - 1e-9;
const double kReversalCosine = -std::cos(1e-3 * std::acos(-1.0) / 1.8);
/// The largest grid step (rad) and the most cells of a path.
constexpr double kMaxStep = 1e-3;
constexpr double kMaxCells = 2e5;
constexpr double kArcStep = 2e-3;
/// The largest grid step (rad) on a straight piece: its constraints are constant there, so the
/// grid only places the switching points (a coarser grid costs at most a cell's time at each).
constexpr double kLineStep = 1e-2;
/// Components of a unit tangent below this are a joint that does not move.
constexpr double kStill = 1e-12;

/// The path through the distinct waypoints: its pieces, the arc lengths at which it must be at
/// rest (ends and reversals), and per distinct waypoint the arc length nearest to it and whether
/// it is a blended corner.
struct PathPieces {
  std::vector<Piece> pieces;
  std::vector<double> stops;
  std::vector<double> waypointS;
  std::vector<bool> blended;
  double length = 0.0;
};

void addLine(PathPieces& out, const State& from, const State& to) {
  const double n = (to - from).norm();
  if (!(n > 1e-12)) return;
  Piece p;
  p.a = from;
  p.x = (to - from) / n;
  p.length = n;
  p.s0 = out.length;
  out.length += n;
  out.pieces.push_back(std::move(p));
}

/// Appends the arc blending the corner `q` from direction y1 to y2 (cosine `c`), at most
/// `maxDeviation` from q and using at most `half1` / `half2` of the segments; returns the
/// points where it starts and ends through `start` and `end`.
void addArc(PathPieces& out, const State& q, const State& y1, const State& y2, double c,
            double half1, double half2, double maxDeviation, State& start, State& end) {
  const double alpha = std::acos(std::clamp(c, -1.0, 1.0));
  const double half = alpha / 2;
  const double l = std::min({half1, half2, maxDeviation * std::sin(half) / (1.0 - std::cos(half))});
  const double r = l / std::tan(half);
  const State bisector = (y2 - y1).normalized();
  const State centre = q + bisector * (r / std::cos(half));
  start = q - l * y1;
  end = q + l * y2;
  Piece p;
  p.arc = true;
  p.a = centre;
  p.x = (start - centre).normalized();
  p.y = y1;
  p.r = r;
  p.length = alpha * r;
  p.s0 = out.length;
  out.length += p.length;
  out.pieces.push_back(std::move(p));
}

PathPieces buildPath(const std::vector<State>& pts, double maxDeviation) {
  PathPieces out;
  out.stops.push_back(0.0);
  out.waypointS.push_back(0.0);
  out.blended.push_back(false);
  State cursor = pts.front();
  for (std::size_t j = 1; j + 1 < pts.size(); ++j) {
    const State y1 = (pts[j] - pts[j - 1]).normalized();
    const State y2 = (pts[j + 1] - pts[j]).normalized();
    const double c = y1.dot(y2);
    if (c > kStraightCosine || c < kReversalCosine) {
      addLine(out, cursor, pts[j]);
      cursor = pts[j];
      out.waypointS.push_back(out.length);
      out.blended.push_back(false);
      if (c < kReversalCosine) out.stops.push_back(out.length);
      continue;
    }
    State start, end;
    const double half1 = (pts[j] - pts[j - 1]).norm() / 2, half2 = (pts[j + 1] - pts[j]).norm() / 2;
    PathPieces arc;  // built aside so that the line before it comes first
    addArc(arc, pts[j], y1, y2, c, half1, half2, maxDeviation, start, end);
    addLine(out, cursor, start);
    arc.pieces.front().s0 = out.length;
    out.waypointS.push_back(out.length + arc.pieces.front().length / 2);
    out.blended.push_back(true);
    out.length += arc.pieces.front().length;
    out.pieces.push_back(std::move(arc.pieces.front()));
    cursor = end;
  }
  addLine(out, cursor, pts.back());
  out.waypointS.push_back(out.length);
  out.blended.push_back(false);
  out.stops.push_back(out.length);
  return out;
}

/// q' and q'' on an arc at the angle whose cosine and sine are c and s.
void arcTangent(const Piece& p, double c, double s, Eigen::Ref<State> dq, Eigen::Ref<State> ddq) {
  dq = -s * p.x + c * p.y;
  ddq = -(c * p.x + s * p.y) / p.r;
}

/// The cosine and sine of the angle of arc `p` at path arc length `sPath`.
void arcAngle(const Piece& p, double sPath, double& c, double& s) {
  const double u = std::clamp(sPath - p.s0, 0.0, p.length);
  c = std::cos(u / p.r), s = std::sin(u / p.r);
}

/// q' and q'' of piece `p` at path arc length `sPath`.
void tangentOf(const Piece& p, double sPath, Eigen::Ref<State> dq, Eigen::Ref<State> ddq) {
  if (!p.arc) {
    dq = p.x;
    ddq.setZero();
    return;
  }
  double c, s;
  arcAngle(p, sPath, c, s);
  arcTangent(p, c, s, dq, ddq);
}

/// Points of the grid, one per cell (its start, its end or its middle): on an arc the cosine and
/// sine of the point's angle, from which q' and q'' follow (arcTangent); on a line q' = x and
/// q'' = 0. Two numbers a point instead of q' and q'' (2 d): a grid of thousands of cells touches
/// a few pages of memory, not hundreds (Kunz & Stilman need the constraints at each cell's ends
/// and middle).
struct GridPoints {
  std::vector<double> c, s;
  explicit GridPoints(std::size_t cells) : c(cells, 1.0), s(cells, 0.0) {}
};

/// The grid over the path: nodes s (arc length), each cell's piece, and its points at each cell's
/// start, end and middle (in the cell's piece).
struct Grid {
  const std::vector<Piece>* pieces;
  std::vector<double> s;
  std::vector<std::size_t> cellPiece;
  GridPoints atStart, atEnd, atMid;
};

/// q' and q'' at point k of `at` (dq and ddq are sized to the dimension).
void tangentAt(const Grid& g, const GridPoints& at, std::size_t k, State& dq, State& ddq) {
  const Piece& p = (*g.pieces)[g.cellPiece[k]];
  if (!p.arc) {
    dq = p.x;
    ddq.setZero();
    return;
  }
  arcTangent(p, at.c[k], at.s[k], dq, ddq);
}

/// The largest squared path velocity the velocity and acceleration limits allow at a point
/// (the maximum velocity curve squared): x <= (v_i / |q'_i|)^2, |q''_i| x <= a_i where q'_i = 0,
/// and for each pair of moving joints lower_i(x) <= upper_j(x) (Kunz & Stilman, eq. 19-22).
double maxSquaredSpeed(const State& dq, const State& ddq, const State& v, const State& a,
                       std::vector<double>& ratio) {
  double x = kInfinity;
  const Eigen::Index d = dq.size();
  const bool straight = (ddq.array() == 0.0).all();
  if (!straight) {
    // -q''_j / q'_j of each moving joint, computed once for all pairs.
    ratio.resize(static_cast<std::size_t>(d));
    for (Eigen::Index j = 0; j < d; ++j) {
      ratio[static_cast<std::size_t>(j)] = std::abs(dq[j]) < kStill ? 0.0 : -ddq[j] / dq[j];
    }
  }
  for (Eigen::Index i = 0; i < d; ++i) {
    const double g = std::abs(dq[i]);
    if (g < kStill) {
      if (std::abs(ddq[i]) > 0) x = std::min(x, a[i] / std::abs(ddq[i]));
      continue;
    }
    x = std::min(x, (v[i] / g) * (v[i] / g));
    if (straight) continue;  // every k below is 0: no pair binds
    const double ki = ratio[static_cast<std::size_t>(i)];
    for (Eigen::Index j = 0; j < d; ++j) {
      const double h = std::abs(dq[j]);
      if (j == i || h < kStill) continue;
      const double kj = ratio[static_cast<std::size_t>(j)];
      if (ki > kj) x = std::min(x, (a[i] / g + a[j] / h) / (ki - kj));
    }
  }
  return x;
}

/// The range of s_ddot the acceleration limits allow at squared path velocity x.
void accelerationRange(const State& dq, const State& ddq, const State& a, double x, double& lo,
                       double& hi) {
  lo = -kInfinity, hi = kInfinity;
  for (Eigen::Index i = 0; i < dq.size(); ++i) {
    const double g = dq[i];
    if (std::abs(g) < kStill) continue;
    const double e1 = (-a[i] - ddq[i] * x) / g, e2 = (a[i] - ddq[i] * x) / g;
    lo = std::max(lo, std::min(e1, e2));
    hi = std::min(hi, std::max(e1, e2));
  }
}

/// accelerationRange() at the grid's points. On a line q'' = 0: the range does not depend on x
/// and is the same at every point of the line, so it is computed once per line piece.
class CellRanges {
 public:
  CellRanges(const Grid& g, const State& a) : g_(g), a_(a) {
    const std::size_t cells = g.cellPiece.size();
    const Eigen::Index d = a.size();
    dq_.resize(d), ddq_.resize(d);
    line_.assign(cells, 0), lo_.assign(cells, 0.0), hi_.assign(cells, 0.0);
    for (std::size_t k = 0; k < cells; ++k) {
      if ((*g.pieces)[g.cellPiece[k]].arc) continue;
      line_[k] = 1;
      if (k > 0 && g.cellPiece[k] == g.cellPiece[k - 1]) {
        lo_[k] = lo_[k - 1], hi_[k] = hi_[k - 1];
      } else {
        tangentAt(g, g.atStart, k, dq_, ddq_);
        accelerationRange(dq_, ddq_, a, 0.0, lo_[k], hi_[k]);
      }
    }
  }
  [[nodiscard]] bool line(std::size_t k) const { return line_[k] != 0; }
  /// The range at point k of `at` and squared path velocity x.
  void at(const GridPoints& at, std::size_t k, double x, double& lo, double& hi) {
    if (line_[k] && std::isfinite(x)) {
      lo = lo_[k], hi = hi_[k];
      return;
    }
    tangentAt(g_, at, k, dq_, ddq_);
    accelerationRange(dq_, ddq_, a_, x, lo, hi);
  }

 private:
  const Grid& g_;
  const State& a_;
  State dq_, ddq_;
  std::vector<char> line_;
  std::vector<double> lo_, hi_;
};

/// Lowers the squared path velocities z until every cell's constant s_ddot lies in the range
/// the acceleration limits allow at its middle (at the mean squared path velocity): where it
/// accelerates too fast the end is lowered (forward integration), where it decelerates too fast the
/// start (backward integration), sweeping until nothing changes. Near the limit curve, where the
/// forward and backward curves of the grid meet it, this finds the switching points' backward
/// curves. False when the sweeps do not settle or a cell ends up at rest at both ends.
bool repairProfile(const Grid& g, std::vector<double>& z, CellRanges& ranges) {
  const std::vector<double>& s = g.s;
  const std::size_t cells = s.size() - 1;
  const auto range = [&](std::size_t k, double& lo, double& hi) {
    ranges.at(g.atMid, k, 0.5 * (z[k] + z[k + 1]), lo, hi);
  };
  for (int sweep = 0; sweep < 100; ++sweep) {
    bool changed = false;
    for (std::size_t k = 0; k < cells; ++k) {
      double lo, hi;
      range(k, lo, hi);
      const double h = s[k + 1] - s[k];
      const double sdd = (z[k + 1] - z[k]) / (2 * h);
      if (sdd > hi + 1e-6 * (1 + std::abs(hi))) {
        z[k + 1] = std::max(0.0, std::min(z[k + 1], z[k] + 2 * h * hi));
        changed = true;
      }
    }
    for (std::size_t k = cells; k-- > 0;) {
      double lo, hi;
      range(k, lo, hi);
      const double h = s[k + 1] - s[k];
      const double sdd = (z[k + 1] - z[k]) / (2 * h);
      if (sdd < lo - 1e-6 * (1 + std::abs(lo))) {
        z[k] = std::max(0.0, std::min(z[k], z[k + 1] - 2 * h * lo));
        changed = true;
      }
    }
    if (!changed) {
      for (std::size_t k = 0; k < cells; ++k) {
        if (!(z[k] + z[k + 1] > 0)) return false;
      }
      return true;
    }
  }
  return false;
}

/// Cells of piece `piece`: on an arc at most kArcStep radians a cell (the constraints turn with
/// the tangent), on a line up to kLineStep.
std::size_t cellsOf(const Piece& piece, double step, double length) {
  const double pieceStep = piece.arc ? std::min(step, kArcStep * piece.r)
                                     : std::max(step, std::min(kLineStep, length / 1000));
  return static_cast<std::size_t>(std::max(2.0, std::ceil(piece.length / pieceStep)));
}

Grid buildGrid(const std::vector<Piece>& pieces, double length) {
  const double step = std::max(std::min(kMaxStep, length / 1000), length / kMaxCells);
  std::size_t cells = 0;
  for (const Piece& piece : pieces) cells += cellsOf(piece, step, length);
  Grid g{&pieces, {}, {}, GridPoints(cells), GridPoints(cells), GridPoints(cells)};
  g.s.reserve(cells + 1);
  g.cellPiece.reserve(cells);
  g.s.push_back(0.0);
  for (std::size_t p = 0; p < pieces.size(); ++p) {
    const Piece& piece = pieces[p];
    const std::size_t n = cellsOf(piece, step, length);
    for (std::size_t i = 0; i < n; ++i) {
      const double s0 = piece.s0 + piece.length * static_cast<double>(i) / static_cast<double>(n);
      const double s1 = i + 1 == n ? piece.s0 + piece.length
                                   : piece.s0 + piece.length * static_cast<double>(i + 1) /
                                                    static_cast<double>(n);
      const std::size_t k = g.cellPiece.size();
      if (piece.arc) {
        if (i == 0) {
          arcAngle(piece, s0, g.atStart.c[k], g.atStart.s[k]);
        } else {  // s0 is the cell before's s1
          g.atStart.c[k] = g.atEnd.c[k - 1], g.atStart.s[k] = g.atEnd.s[k - 1];
        }
        arcAngle(piece, s1, g.atEnd.c[k], g.atEnd.s[k]);
        arcAngle(piece, 0.5 * (s0 + s1), g.atMid.c[k], g.atMid.s[k]);
      }
      g.s.push_back(s1);
      g.cellPiece.push_back(p);
    }
  }
  return g;
}

/// The maximum velocity curve squared at the grid's nodes (the lower of the adjacent cells'
/// ends and middles), 0 at the stops.
std::vector<double> limitCurve(const Grid& g, const CellRanges& ranges,
                               const std::vector<double>& stops, const State& v, const State& a) {
  const std::size_t cells = g.cellPiece.size();
  std::vector<double> cap(cells + 1, kInfinity);
  std::vector<double> ratio;
  State dq(a.size()), ddq(a.size());
  const auto speed = [&](const GridPoints& at, std::size_t k) {
    tangentAt(g, at, k, dq, ddq);
    return maxSquaredSpeed(dq, ddq, v, a, ratio);
  };
  double end = kInfinity;  // at the end of the cell before, the start of this one in its piece
  for (std::size_t k = 0; k < cells; ++k) {
    const bool samePoint = k > 0 && g.cellPiece[k] == g.cellPiece[k - 1];
    if (samePoint && ranges.line(k)) {  // a line's constraints are those of its first cell
      cap[k] = std::min(cap[k], end);
      cap[k + 1] = std::min(cap[k + 1], end);
      continue;
    }
    cap[k] = std::min(cap[k], samePoint ? end : speed(g.atStart, k));
    end = speed(g.atEnd, k);
    cap[k + 1] = std::min(cap[k + 1], end);
    const double mid = speed(g.atMid, k);
    cap[k] = std::min(cap[k], mid);
    cap[k + 1] = std::min(cap[k + 1], mid);
  }
  for (double stop : stops) {
    const auto it = std::lower_bound(g.s.begin(), g.s.end(), stop - 1e-12);
    cap[std::min<std::size_t>(it - g.s.begin(), cells)] = 0.0;
  }
  return cap;
}

/// The lower of the forward integration at the largest feasible s_ddot and the backward one at
/// the smallest, under the limit curve `cap`.
std::vector<double> integrateProfile(const Grid& g, CellRanges& ranges,
                                     const std::vector<double>& cap) {
  const std::size_t cells = g.cellPiece.size();
  std::vector<double> fwd(cells + 1, 0.0), bwd(cells + 1, 0.0);
  for (std::size_t k = 0; k < cells; ++k) {
    double lo0, hi0, lo1, hi1;
    ranges.at(g.atStart, k, fwd[k], lo0, hi0);
    ranges.at(g.atEnd, k, fwd[k], lo1, hi1);
    const double h = g.s[k + 1] - g.s[k];
    // Above the limit curve at either end (no feasible s_ddot): the forward curve is cut there,
    // and the backward curve from the switching point ahead bounds the profile; the forward
    // bound stays optimistic (the limit curve) instead of dropping to rest.
    fwd[k + 1] = lo0 > hi0 || lo1 > hi1
                     ? cap[k + 1]
                     : std::clamp(fwd[k] + 2 * h * std::min(hi0, hi1), 0.0, cap[k + 1]);
  }
  for (std::size_t k = cells; k-- > 0;) {
    double lo0, hi0, lo1, hi1;
    ranges.at(g.atStart, k, bwd[k + 1], lo0, hi0);
    ranges.at(g.atEnd, k, bwd[k + 1], lo1, hi1);
    const double h = g.s[k + 1] - g.s[k];
    bwd[k] = lo0 > hi0 || lo1 > hi1
                 ? cap[k]
                 : std::clamp(bwd[k + 1] - 2 * h * std::max(lo0, lo1), 0.0, cap[k]);
  }
  for (std::size_t k = 0; k <= cells; ++k) fwd[k] = std::min(fwd[k], bwd[k]);
  return fwd;
}

}  // namespace

void Trajectory::Blended::derivatives(const Piece& p, double sPath, State& q, State& dq,
                                      State& ddq) const {
  const double u = std::clamp(sPath - p.s0, 0.0, p.length);
  dq.resize(p.x.size());
  ddq.resize(p.x.size());
  tangentOf(p, sPath, dq, ddq);
  if (!p.arc) {
    q = p.a + u * p.x;
    return;
  }
  const double c = std::cos(u / p.r), s = std::sin(u / p.r);
  q = p.a + p.r * (c * p.x + s * p.y);
}

std::shared_ptr<const Trajectory::Blended> Trajectory::Blended::build(
    const std::vector<State>& waypoints, const MotionLimits& limits, double maxDeviation,
    std::vector<bool>& blendedCorner, std::vector<double>& waypointTimes) {
  // The distinct waypoints, and which one each waypoint is.
  std::vector<State> pts{waypoints.front()};
  std::vector<std::size_t> index(waypoints.size(), 0);
  for (std::size_t k = 1; k < waypoints.size(); ++k) {
    if (waypoints[k] != pts.back()) pts.push_back(waypoints[k]);
    index[k] = pts.size() - 1;
  }
  if (pts.size() < 3) return nullptr;
  PathPieces path = buildPath(pts, maxDeviation);
  if (std::none_of(path.blended.begin(), path.blended.end(), [](bool b) { return b; })) {
    return nullptr;
  }
  auto b = std::make_shared<Blended>();
  b->pieces = std::move(path.pieces);
  // The grid's profile may exceed its constraints between grid points (by well under 1 % in
  // tests): planning with limits kBlendLimitMargin lower keeps the true limits at every time.
  const double margin = 1.0 - Trajectory::kBlendLimitMargin;
  const State v = margin * limits.velocityScaling * limits.maxVelocity;
  const State a = margin * limits.accelerationScaling * limits.maxAcceleration;
  Grid grid = buildGrid(b->pieces, path.length);
  CellRanges ranges(grid, a);
  b->z = integrateProfile(grid, ranges, limitCurve(grid, ranges, path.stops, v, a));
  const std::size_t cells = grid.cellPiece.size();
  b->t.assign(cells + 1, 0.0);
  if (!repairProfile(grid, b->z, ranges)) return nullptr;
  b->s = std::move(grid.s);
  b->cellPiece = std::move(grid.cellPiece);
  for (std::size_t k = 0; k < cells; ++k) {
    const double speed = std::sqrt(b->z[k]) + std::sqrt(b->z[k + 1]);
    if (!(speed > 0)) throw Error("time parameterisation: the path velocity is 0 on a cell");
    b->t[k + 1] = b->t[k] + 2 * (b->s[k + 1] - b->s[k]) / speed;
  }
  blendedCorner.assign(waypoints.size(), false);
  waypointTimes.assign(waypoints.size(), 0.0);
  for (std::size_t k = 0; k < waypoints.size(); ++k) {
    blendedCorner[k] = path.blended[index[k]];
    waypointTimes[k] =
        k + 1 == waypoints.size() ? b->t.back() : b->timeAt(path.waypointS[index[k]]);
  }
  return b;
}

double Trajectory::Blended::timeAt(double sPath) const {
  if (sPath <= 0) return 0.0;
  if (sPath >= s.back()) return t.back();
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(s.begin(), s.end(), sPath) - s.begin()) - 1;
  const double h = s[k + 1] - s[k], delta = sPath - s[k];
  const double sd0 = std::sqrt(z[k]);
  const double sdd = (z[k + 1] - z[k]) / (2 * h);
  const double root = std::sqrt(std::max(sd0 * sd0 + 2 * sdd * delta, 0.0));
  return t[k] + (sd0 + root > 0 ? 2 * delta / (sd0 + root) : 0.0);
}

TrajectoryPoint Trajectory::Blended::sample(double time) const {
  const std::size_t cells = cellPiece.size();
  std::size_t k = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), time) - t.begin());
  k = std::clamp<std::size_t>(k, 1, cells) - 1;
  const double h = s[k + 1] - s[k];
  const double tau = std::clamp(time - t[k], 0.0, t[k + 1] - t[k]);
  const double sd0 = std::sqrt(z[k]);
  const double sdd = (z[k + 1] - z[k]) / (2 * h);
  const double sPath = std::clamp(s[k] + sd0 * tau + 0.5 * sdd * tau * tau, s[k], s[k + 1]);
  const double sd = std::max(sd0 + sdd * tau, 0.0);
  TrajectoryPoint p;
  p.time = time;
  State dq, ddq;
  derivatives(pieces[cellPiece[k]], sPath, p.position, dq, ddq);
  p.velocity = sd * dq;
  p.acceleration = sdd * dq + (sd * sd) * ddq;
  return p;
}

}  // namespace lesplan
