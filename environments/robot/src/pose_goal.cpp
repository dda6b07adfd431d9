#include "lesplan/robot/pose_goal.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "convex_hull.h"
#include "lesplan/core/nearest_name.h"

namespace lesplan {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kEpsilon = std::numeric_limits<double>::epsilon();

/// An angle wrapped to its absolute value in [0, pi].
double absoluteAngle(double a) {
  const double n = std::fmod(std::abs(a), 2 * kPi);
  return std::min(2 * kPi - n, n);
}

/// Intrinsic XYZ Euler angles of r; `regular` is false at the pitch singularity, where roll holds
/// the combined angle and yaw is 0. Reference: Eigen's unsupported EulerSystem, as used by
/// MoveIt's kinematic_constraints.
Eigen::Vector3d xyzEuler(const Eigen::Matrix3d& r, bool& regular) {
  const double rsum = std::sqrt(
      (r(0, 0) * r(0, 0) + r(0, 1) * r(0, 1) + r(1, 2) * r(1, 2) + r(2, 2) * r(2, 2)) / 2);
  Eigen::Vector3d a;
  a[1] = std::atan2(r(0, 2), rsum);
  regular = rsum > 4 * kEpsilon;
  if (regular) {
    a[0] = std::atan2(-r(1, 2), r(2, 2));
    a[2] = std::atan2(-r(0, 1), r(0, 0));
  } else if (r(0, 2) > 0) {
    a[0] = std::atan2(r(1, 0) + r(2, 1), r(1, 1) - r(2, 0));
    a[2] = 0;
  } else {
    a[0] = std::atan2(r(2, 1) - r(1, 0), r(1, 1) + r(2, 0));
    a[2] = 0;
  }
  return a;
}

void requireWeight(double w, const std::string& what) {
  if (!(w > 0) || !std::isfinite(w)) {
    throw Error(what + ": weight must be finite and > 0, got " + std::to_string(w));
  }
}

/// The link all constraints name; throws for none or several.
std::string commonLink(const std::vector<PositionGoal>& p, const std::vector<OrientationGoal>& o) {
  if (p.empty() && o.empty()) throw Error("pose goal: no position or orientation constraint");
  const std::string link = p.empty() ? o.front().link : p.front().link;
  for (const auto& c : p) {
    if (c.link != link) {
      throw Error("pose goal: constraints on several links ('" + link + "', '" + c.link +
                  "') are not supported");
    }
  }
  for (const auto& c : o) {
    if (c.link != link) {
      throw Error("pose goal: constraints on several links ('" + link + "', '" + c.link +
                  "') are not supported");
    }
  }
  return link;
}

void validate(const std::vector<PositionGoal>& positions,
              const std::vector<OrientationGoal>& orientations) {
  for (const auto& c : positions) {
    const std::string what = "position constraint on '" + c.link + "'";
    requireWeight(c.weight, what);
    if (c.region.empty()) throw Error(what + ": no region shape");
    for (const RegionShape& s : c.region) {
      if (!(s.size.array() >= 0).all() || !s.size.allFinite()) {
        throw Error(what + ": region dimensions must be finite and >= 0");
      }
    }
    if (!c.offset.allFinite()) throw Error(what + ": target_point_offset must be finite");
  }
  for (const auto& c : orientations) {
    const std::string what = "orientation constraint on '" + c.link + "'";
    requireWeight(c.weight, what);
    if (!(c.tolerance.array() >= 0).all() || !c.tolerance.allFinite()) {
      throw Error(what + ": tolerances must be finite and >= 0");
    }
  }
}

/// The mean of a hull's points: inside it, the centre its inner half is scaled about.
Eigen::Vector3d hullCentre(const ConvexHull& hull) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : hull.points) c += p;
  return c / static_cast<double>(hull.points.size());
}

/// Whether x lies in the hull scaled by 1/2 about its centre c.
bool inInnerHalf(const ConvexHull& hull, const Eigen::Vector3d& c, const Eigen::Vector3d& x) {
  return hull.contains(c + 2.0 * (x - c), hull.slack);
}

/// A point uniform in the hull scaled by 1/2 about its centre: box samples of its bounds,
/// rejected outside (at most 1000; then the centre).
Eigen::Vector3d innerMeshPoint(const ConvexHull& hull, Rng& rng) {
  const Eigen::Vector3d c = hullCentre(hull);
  Eigen::Vector3d lo = c, hi = c;
  for (const Eigen::Vector3d& p : hull.points) {
    lo = lo.cwiseMin(c + 0.5 * (p - c));
    hi = hi.cwiseMax(c + 0.5 * (p - c));
  }
  for (int attempt = 0; attempt < 1000; ++attempt) {
    Eigen::Vector3d x;
    for (int i = 0; i < 3; ++i) x[i] = rng.uniform(lo[i], hi[i]);
    if (inInnerHalf(hull, c, x)) return x;
  }
  return c;
}

