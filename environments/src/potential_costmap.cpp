#include "lesplan/environments/potential_costmap.h"

#include <immintrin.h>

#include <algorithm>
#include <bit>
#include <cassert>
#include <cmath>
#include <cstdint>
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

// glibc's vector math (libmvec), AVX2 variants: four doubles per call. Called only from the
// target("avx2,fma") functions below, and only on a CPU that has both (declared with that target
// too: clang refuses to pass __m256d to a function compiled without AVX).
extern "C" {
// NOLINTBEGIN(readability-identifier-naming): glibc's ABI names
__attribute__((target("avx2,fma"))) __m256d _ZGVdN4v_exp(__m256d x);
__attribute__((target("avx2,fma"))) __m256d _ZGVdN4v_erf(__m256d x);
__attribute__((target("avx2,fma"))) __m256d _ZGVdN4v_erfc(__m256d x);
// NOLINTEND(readability-identifier-naming)
}

bool cpuHasAvx2Fma() {
  static const bool has = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return has;
}

std::string centreLabel(std::size_t i) { return "potential cost-map: centre " + std::to_string(i); }

}  // namespace

const ParamSet<PotentialCostmapOptions>& PotentialCostmapOptions::paramSet() {
  static const ParamSet<PotentialCostmapOptions> set =
      ParamSet<PotentialCostmapOptions>("potential cost-map")
          .add("closed_form", &PotentialCostmapOptions::closedForm,
               "exact edge costs and gradients (false: numerical Simpson / central differences)")
          .add("width", &PotentialCostmapOptions::width, ParamRange::greaterThan(0.0),
               "Gaussian width w")
          .add("amplitude", &PotentialCostmapOptions::amplitude, ParamRange::atLeast(0.0),
               "Gaussian amplitude A");
  return set;
}

