#include "lesplan/environments/potential_costmap.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>
#include <utility>

namespace lesplan {

namespace {

constexpr double kHalfSqrtPi = 0.88622692545275801365;  // sqrt(pi) / 2

/// Below this L / sqrt(w) the edge integral is taken by Gauss-Legendre instead of erf
/// differences (which cancel for short segments). 4-point Gauss-Legendre of exp(-t^2) over a
/// t-interval of width delta centred at m has relative error about 5.6e-10 (m delta)^8, weighted
/// by the term's size exp(-m^2): below 3e-17 for delta < 0.1.
constexpr double kShortSegment = 0.1;

/// 4-point Gauss-Legendre nodes and weights on [0, 1] (the weights sum to 1).
constexpr double kNodes[4] = {0.06943184420297371239, 0.33000947820757186760,
                              0.66999052179242813240, 0.93056815579702628761};
constexpr double kWeights[4] = {0.17392742256872692869, 0.32607257743127307131,
                                0.32607257743127307131, 0.17392742256872692869};

/// F(t0, t1) = integral_t0^t1 exp(-t^2) dt for t0 <= t1, choosing erf or erfc so that the two
/// subtracted values are the smaller of the pair (no cancellation of values near +-1).
inline double gaussIntegral(double t0, double t1) {
  if (t0 >= 0.5) return kHalfSqrtPi * (std::erfc(t0) - std::erfc(t1));
  if (t1 <= -0.5) return kHalfSqrtPi * (std::erfc(-t1) - std::erfc(-t0));
  return kHalfSqrtPi * (std::erf(t1) - std::erf(t0));
}

std::string centreLabel(std::size_t i) { return "potential cost-map: centre " + std::to_string(i); }

}  // namespace

PotentialCostmapObjective::PotentialCostmapObjective(int dimension, Options options)
    : Objective(dimension, 1.0, options.integration), options_(std::move(options)) {
  if (!std::isfinite(options_.width) || options_.width <= 0.0) {
    throw Error("potential cost-map: width must be finite and > 0, got " +
                std::to_string(options_.width));
  }
  if (!std::isfinite(options_.amplitude) || options_.amplitude < 0.0) {
    throw Error("potential cost-map: amplitude must be finite and >= 0, got " +
                std::to_string(options_.amplitude));
  }
  centres_.reserve(options_.centres.size() * static_cast<std::size_t>(dimension));
  for (std::size_t i = 0; i < options_.centres.size(); ++i) {
    const State& c = options_.centres[i];
    if (c.size() != dimension) {
      throw Error(centreLabel(i) + " has " + std::to_string(c.size()) + " coordinates, expected " +
                  std::to_string(dimension));
    }
    if (!c.allFinite()) throw Error(centreLabel(i) + " is not finite");
    for (Eigen::Index j = 0; j < c.size(); ++j) centres_.push_back(c[j]);
  }
  numCentres_ = static_cast<int>(options_.centres.size());
  width_ = options_.width;
  amplitude_ = options_.amplitude;
  invWidth_ = 1.0 / width_;
  sqrtWidth_ = std::sqrt(width_);
  invSqrtWidth_ = 1.0 / sqrtWidth_;
  // A * exp(-cutoff) <= exp(-37) ~ 8.5e-17: a skipped term changes the cost by less than that
  // times L (the cost is >= L) and the gradient by less than ~1e-15 (the gradient is >= 1).
  cutoff_ = 37.0 + std::log(std::max(amplitude_, 1.0));
}

double PotentialCostmapObjective::doStateCost(ConstStateRef x) const {
  const int d = dimension();
  const double* px = x.data();
  double sum = 0.0;
  for (int i = 0; i < numCentres_; ++i) {
    const double* c = centres_.data() + static_cast<std::ptrdiff_t>(i) * d;
    double rr = 0.0;
    for (int j = 0; j < d; ++j) {
      const double r = px[j] - c[j];
      rr += r * r;
    }
    sum += std::exp(-rr * invWidth_);
  }
  return 1.0 + amplitude_ * sum;
}

double PotentialCostmapObjective::doEdgeCost(ConstStateRef a, ConstStateRef b) const {
  if (!options_.closedForm) return numericalEdgeCost(a, b);
  assert(a.size() == dimension() && b.size() == dimension());
  // Evaluate in a canonical (lexicographic) order so that c(a, b) == c(b, a) bit for bit.
  const double* pa = a.data();
  const double* pb = b.data();
  for (int j = 0; j < dimension(); ++j) {
    if (pa[j] != pb[j]) {
      if (pa[j] > pb[j]) std::swap(pa, pb);
      break;
    }
  }
  return closedFormEdgeCost(pa, pb);
}

void PotentialCostmapObjective::doEdgeCostGradient(ConstStateRef a, ConstStateRef b, EdgeEnd end,
                                                   StateRef out) const {
  if (!options_.closedForm) {
    numericalEdgeCostGradient(a, b, end, out);
    return;
  }
  assert(a.size() == dimension() && b.size() == dimension() && out.size() == dimension());
  // c(u, v) = c(v, u): the gradient at the start is the end gradient of the reversed edge.
  if (end == EdgeEnd::kTo) {
    closedFormGradientTo(a.data(), b.data(), out.data());
  } else {
    closedFormGradientTo(b.data(), a.data(), out.data());
  }
}

double PotentialCostmapObjective::closedFormEdgeCost(const double* u, const double* v) const {
  const int d = dimension();
  double l2 = 0.0;
  for (int j = 0; j < d; ++j) {
    const double dj = v[j] - u[j];
    l2 += dj * dj;
  }
  if (l2 == 0.0) return 0.0;
  const double l = std::sqrt(l2);
  const double invL = 1.0 / l;
  const double delta = l * invSqrtWidth_;
  const bool shortSegment = delta < kShortSegment;

  double sum = 0.0;
  for (int i = 0; i < numCentres_; ++i) {
    const double* c = centres_.data() + static_cast<std::ptrdiff_t>(i) * d;
    double rr = 0.0;  // ||u - c||^2
    double rd = 0.0;  // (u - c).(v - u)
    for (int j = 0; j < d; ++j) {
      const double r = u[j] - c[j];
      rr += r * r;
      rd += r * (v[j] - u[j]);
    }
    const double q = rd * invL;
    const double h2w = std::max(rr - q * q, 0.0) * invWidth_;
    const double t0 = q * invSqrtWidth_;
    const double t1 = t0 + delta;
    const double tMin2 = t0 > 0.0 ? t0 * t0 : (t1 < 0.0 ? t1 * t1 : 0.0);
    if (h2w + tMin2 > cutoff_) continue;
    if (shortSegment) {
      double m0 = 0.0;
      for (int k = 0; k < 4; ++k) {
        const double s = kNodes[k];
        m0 += kWeights[k] * std::exp(-(rr + s * (2.0 * rd + s * l2)) * invWidth_);
      }
      sum += l * m0;
    } else {
      sum += sqrtWidth_ * std::exp(-h2w) * gaussIntegral(t0, t1);
    }
  }
  return l + amplitude_ * sum;
}

void PotentialCostmapObjective::closedFormGradientTo(const double* u, const double* v,
                                                     double* out) const {
  const int d = dimension();
  double l2 = 0.0;
  for (int j = 0; j < d; ++j) {
    const double dj = v[j] - u[j];
    l2 += dj * dj;
    out[j] = 0.0;
  }
  if (l2 == 0.0) return;
  const double l = std::sqrt(l2);
  const double invL = 1.0 / l;
  const double delta = l * invSqrtWidth_;
  const bool shortSegment = delta < kShortSegment;

  // grad_v c = Dh (1 + A sum E1) + A sum B (r - q Dh), r = u - c
  //          = Dh (1 + A (sum E1 - sum B q)) + A sum B r;  out accumulates sum B r.
  double sumE1 = 0.0;
  double sumBq = 0.0;
  for (int i = 0; i < numCentres_; ++i) {
    const double* c = centres_.data() + static_cast<std::ptrdiff_t>(i) * d;
    double rr = 0.0;
    double rd = 0.0;
    for (int j = 0; j < d; ++j) {
      const double r = u[j] - c[j];
      rr += r * r;
      rd += r * (v[j] - u[j]);
    }
    const double q = rd * invL;
    const double h2w = std::max(rr - q * q, 0.0) * invWidth_;
    const double t0 = q * invSqrtWidth_;
    const double t1 = t0 + delta;
    const double tMin2 = t0 > 0.0 ? t0 * t0 : (t1 < 0.0 ? t1 * t1 : 0.0);
    if (h2w + tMin2 > cutoff_) continue;
    const double e1 = std::exp(-(rr + 2.0 * rd + l2) * invWidth_);  // exp(-||v - c||^2 / w)
    double b;
    if (shortSegment) {
      double m1 = 0.0;  // integral_0^1 s exp(-||p(s) - c||^2 / w) ds
      for (int k = 0; k < 4; ++k) {
        const double s = kNodes[k];
        m1 += kWeights[k] * s * std::exp(-(rr + s * (2.0 * rd + s * l2)) * invWidth_);
      }
      b = -2.0 * invWidth_ * l * m1;
    } else {
      const double g = sqrtWidth_ * std::exp(-h2w) * gaussIntegral(t0, t1);
      const double e0 = std::exp(-rr * invWidth_);
      b = (e1 - e0 + 2.0 * q * g * invWidth_) * invL;
    }
    sumE1 += e1;
    sumBq += b * q;
    for (int j = 0; j < d; ++j) out[j] += b * (u[j] - c[j]);
  }
  const double along = (1.0 + amplitude_ * (sumE1 - sumBq)) * invL;
  for (int j = 0; j < d; ++j) out[j] = amplitude_ * out[j] + (v[j] - u[j]) * along;
}

}  // namespace lesplan