/// A point uniform in the shape scaled by 1/2 about its centre.
Eigen::Vector3d innerPoint(const RegionShape& s, Rng& rng) {
  Eigen::Vector3d local = Eigen::Vector3d::Zero();
  switch (s.type) {
    case RegionShape::Type::kBox:
      for (int i = 0; i < 3; ++i) local[i] = rng.uniform(-0.25, 0.25) * s.size[i];
      break;
    case RegionShape::Type::kSphere: {
      Eigen::Vector3d v;
      rng.unitBall(v);
      local = 0.5 * s.size[0] * v;
      break;
    }
    case RegionShape::Type::kCylinder: {
      Eigen::Vector2d v;
      rng.unitBall(v);
      local = Eigen::Vector3d(0.5 * s.size[0] * v[0], 0.5 * s.size[0] * v[1],
                              rng.uniform(-0.25, 0.25) * s.size[1]);
      break;
    }
    case RegionShape::Type::kMesh:
      local = innerMeshPoint(*s.hull, rng);
      break;
  }
  return s.pose * local;
}

/// The point of the shape's inner half (scaled by 1/2 about its centre, where goal samples aim)
/// nearest to p.
Eigen::Vector3d nearestInnerPoint(const RegionShape& s, const Eigen::Vector3d& p) {
  Eigen::Vector3d local = s.pose.inverse() * p;
  switch (s.type) {
    case RegionShape::Type::kBox:
      local = local.cwiseMax(-0.25 * s.size).cwiseMin(0.25 * s.size);
      break;
    case RegionShape::Type::kSphere:
      if (local.norm() > 0.5 * s.size[0]) local *= 0.5 * s.size[0] / local.norm();
      break;
    case RegionShape::Type::kCylinder: {
      const double radial = local.head<2>().norm();
      if (radial > 0.5 * s.size[0]) local.head<2>() *= 0.5 * s.size[0] / radial;
      local[2] = std::clamp(local[2], -0.25 * s.size[1], 0.25 * s.size[1]);
      break;
    }
    case RegionShape::Type::kMesh: {
      // The inner half's boundary on the segment from its centre to p (bisection): near the
      // nearest point, which a polytope gives only by a quadratic program.
      const Eigen::Vector3d c = hullCentre(*s.hull);
      if (inInnerHalf(*s.hull, c, local)) break;
      double in = 0.0, out = 1.0;
      for (int i = 0; i < 40; ++i) {
        const double mid = 0.5 * (in + out);
        (inInnerHalf(*s.hull, c, c + mid * (local - c)) ? in : out) = mid;
      }
      local = c + in * (local - c);
      break;
    }
  }
  return s.pose * local;
}

}  // namespace

bool regionContains(const RegionShape& s, const Eigen::Vector3d& p) {
  switch (s.type) {
    case RegionShape::Type::kBox: {
      const Eigen::Vector3d a =
          (s.pose.linear().transpose() * (p - s.pose.translation())).cwiseAbs();
      return a[0] <= s.size[0] / 2 && a[1] <= s.size[1] / 2 && a[2] <= s.size[2] / 2;
    }
    case RegionShape::Type::kSphere:
      return (s.pose.translation() - p).squaredNorm() <= s.size[0] * s.size[0];
    case RegionShape::Type::kCylinder: {
      const Eigen::Vector3d v = p - s.pose.translation();
      if (std::abs(v.dot(s.pose.linear().col(2))) > s.size[1] / 2) return false;
      const double b1 = v.dot(s.pose.linear().col(0)), b2 = v.dot(s.pose.linear().col(1));
      const double remaining = s.size[0] * s.size[0] - b1 * b1;
      return remaining >= 0.0 && b2 * b2 <= remaining;
    }
    case RegionShape::Type::kMesh:
      return s.hull->contains(s.pose.inverse() * p, s.hull->slack);
  }
  return false;
}

double regionDistance(const RegionShape& s, const Eigen::Vector3d& p) {
  const Eigen::Vector3d local = s.pose.inverse() * p;
  switch (s.type) {
    case RegionShape::Type::kBox:
      return (local.cwiseAbs() - s.size / 2).cwiseMax(0.0).norm();
    case RegionShape::Type::kSphere:
      return std::max(0.0, local.norm() - s.size[0]);
    case RegionShape::Type::kCylinder: {
      const double radial = std::max(0.0, local.head<2>().norm() - s.size[0]);
      const double axial = std::max(0.0, std::abs(local.z()) - s.size[1] / 2);
      return std::hypot(radial, axial);
    }
    case RegionShape::Type::kMesh:
      return std::max(0.0, -s.hull->depth(local) - s.hull->slack);
  }
  return kInfinity;
}

