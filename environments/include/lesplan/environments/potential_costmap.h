#pragma once
/// @file potential_costmap.h
/// The potential cost-map objective of the LES paper's experiments, with exact (closed-form)
/// straight-edge costs and gradients.

#include <string>
#include <vector>

#include "lesplan/core/objective.h"
#include "lesplan/core/params.h"
#include "lesplan/core/types.h"

namespace lesplan {

/// Parameters of a PotentialCostmapObjective.
struct PotentialCostmapOptions {
  /// The centres c_i of the high-cost regions (each of the objective's dimension, finite; they may
  /// lie outside the space's bounds). An empty list gives C = 1 (path length).
  std::vector<State> centres;
  /// w > 0: the Gaussians are exp(-||x - c_i||^2 / w).
  double width = 1.0;
  /// A >= 0: the peak extra cost of one Gaussian.
  double amplitude = 9.0;
  /// True: exact edge costs and gradients. False: the generic numerical rules of Objective
  /// (Simpson integration, central differences), kept for comparison with the paper's code.
  bool closedForm = true;
  /// The numerical rule used when closedForm is false.
  IntegrationOptions integration = {};
  /// True: on a CPU with AVX2 and FMA, the closed forms evaluate four centres at a time with
  /// glibc's vector exp, erf and erfc (libmvec, at most 4 ulp each); results then differ from the
  /// scalar evaluation in the last bits. False: always scalar. Short segments (where the closed
  /// form switches to Gauss-Legendre) are scalar either way.
  bool vectorized = true;

  /// The parameters an environment exposes (closed_form, width, amplitude), with their ranges.
  [[nodiscard]] static const ParamSet<PotentialCostmapOptions>& paramSet();
};

/// The state cost of the potential cost-map experiments (paper, Section "Numerical experiments"):
///   C(x) = 1 + A * sum_i exp(-||x - c_i||^2 / w),   C_min = 1,
/// and the straight-edge cost c(u, v) = ||v - u|| * integral_0^1 C(u + s (v - u)) ds.
///
/// Closed form (closedForm = true). Let D = v - u, L = ||D||, Dh = D / L, and per centre
/// r = u - c, q = r.Dh (signed position of u along the line, measured from the point of closest
/// approach), h2 = ||r||^2 - q^2 (squared distance of c to the line), t0 = q / sqrt(w),
/// t1 = (q + L) / sqrt(w). On the segment ||p - c||^2 / w = h2 / w + t^2 with t in [t0, t1], so
///   g = L * integral_0^1 exp(-||p(s) - c||^2 / w) ds = sqrt(w) exp(-h2/w) F(t0, t1),
///   F(t0, t1) = integral_t0^t1 exp(-t^2) dt = sqrt(pi)/2 (erf t1 - erf t0),
/// and c(u, v) = L + A sum_i g_i. F is evaluated with erfc when t0, t1 lie on the same side beyond
/// +-0.5 (no cancellation of erf values near +-1). When the segment is short on the Gaussian's
/// scale (L / sqrt(w) < 0.1), where the difference of erf values would cancel, the integral is
/// taken with 4-point Gauss-Legendre in s instead (error < 1e-16 relative there). Centres whose
/// Gaussian stays below exp(-(37 + ln A)) on the whole segment are skipped (relative effect on
/// the cost and gradient < 1e-15). A zero-length edge costs 0. The endpoints are taken in
/// lexicographic order, so c(u, v) == c(v, u) exactly.
///
/// Gradient. c(u, v) = c(v, u), so grad_u c(u, v) is the kTo gradient of the reversed edge; only
/// grad_v is derived. Differentiating g = sqrt(w) exp(-h2/w) F(t0, t1) with
/// dF = exp(-t1^2) dt1 - exp(-t0^2) dt0 and exp(-h2/w - t0^2) = E0 = exp(-||u - c||^2 / w),
/// exp(-h2/w - t1^2) = E1 = exp(-||v - c||^2 / w), dL = Dh.dv, dq = r_perp.dv / L with
/// r_perp = r - q Dh, dh2 = -2 q dq:
///   grad_v g = E1 Dh + B r_perp,   B = (E1 - E0 + 2 q g / w) / L = -(2 / w) M1,
/// where M1 = L integral_0^1 s exp(-||p(s) - c||^2 / w) ds is the first moment (equivalently, by
/// Leibniz: grad_v c = Dh c / L + L integral_0^1 s grad C(p(s)) ds, using the moments
/// integral s^k exp(-a (s - s0)^2) ds, k = 0, 1, 2, in erf and exp). Hence
///   grad_v c = Dh (1 + A sum_i E1_i) + A sum_i B_i r_perp_i,
/// whose component along Dh is C(v) (lengthening the edge adds C(v) per unit length). For short
/// segments M1 is taken with the same Gauss-Legendre rule. For a zero-length edge the gradient is
/// the zero vector (the mean of the one-sided derivatives, as central differences give).
///
/// Cost: one pass over the coordinates per centre, two erf/erfc and one exp per centre (three
/// exp for the gradient); no allocation. States must have the objective's dimension (unchecked in
/// release builds); `out` must not alias the endpoints. The closed form keeps no mutable state
/// (safe to call concurrently); with closedForm = false the base class's rules use scratch
/// buffers (one objective per thread).
///
/// Reference: Joshi, Hutchinson & Tsiotras, LES, Section "Numerical experiments", eq. (1)-(3).
class PotentialCostmapObjective final : public Objective {
 public:
  using Options = PotentialCostmapOptions;