PotentialCostmapObjective::PotentialCostmapObjective(int dimension, Options options)
    : Objective(dimension, 1.0, options.integration), options_(std::move(options)) {
  PotentialCostmapOptions::paramSet().validate(options_);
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
  useVector_ = options_.vectorized && numCentres_ > 0 && cpuHasAvx2Fma();
  if (useVector_) {
    numBlocks_ = (numCentres_ + 3) / 4;
    centreBlocks_.assign(static_cast<std::size_t>(numBlocks_) * dimension * 4, 0.0);
    laneMasks_.assign(static_cast<std::size_t>(numBlocks_) * 4, 0.0);
    for (int i = 0; i < numCentres_; ++i) {
      laneMasks_[static_cast<std::size_t>(i)] = std::bit_cast<double>(~std::uint64_t{0});
      for (int j = 0; j < dimension; ++j) {
        centreBlocks_[static_cast<std::size_t>(((i / 4) * dimension + j) * 4 + i % 4)] =
            centres_[static_cast<std::size_t>(i * dimension + j)];
      }
    }
  }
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
  if (useVector_ && !shortSegment) return vectorEdgeCost(u, v, l);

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
  if (useVector_ && !shortSegment) {
    vectorGradientTo(u, v, l, l2, out);
    return;
  }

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

namespace {

/// Per-centre geometry of a block of four centres (see closedFormEdgeCost): rr = ||u - c||^2,
/// rd = (u - c).(v - u), and the block's Gaussian integrals
/// F = integral_t0^t1 exp(-t^2) dt with erfc or erf differences chosen lane by lane as in
/// gaussIntegral (no cancellation of values near +-1).
struct BlockTerms {
  __m256d rr, rd, q, h2w, f;
  __m256d lanes;  ///< all bits set for a real centre, 0 for a padding lane
  bool near;      ///< false: every centre of the block is beyond the cutoff (f not computed)
};

/// What every block of one segment shares, broadcast to the four lanes.
struct SegmentLanes {
  __m256d invL, invWidth, invSqrtWidth, delta, cutoff;
};

/// Whether any centre of the block is within the cutoff of the segment (see closedFormEdgeCost):
/// a block with none contributes less than exp(-cutoff) per centre and is skipped, as the
/// scalar path skips such centres one by one.
__attribute__((target("avx2,fma"))) inline bool blockIsNear(__m256d h2w, __m256d t0, __m256d t1,
                                                            __m256d cutoff, __m256d lanes) {
  const __m256d zero = _mm256_setzero_pd();
  // tMin = t0 where t0 > 0, t1 where t1 < 0, else 0 (the segment's closest point on the line).
  const __m256d tMin =
      _mm256_blendv_pd(_mm256_blendv_pd(zero, t1, _mm256_cmp_pd(t1, zero, _CMP_LT_OQ)), t0,
                       _mm256_cmp_pd(t0, zero, _CMP_GT_OQ));
  const __m256d reach = _mm256_add_pd(h2w, _mm256_mul_pd(tMin, tMin));
  return _mm256_movemask_pd(_mm256_and_pd(_mm256_cmp_pd(reach, cutoff, _CMP_LE_OQ), lanes)) != 0;
}

__attribute__((target("avx2,fma"))) inline BlockTerms blockTerms(const double* u, const double* v,
                                                                 const double* block, int d,
                                                                 const SegmentLanes& seg,
                                                                 __m256d lanes) {
  __m256d rr = _mm256_setzero_pd();
  __m256d rd = _mm256_setzero_pd();
  for (int j = 0; j < d; ++j) {
    const __m256d r = _mm256_sub_pd(_mm256_set1_pd(u[j]), _mm256_loadu_pd(block + 4 * j));
    rr = _mm256_add_pd(rr, _mm256_mul_pd(r, r));
    rd = _mm256_add_pd(rd, _mm256_mul_pd(r, _mm256_set1_pd(v[j] - u[j])));
  }
  BlockTerms t;
  t.rr = rr;
  t.rd = rd;
  t.lanes = lanes;
  t.q = _mm256_mul_pd(rd, seg.invL);
  t.h2w = _mm256_mul_pd(
      _mm256_max_pd(_mm256_sub_pd(rr, _mm256_mul_pd(t.q, t.q)), _mm256_setzero_pd()), seg.invWidth);
  const __m256d t0 = _mm256_mul_pd(t.q, seg.invSqrtWidth);
  const __m256d t1 = _mm256_add_pd(t0, seg.delta);
  t.near = blockIsNear(t.h2w, t0, t1, seg.cutoff, lanes);
  if (!t.near) return t;
  const __m256d upper = _mm256_cmp_pd(t0, _mm256_set1_pd(0.5), _CMP_GE_OQ);
  const __m256d lower = _mm256_cmp_pd(t1, _mm256_set1_pd(-0.5), _CMP_LE_OQ);
  const __m256d tails = _mm256_or_pd(upper, lower);
  const __m256d zero = _mm256_setzero_pd();
  // Padding lanes count as tails, so that they never force the erf branch by themselves.
  const int tailMask = _mm256_movemask_pd(_mm256_and_pd(tails, lanes));
  const int realMask = _mm256_movemask_pd(lanes);
  __m256d f = zero;
  if (tailMask != 0) {
    // Upper tail: erfc(t0) - erfc(t1); lower tail: erfc(-t1) - erfc(-t0).
    const __m256d x0 = _mm256_blendv_pd(t0, _mm256_sub_pd(zero, t1), lower);
    const __m256d x1 = _mm256_blendv_pd(t1, _mm256_sub_pd(zero, t0), lower);
    f = _mm256_sub_pd(_ZGVdN4v_erfc(x0), _ZGVdN4v_erfc(x1));
  }
  if (tailMask != realMask) {
    const __m256d middle = _mm256_sub_pd(_ZGVdN4v_erf(t1), _ZGVdN4v_erf(t0));
    f = _mm256_blendv_pd(middle, f, tails);
  }
  t.f = _mm256_and_pd(_mm256_mul_pd(f, _mm256_set1_pd(kHalfSqrtPi)), lanes);
  return t;
}

__attribute__((target("avx2,fma"))) inline double horizontalSum(__m256d x) {
  const __m128d pair = _mm_add_pd(_mm256_castpd256_pd128(x), _mm256_extractf128_pd(x, 1));
  return _mm_cvtsd_f64(_mm_add_sd(pair, _mm_unpackhi_pd(pair, pair)));
}

}  // namespace

__attribute__((target("avx2,fma"))) double PotentialCostmapObjective::vectorEdgeCost(
    const double* u, const double* v, double l) const {
  const int d = dimension();
  const SegmentLanes seg{_mm256_set1_pd(1.0 / l), _mm256_set1_pd(invWidth_),
                         _mm256_set1_pd(invSqrtWidth_), _mm256_set1_pd(l * invSqrtWidth_),
                         _mm256_set1_pd(cutoff_)};
  const __m256d zero = _mm256_setzero_pd();
  __m256d sum = zero;
  for (int k = 0; k < numBlocks_; ++k) {
    const BlockTerms t =
        blockTerms(u, v, centreBlocks_.data() + static_cast<std::ptrdiff_t>(k) * d * 4, d, seg,
                   _mm256_loadu_pd(laneMasks_.data() + 4 * k));
    if (!t.near) continue;
    sum = _mm256_add_pd(sum, _mm256_mul_pd(_ZGVdN4v_exp(_mm256_sub_pd(zero, t.h2w)), t.f));
  }
  return l + amplitude_ * sqrtWidth_ * horizontalSum(sum);
}

__attribute__((target("avx2,fma"))) void PotentialCostmapObjective::vectorGradientTo(
    const double* u, const double* v, double l, double l2, double* out) const {
  const int d = dimension();
  const double invL = 1.0 / l;
  const SegmentLanes seg{_mm256_set1_pd(invL), _mm256_set1_pd(invWidth_),
                         _mm256_set1_pd(invSqrtWidth_), _mm256_set1_pd(l * invSqrtWidth_),
                         _mm256_set1_pd(cutoff_)};
  const __m256d zero = _mm256_setzero_pd();
  const __m256d two = _mm256_set1_pd(2.0);
  __m256d sumE1 = zero;
  __m256d sumBq = zero;
  for (int j = 0; j < d; ++j) out[j] = 0.0;
  for (int k = 0; k < numBlocks_; ++k) {
    const double* block = centreBlocks_.data() + static_cast<std::ptrdiff_t>(k) * d * 4;
    const BlockTerms t =
        blockTerms(u, v, block, d, seg, _mm256_loadu_pd(laneMasks_.data() + 4 * k));
    if (!t.near) continue;
    // e1 = exp(-||v - c||^2 / w), e0 = exp(-||u - c||^2 / w), g = sqrt(w) exp(-h2w) F; padding
    // lanes are masked to 0 (F already is).
    const __m256d vc2 =
        _mm256_add_pd(_mm256_add_pd(t.rr, _mm256_mul_pd(two, t.rd)), _mm256_set1_pd(l2));
    const __m256d e1 =
        _mm256_and_pd(_ZGVdN4v_exp(_mm256_sub_pd(zero, _mm256_mul_pd(vc2, seg.invWidth))), t.lanes);
    const __m256d e0 = _mm256_and_pd(
        _ZGVdN4v_exp(_mm256_sub_pd(zero, _mm256_mul_pd(t.rr, seg.invWidth))), t.lanes);
    const __m256d g = _mm256_mul_pd(
        _mm256_mul_pd(_mm256_set1_pd(sqrtWidth_), _ZGVdN4v_exp(_mm256_sub_pd(zero, t.h2w))), t.f);
    const __m256d b = _mm256_mul_pd(
        _mm256_add_pd(_mm256_sub_pd(e1, e0),
                      _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(two, t.q), g), seg.invWidth)),
        seg.invL);
    sumE1 = _mm256_add_pd(sumE1, e1);
    sumBq = _mm256_add_pd(sumBq, _mm256_mul_pd(b, t.q));
    for (int j = 0; j < d; ++j) {
      const __m256d r = _mm256_sub_pd(_mm256_set1_pd(u[j]), _mm256_loadu_pd(block + 4 * j));
      out[j] += horizontalSum(_mm256_mul_pd(b, r));
    }
  }
  const double along = (1.0 + amplitude_ * (horizontalSum(sumE1) - horizontalSum(sumBq))) * invL;
  for (int j = 0; j < d; ++j) out[j] = amplitude_ * out[j] + (v[j] - u[j]) * along;
}

}  // namespace lesplan