RegionShape RegionShape::mesh(const std::vector<Eigen::Vector3d>& vertices,
                              const Eigen::Isometry3d& pose) {
  RegionShape s;
  s.type = Type::kMesh;
  s.pose = pose;
  s.hull = std::make_shared<const ConvexHull>(convexHull(vertices));
  return s;
}

Eigen::Vector3d orientationError(const OrientationGoal& goal, const Eigen::Matrix3d& linkRotation) {
  const Eigen::Matrix3d diff = goal.orientation.toRotationMatrix().transpose() * linkRotation;
  if (goal.parameterization == OrientationParameterization::kRotationVector) {
    const Eigen::AngleAxisd aa(diff);
    return (aa.angle() * aa.axis()).cwiseAbs();
  }
  bool regular = true;
  Eigen::Vector3d a = xyzEuler(diff, regular);
  if (!regular && absoluteAngle(a[0]) > goal.tolerance[2] + kEpsilon) {
    a[2] = a[0];
    a[0] = 0;
  }
  return a.unaryExpr([](double v) { return absoluteAngle(v); });
}

bool orientationSatisfied(const OrientationGoal& goal, const Eigen::Matrix3d& linkRotation) {
  const Eigen::Vector3d e = orientationError(goal, linkRotation);
  return e[2] < goal.tolerance[2] + kEpsilon && e[1] < goal.tolerance[1] + kEpsilon &&
         e[0] < goal.tolerance[0] + kEpsilon;
}

PoseGoal::PoseGoal(const RobotModel& robot, std::vector<PositionGoal> positions,
                   std::vector<OrientationGoal> orientations, PoseGoalSettings settings)
    : positions_(std::move(positions)),
      orientations_(std::move(orientations)),
      settings_(settings),
      linkChain_(robot, commonLink(positions_, orientations_)),
      lower_(robot.lower()),
      upper_(robot.upper()),
      ik_(KinematicChain(
              robot, linkChain_.linkName(),
              Eigen::Isometry3d(Eigen::Translation3d(
                  positions_.empty() ? Eigen::Vector3d::Zero() : positions_.front().offset))),
          settings.ik),
      seed_(robot.dof()) {
  validate(positions_, orientations_);
  if (settings_.sampleTries < 1) throw Error("pose goal: sample_tries must be >= 1");
  for (const auto& c : positions_) {
    positionChains_.emplace_back(robot, c.link, Eigen::Isometry3d(Eigen::Translation3d(c.offset)));
  }
  angleLipschitz_ = std::sqrt(static_cast<double>(linkChain_.revoluteJoints()));
  mode_ = positions_.empty()      ? IkMode::kOrientation
          : orientations_.empty() ? IkMode::kPosition
                                  : IkMode::kPose;
  Rng rng(settings_.seed);
  representative_ = State::Zero(robot.dof());
  // Up to 10 x sampleTries solves, each with the solver's restarts.
  for (int k = 0; k < 10; ++k) {
    if (trySample(rng, representative_)) return;
  }
  throw Error("pose goal on link '" + linkChain_.linkName() +
              "': no configuration within the joint limits meets the constraints (inverse "
              "kinematics failed " +
              std::to_string(10 * settings_.sampleTries) + " times)");
}

bool PoseGoal::satisfies(ConstStateRef q) const {
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    const Eigen::Vector3d p = positionChains_[i].pose(q).translation();
    const auto& region = positions_[i].region;
    if (std::none_of(region.begin(), region.end(),
                     [&](const RegionShape& s) { return regionContains(s, p); })) {
      return false;
    }
  }
  if (orientations_.empty()) return true;
  const Eigen::Matrix3d r = linkChain_.pose(q).linear();
  return std::all_of(orientations_.begin(), orientations_.end(),
                     [&](const OrientationGoal& o) { return orientationSatisfied(o, r); });
}