  /// Throws Error when dimension < 1, a centre has another size or is not finite, w <= 0, A < 0,
  /// or w, A are not finite.
  PotentialCostmapObjective(int dimension, Options options);

  [[nodiscard]] std::string name() const override { return "potential"; }
  [[nodiscard]] const Options& options() const { return options_; }
  [[nodiscard]] int numCentres() const { return numCentres_; }
  /// True when the closed forms take the AVX2 path (options().vectorized and the CPU has it).
  [[nodiscard]] bool vectorized() const { return useVector_; }

 protected:
  double doStateCost(ConstStateRef x) const override;
  double doEdgeCost(ConstStateRef a, ConstStateRef b) const override;
  void doEdgeCostGradient(ConstStateRef a, ConstStateRef b, EdgeEnd end,
                          StateRef out) const override;
  bool doHasAnalyticGradient() const override { return options_.closedForm; }

 private:
  /// Closed-form c(u, v) on raw contiguous coordinates.
  [[nodiscard]] double closedFormEdgeCost(const double* u, const double* v) const;
  /// Closed-form gradient of c(u, v) with respect to v, written into out (d entries).
  void closedFormGradientTo(const double* u, const double* v, double* out) const;
  /// The same two closed forms, four centres at a time (AVX2; long segments only).
  [[nodiscard]] double vectorEdgeCost(const double* u, const double* v, double l) const;
  void vectorGradientTo(const double* u, const double* v, double l, double l2, double* out) const;

  Options options_;
  std::vector<double> centres_;  ///< Row-major numCentres_ x dimension.
  /// Column-major copy for the vector path: coordinate j of centres 4k..4k+3 at
  /// [(k * dimension + j) * 4]; the last block is padded (with zeros) to four centres.
  std::vector<double> centreBlocks_;
  /// Per block, four lane masks: all bits set for a real centre, 0 for padding (its terms are
  /// masked to 0).
  std::vector<double> laneMasks_;
  int numBlocks_ = 0;
  bool useVector_ = false;
  int numCentres_ = 0;
  double width_ = 1.0;
  double amplitude_ = 9.0;
  double invWidth_ = 1.0;
  double sqrtWidth_ = 1.0;
  double invSqrtWidth_ = 1.0;
  double cutoff_ =
      40.0;  ///< Skip a centre when min over the segment of ||p - c||^2 / w exceeds it.
};

}  // namespace lesplan
