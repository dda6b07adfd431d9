#include "lesplan/samplers/informed_sampler.h"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>
#include <limits>
#include <numbers>

namespace lesplan {

const ParamSet<InformedOptions>& InformedOptions::paramSet() {
  static const ParamSet<InformedOptions> set =
      ParamSet<InformedOptions>("sampler 'informed'")
          .add("max_attempts", &InformedOptions::maxAttempts,
               ParamRange::closed(1, std::numeric_limits<int>::max()),
               "rejections at the bounds before one sample falls back to a uniform sample of the "
               "bounds (counted as a fallback)")
          .add("uninformed", &InformedOptions::uninformed,
               {{"uniform", UninformedSequence::kUniform}, {"halton", UninformedSequence::kHalton}},
               "samples before the first solution: uniform random, or a Halton sequence (bases "
               "3, 5, 7, ..., shifted by offsets drawn from the planner's generator)")
          .add("region_focus", &InformedOptions::regionFocus,
               {{"auto", RegionFocus::kAuto},
                {"distance", RegionFocus::kDistance},
                {"goal-vertices", RegionFocus::kGoalVertices}},
               "the informed set of a goal region: by the distance to the region (admissible, "
               "box rejection), by the union of the hyperspheroids of the start and each goal "
               "vertex (sampled directly), or auto: goal-vertices where the goal's distance is "
               "only a bound (pose goals), else distance");
  return set;
}

InformedSampler::InformedSampler(InformedOptions options)
    : options_(InformedOptions::paramSet().validated(options)) {}

void InformedSampler::doSetup(const PlannerView& view) {
  const int d = view.space.dimension();
  if (options_.uninformed == UninformedSequence::kHalton) {
    halton_ = std::make_unique<HaltonSequence>(d, true);
  }
  focusStart_ = view.startState;
  goalFoci_.clear(), householder_.clear(), focusDistance_.clear(), weight_.clear();
  weightTransverse_ = -1.0;
  focusGoal_ = view.goal.representative();
  pointGoal_ = view.goal.isPointGoal();
  centre_ = 0.5 * (focusStart_ + focusGoal_);
  radii_.resize(d);
  ball_.resize(d);
  minTransverse_ = (focusGoal_ - focusStart_).norm();
  const double dd = static_cast<double>(d);
  unitBallVolume_ = std::pow(std::numbers::pi, dd / 2.0) / std::tgamma(dd / 2.0 + 1.0);
  rotation_ = Eigen::MatrixXd::Identity(d, d);
  if (minTransverse_ > 0.0) {
    // C = U diag(1, ..., 1, det(U) det(V)) V^T from the SVD of a1 e1^T (Gammell et al., eq. 11).
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(d, d);
    m.col(0) = (focusGoal_ - focusStart_) / minTransverse_;
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
    Eigen::VectorXd diag = Eigen::VectorXd::Ones(d);
    diag[d - 1] = svd.matrixU().determinant() * svd.matrixV().determinant();
    rotation_ = svd.matrixU() * diag.asDiagonal() * svd.matrixV().transpose();
  }
}

bool InformedSampler::inInformedSet(const PlannerView& view, ConstStateRef x, double cost) const {
  const double bound = cost / view.objective.minStateCost();
  return (x - focusStart_).norm() + view.goal.distance(x) < bound;
}

bool InformedSampler::sampleHyperspheroid(const PlannerView& view, double transverse, Rng& rng,
                                          StateRef out) {
  const double conjugate =
      std::sqrt(std::max(0.0, transverse * transverse - minTransverse_ * minTransverse_));
  radii_.setConstant(conjugate / 2.0);
  radii_[0] = transverse / 2.0;
  for (int attempt = 0; attempt < options_.maxAttempts; ++attempt) {
    rng.unitBall(ball_);
    ball_.array() *= radii_.array();
    out.noalias() = rotation_ * ball_;
    out += centre_;
    if (view.space.contains(out)) return true;
    ++rejections_;
  }
  return false;
}

bool InformedSampler::sampleBoxRejection(const PlannerView& view, double cost, Rng& rng,
                                         StateRef out) {
  for (int attempt = 0; attempt < options_.maxAttempts; ++attempt) {
    view.space.sampleUniform(rng, out);
    if (inInformedSet(view, out, cost)) return true;
    ++rejections_;
  }
  return false;
}

bool InformedSampler::focusOnGoalVertices(const PlannerView& view) const {
  switch (options_.regionFocus) {
    case RegionFocus::kDistance:
      return false;
    case RegionFocus::kGoalVertices:
      return true;
    case RegionFocus::kAuto:
      break;
  }
  return !view.goal.distanceIsExact();
}

void InformedSampler::updateGoalFoci(const PlannerView& view) {
  if (view.goalVertices.size() < goalFoci_.size()) {
    goalFoci_.clear(), householder_.clear(), focusDistance_.clear();
    weightTransverse_ = -1.0;
  }
  for (std::size_t i = goalFoci_.size(); i < view.goalVertices.size(); ++i) {
    const State g = view.graph.state(view.goalVertices[i]);
    const double distance = (g - focusStart_).norm();
    // v = a - e1 for the unit direction a: the reflection I - 2 v v^T / (v^T v) maps e1 to a.
    State v = State::Zero(g.size());
    if (distance > 0.0) {
      v = (g - focusStart_) / distance;
      v[0] -= 1.0;
    }
    goalFoci_.push_back(g);
    householder_.push_back(std::move(v));
    focusDistance_.push_back(distance);
  }
  weight_.resize(goalFoci_.size());
}

bool InformedSampler::sampleGoalVertexUnion(const PlannerView& view, double transverse, Rng& rng,
                                            StateRef out) {
  const std::size_t known = goalFoci_.size();
  updateGoalFoci(view);
  if (goalFoci_.size() != known || transverse != weightTransverse_) {
    // The hyperspheroids' volumes, up to a common factor: only a new goal vertex or a new best
    // cost changes them.
    const auto d = static_cast<double>(view.space.dimension());
    weightTotal_ = 0.0;
    for (std::size_t i = 0; i < goalFoci_.size(); ++i) {
      const double c2 = transverse * transverse - focusDistance_[i] * focusDistance_[i];
      weight_[i] = c2 > 0.0 ? transverse * std::pow(std::sqrt(c2), d - 1.0) : 0.0;
      weightTotal_ += weight_[i];
    }
    weightTransverse_ = transverse;
  }
  const double total = weightTotal_;
  if (!(total > 0.0)) return false;
  for (int attempt = 0; attempt < options_.maxAttempts; ++attempt) {
    double u = rng.uniform01() * total;
    std::size_t i = 0;
    while (i + 1 < weight_.size() && (weight_[i] == 0.0 || u >= weight_[i])) u -= weight_[i++];
    const double conjugate =
        std::sqrt(std::max(0.0, transverse * transverse - focusDistance_[i] * focusDistance_[i]));
    rng.unitBall(ball_);
    ball_[0] *= transverse / 2.0;
    ball_.tail(ball_.size() - 1) *= conjugate / 2.0;
    const State& v = householder_[i];
    const double vv = v.squaredNorm();
    out = ball_;
    if (vv > 1e-24) out -= (2.0 * v.dot(ball_) / vv) * v;
    out += 0.5 * (focusStart_ + goalFoci_[i]);
    if (!view.space.contains(out)) {
      ++rejections_;
      continue;
    }
    // Uniform on the union: a point in k hyperspheroids was proposed k times as often.
    const double toStart = (out - focusStart_).norm();
    int k = 0;
    for (std::size_t j = 0; j < goalFoci_.size(); ++j) {
      if (weight_[j] > 0.0 && toStart + (out - goalFoci_[j]).norm() < transverse) ++k;
    }
    if (k == 0 || (k > 1 && rng.uniform01() * k >= 1.0)) {
      ++rejections_;
      continue;
    }
    return true;
  }
  return false;
}

void InformedSampler::sampleInformed(const PlannerView& view, double cost, Rng& rng, StateRef out) {
  if (!(cost < kInfinity)) {
    if (halton_) {
      halton_->next(view.space, rng, out);
    } else {
      view.space.sampleUniform(rng, out);
    }
    return;
  }
  bool ok = false;
  const double transverse = std::max(cost / view.objective.minStateCost(), minTransverse_);
  if (pointGoal_) {
    // Volume of the hyperspheroid vs the box: sample whichever is smaller, reject by the other.
    const double conjugate =
        std::sqrt(std::max(0.0, transverse * transverse - minTransverse_ * minTransverse_));
    const int d = view.space.dimension();
    const double volume = unitBallVolume_ * (transverse / 2.0) *
                          std::pow(conjugate / 2.0, static_cast<double>(d - 1));
    ok = volume < view.space.measure() ? sampleHyperspheroid(view, transverse, rng, out)
                                       : sampleBoxRejection(view, cost, rng, out);
  } else if (focusOnGoalVertices(view) && !view.goalVertices.empty()) {
    ok = sampleGoalVertexUnion(view, cost / view.objective.minStateCost(), rng, out);
  } else {
    ok = sampleBoxRejection(view, cost, rng, out);
  }
  if (!ok) {
    ++fallbacks_;
    view.space.sampleUniform(rng, out);
  }
}

void InformedSampler::doSample(const PlannerView& view, Rng& rng, StateRef out) {
  sampleInformed(view, view.bestCost, rng, out);
}

void InformedSampler::doCounters(CounterList& out) const {
  out.emplace_back("informed_rejections", rejections_);
  out.emplace_back("informed_fallbacks", fallbacks_);
}

}  // namespace lesplan
