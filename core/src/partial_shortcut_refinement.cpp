#include "lesplan/core/partial_shortcut_refinement.h"

#include <algorithm>
#include <numeric>
#include <utility>

namespace lesplan {

const ParamSet<PartialShortcutOptions>& PartialShortcutOptions::paramSet() {
  static const ParamSet<PartialShortcutOptions> set =
      ParamSet<PartialShortcutOptions>("refinement 'partial-shortcut'")
          .add("attempts", &PartialShortcutOptions::attempts, ParamRange::atLeast(0),
               "random point pairs tried (each costs at most the waypoints between the points + 3 "
               "motion checks)")
          .add("joints", &PartialShortcutOptions::joints, ParamRange::atLeast(0),
               "coordinates interpolated per attempt, drawn without repetition (0: a number drawn "
               "from 1 to the dimension; above the dimension: all)")
          .add("snap", &PartialShortcutOptions::snap, ParamRange::closed(0.0, 0.5),
               "a drawn point within this fraction of the path's length of a waypoint is moved "
               "onto it (so fewer waypoints are added)");
  return set;
}

PartialShortcutRefinement::PartialShortcutRefinement(PartialShortcutOptions options)
    : options_(PartialShortcutOptions::paramSet().validated(options)) {}

void PartialShortcutRefinement::load(const std::vector<State>& path, const Objective& objective) {
  const Eigen::Index d = path.front().size();
  n_ = static_cast<Eigen::Index>(path.size());
  points_.resize(d, n_ + 8);
  for (Eigen::Index i = 0; i < n_; ++i) points_.col(i) = path[static_cast<std::size_t>(i)];
  cost_.resize(static_cast<std::size_t>(n_ - 1));
  for (Eigen::Index i = 0; i + 1 < n_; ++i) {
    cost_[static_cast<std::size_t>(i)] = objective.edgeCost(points_.col(i), points_.col(i + 1));
  }
  arc_.assign(static_cast<std::size_t>(n_), 0.0);
  updateArcLengths(1);
  a_.resize(d);
  b_.resize(d);
  joints_.resize(static_cast<std::size_t>(d));
  if (candidate_.rows() != d) candidate_.resize(d, 0);
}

void PartialShortcutRefinement::store(std::vector<State>& path) const {
  path.resize(static_cast<std::size_t>(n_));
  for (Eigen::Index i = 0; i < n_; ++i) path[static_cast<std::size_t>(i)] = points_.col(i);
}

void PartialShortcutRefinement::updateArcLengths(Eigen::Index from) {
  for (Eigen::Index i = std::max<Eigen::Index>(from, 1); i < n_; ++i) {
    arc_[static_cast<std::size_t>(i)] =
        arc_[static_cast<std::size_t>(i - 1)] + (points_.col(i) - points_.col(i - 1)).norm();
  }
}

double PartialShortcutRefinement::snapped(double t) const {
  const double reach = options_.snap * arc_.back();
  const auto end = arc_.begin() + n_;
  const auto next = std::upper_bound(arc_.begin(), end, t);  // arc_[0] = 0 <= t
  if (t - *(next - 1) <= reach) return *(next - 1);
  if (next != end && *next - t <= reach) return *next;
  return t;
}

bool PartialShortcutRefinement::drawSpan(Rng& rng, Span& span) {
  const double length = arc_.back();
  t0_ = snapped(rng.uniform(0.0, length));
  t1_ = snapped(rng.uniform(0.0, length));
  if (t0_ > t1_) std::swap(t0_, t1_);
  if (!(t1_ > t0_)) return false;
  const auto end = arc_.begin() + n_;
  // The first waypoint past a, and the first waypoint at or past b (both exist: t0 < t1 <=
  // length).
  const Eigen::Index first = std::upper_bound(arc_.begin(), end, t0_) - arc_.begin();
  span.after = std::lower_bound(arc_.begin(), end, t1_) - arc_.begin();
  if (span.after - 1 < first) return false;  // a and b on one edge
  span.before = first - 1;
  const auto at = [this](Eigen::Index i) { return arc_[static_cast<std::size_t>(i)]; };
  span.newA = t0_ > at(span.before);
  span.newB = t1_ < at(span.after);
  const auto point = [&](Eigen::Index i, double t, State& out) {  // on the edge i -> i + 1
    const double u = (t - at(i)) / (at(i + 1) - at(i));
    out = points_.col(i) + u * (points_.col(i + 1) - points_.col(i));
  };
  if (span.newA)
    point(span.before, t0_, a_);
  else
    a_ = points_.col(span.before);
  if (span.newB)
    point(span.after - 1, t1_, b_);
  else
    b_ = points_.col(span.after);
  return true;
}

void PartialShortcutRefinement::drawJoints(Rng& rng) {
  const auto d = static_cast<Eigen::Index>(joints_.size());
  jointCount_ = options_.joints == 0
                    ? static_cast<Eigen::Index>(rng.uniformInt(1, d))
                    : std::min<Eigen::Index>(static_cast<Eigen::Index>(options_.joints), d);
  std::iota(joints_.begin(), joints_.end(), Eigen::Index{0});
  if (jointCount_ == d) return;
  for (Eigen::Index k = 0; k < jointCount_; ++k) {  // a partial Fisher-Yates shuffle
    const auto pick =
        k + static_cast<Eigen::Index>(rng.uniformIndex(static_cast<std::uint64_t>(d - k)));
    std::swap(joints_[static_cast<std::size_t>(k)], joints_[static_cast<std::size_t>(pick)]);
  }
}

double PartialShortcutRefinement::buildCandidate(const Span& span,
                                                 const RefinementContext& context) {
  const Eigen::Index inner = span.after - span.before - 1;
  candidateCount_ = inner + (span.newA ? 1 : 0) + (span.newB ? 1 : 0);
  if (candidate_.cols() < candidateCount_) candidate_.resize(Eigen::NoChange, 2 * candidateCount_);
  Eigen::Index c = 0;
  if (span.newA) candidate_.col(c++) = a_;
  const double scale = 1.0 / (t1_ - t0_);
  for (Eigen::Index j = span.before + 1; j < span.after; ++j, ++c) {
    candidate_.col(c) = points_.col(j);
    const double u = (arc_[static_cast<std::size_t>(j)] - t0_) * scale;
    for (Eigen::Index k = 0; k < jointCount_; ++k) {
      const Eigen::Index q = joints_[static_cast<std::size_t>(k)];
      candidate_(q, c) = a_(q) + u * (b_(q) - a_(q));
    }
  }
  if (span.newB) candidate_.col(c++) = b_;
  // Interpolation between states of the box stays in it up to rounding; the clamp makes it exact.
  for (Eigen::Index k = 0; k < candidateCount_; ++k) context.space.clamp(candidate_.col(k));
  const Objective& objective = context.objective;
  candidateCost_.resize(static_cast<std::size_t>(candidateCount_ + 1));
  double total = 0.0;
  for (Eigen::Index e = 0; e <= candidateCount_; ++e) {
    const auto from = e == 0 ? points_.col(span.before) : candidate_.col(e - 1);
    const auto to = e == candidateCount_ ? points_.col(span.after) : candidate_.col(e);
    candidateCost_[static_cast<std::size_t>(e)] = objective.edgeCost(from, to);
    total += candidateCost_[static_cast<std::size_t>(e)];
  }
  return total;
}

bool PartialShortcutRefinement::candidateIsValid(const Span& span,
                                                 CollisionChecker& collision) const {
  for (Eigen::Index e = 0; e <= candidateCount_; ++e) {
    const auto from = e == 0 ? points_.col(span.before) : candidate_.col(e - 1);
    const auto to = e == candidateCount_ ? points_.col(span.after) : candidate_.col(e);
    if (!collision.isValidMotion(from, to)) return false;
  }
  return true;
}

void PartialShortcutRefinement::accept(const Span& span) {
  const Eigen::Index grow = candidateCount_ - (span.after - span.before - 1);
  if (n_ + grow > points_.cols()) points_.conservativeResize(Eigen::NoChange, 2 * (n_ + grow));
  for (Eigen::Index i = n_ - 1; i >= span.after; --i) points_.col(i + grow) = points_.col(i);
  points_.middleCols(span.before + 1, candidateCount_) = candidate_.leftCols(candidateCount_);
  const auto pos = static_cast<std::ptrdiff_t>(span.before);
  cost_.insert(cost_.begin() + pos, static_cast<std::size_t>(grow), 0.0);
  std::copy(candidateCost_.begin(), candidateCost_.end(), cost_.begin() + pos);
  n_ += grow;
  arc_.resize(static_cast<std::size_t>(n_));
  updateArcLengths(span.before + 1);
}

void PartialShortcutRefinement::doRefine(std::vector<State>& path, const RefinementContext& context,
                                         Rng& rng, const Deadline& deadline) {
  if (path.size() < 3) return;
  const Objective& objective = context.objective;
  load(path, objective);
  const double margin = kRefinementMargin * pathCost(objective, path);
  bool changed = false;
  Span span;
  for (std::int64_t attempt = 0; attempt < options_.attempts; ++attempt) {
    if (deadline.expired() || !(arc_.back() > 0.0)) break;
    if (!drawSpan(rng, span)) continue;
    drawJoints(rng);
    double old = 0.0;
    for (Eigen::Index e = span.before; e < span.after; ++e)
      old += cost_[static_cast<std::size_t>(e)];
    if (!(buildCandidate(span, context) < old - margin)) continue;
    if (!candidateIsValid(span, context.collision)) continue;
    accept(span);
    changed = true;
  }
  if (changed) store(path);
}

}  // namespace lesplan