double PoseGoal::doDistance(ConstStateRef x) const {
  if (satisfies(x)) return 0.0;
  double bound = 0.0;
  for (std::size_t i = 0; i < positions_.size(); ++i) {
    const Eigen::Vector3d p = positionChains_[i].pose(x).translation();
    double v = kInfinity;
    for (const RegionShape& s : positions_[i].region) v = std::min(v, regionDistance(s, p));
    const double l = positionChains_[i].positionLipschitz();
    bound = std::max(bound, l > 0 ? v / l : (v > 0 ? kInfinity : 0.0));
  }
  if (!orientations_.empty()) {
    const Eigen::Matrix3d r = linkChain_.pose(x).linear();
    for (const OrientationGoal& o : orientations_) {
      const double angle =
          Eigen::AngleAxisd(o.orientation.toRotationMatrix().transpose() * r).angle();
      const double v = std::max(0.0, angle - o.tolerance.sum() - 3 * kEpsilon);
      bound = std::max(bound, angleLipschitz_ > 0 ? v / angleLipschitz_ : (v > 0 ? kInfinity : 0));
    }
  }
  return std::max(bound, std::numeric_limits<double>::min());
}

bool PoseGoal::trySample(Rng& rng, StateRef out) const {
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  for (int t = 0; t < settings_.sampleTries; ++t) {
    if (!positions_.empty()) {
      const auto& region = positions_.front().region;
      target.translation() = innerPoint(region[rng.uniformIndex(region.size())], rng);
    }
    if (!orientations_.empty())
      target.linear() = orientations_.front().orientation.toRotationMatrix();
    for (int j = 0; j < seed_.size(); ++j) seed_[j] = rng.uniform(lower_[j], upper_[j]);
    if (ik_.solve(target, seed_, rng, out, mode_).success && satisfies(out)) return true;
  }
  return false;
}

bool PoseGoal::doSampleNear(ConstStateRef seed, Rng& rng, StateRef out) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  Eigen::Isometry3d target = Eigen::Isometry3d::Identity();
  if (!positions_.empty()) {
    const Eigen::Vector3d p = positionChains_.front().pose(seed).translation();
    const auto& region = positions_.front().region;
    double nearest = kInfinity;
    for (const RegionShape& shape : region) {
      const Eigen::Vector3d x = nearestInnerPoint(shape, p);
      if ((x - p).squaredNorm() < nearest) {
        nearest = (x - p).squaredNorm();
        target.translation() = x;
      }
    }
  }
  if (!orientations_.empty())
    target.linear() = orientations_.front().orientation.toRotationMatrix();
  return ik_.solve(target, seed, rng, out, mode_).success;
}

void PoseGoal::doSample(Rng& rng, StateRef out) const {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (!trySample(rng, out)) out = representative_;
}

const std::vector<std::string>& poseGoalModeNames() {
  static const std::vector<std::string> names = {"region", "nearest-ik"};
  return names;
}

PoseGoalMode parsePoseGoalMode(const std::string& name) {
  const auto& names = poseGoalModeNames();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it != names.end()) return static_cast<PoseGoalMode>(it - names.begin());
  const auto near = nearestName(name, names, typoDistance(name));
  throw Error("unknown pose goal mode '" + name + "'" +
              (near ? "; did you mean '" + *near + "'?" : "") + " (known: region, nearest-ik)");
}

NearestIkGoal::NearestIkGoal(const PoseGoal& goal, ConstStateRef start, int count,
                             std::uint64_t seed)
    : start_(start), draws_(count) {
  if (count < 1) throw Error("nearest_ik_solutions must be >= 1, got " + std::to_string(count));
  Rng rng(seed);
  State q(goal.dimension());
  for (int k = 0; k < count; ++k) {
    goal.sample(rng, q);
    if (goal.satisfies(q)) solutions_.push_back(q);
  }
  if (solutions_.empty()) throw Error("nearest-ik: no inverse-kinematics solution meets the goal");
  chosen_ = nearestOf([](ConstStateRef) { return true; });
}

std::size_t NearestIkGoal::nearestOf(const std::function<bool(ConstStateRef)>& isValid) const {
  std::size_t best = solutions_.size();
  double bestDistance = kInfinity;
  for (std::size_t i = 0; i < solutions_.size(); ++i) {
    const double d = (solutions_[i] - start_).norm();
    if (d < bestDistance && isValid(solutions_[i])) {
      best = i;
      bestDistance = d;
    }
  }
  return best;
}

const State& NearestIkGoal::representative() const { return solutions_[chosen_]; }

double NearestIkGoal::doDistance(ConstStateRef x) const { return (x - representative()).norm(); }

void NearestIkGoal::doPrepare(const std::function<bool(ConstStateRef)>& isValid) const {
  const std::size_t best = nearestOf(isValid);
  if (best == solutions_.size()) {
    throw Error("nearest-ik: none of the " + std::to_string(solutions_.size()) +
                " inverse-kinematics solutions (of " + std::to_string(draws_) +
                " drawn) is collision-free");
  }
  if (chosen_.load() != best) chosen_.store(best);
}

}  // namespace lesplan
