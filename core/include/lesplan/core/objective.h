#pragma once
/// @file objective.h
/// Integral-of-state-cost objectives: C(x) >= C_min > 0 and the cost of a straight edge.

#include <string>

#include "lesplan/core/types.h"

namespace lesplan {

/// Which endpoint of an edge a gradient is taken with respect to.
enum class EdgeEnd { kFrom, kTo };

/// The generic numerical rule used by objectives that have no closed form.
struct IntegrationOptions {
  /// Composite Simpson's rule on the segment, with an even number n of sub-intervals chosen so
  /// that each is at most `resolution` long in state units (n >= 2).
  double resolution = 0.01;
  /// Central-difference step per coordinate for numerical gradients (the LES paper uses 1e-5).
  double gradientStep = 1e-5;
};

/// The integral-of-state-cost (IC) objective of the LES paper, equation (ICstraightcost):
///   c(u, v) = ||v - u|| * integral_0^1 C(u + s (v - u)) ds,   C(x) >= minStateCost() > 0.
/// Contract: edge costs are symmetric and non-negative; heuristic(a, b) = C_min ||a - b|| is a
/// consistent lower bound of the cost between a and b. The defaults integrate numerically
/// (Simpson, IntegrationOptions) and differentiate by central differences; subclasses override
/// doEdgeCost / doEdgeCostGradient with exact versions where they have them.
/// Not thread-safe (numerical rules use scratch buffers): one objective per planner thread.
/// Reference: Joshi, Hutchinson & Tsiotras, "LES: Locally Exploitative Sampling", eq. (1)-(3).
class Objective {
 public:
  virtual ~Objective() = default;
  Objective(const Objective&) = delete;
  Objective& operator=(const Objective&) = delete;

  /// Dimension of the states this objective accepts.
  [[nodiscard]] int dimension() const { return dimension_; }
  /// C_min: a lower bound of the state cost over the whole space (> 0).
  [[nodiscard]] double minStateCost() const { return minStateCost_; }
  /// C(x) >= C_min.
  [[nodiscard]] double stateCost(ConstStateRef x) const { return doStateCost(x); }
  /// Cost of the straight edge from a to b.
  [[nodiscard]] double edgeCost(ConstStateRef a, ConstStateRef b) const { return doEdgeCost(a, b); }
  /// Gradient of edgeCost(a, b) with respect to the endpoint `end`, written into out (size d).
  void edgeCostGradient(ConstStateRef a, ConstStateRef b, EdgeEnd end, StateRef out) const {
    doEdgeCostGradient(a, b, end, out);
  }
  /// Consistent heuristic between two states: C_min * ||a - b||.
  [[nodiscard]] double heuristic(ConstStateRef a, ConstStateRef b) const {
    return minStateCost_ * (a - b).norm();
  }
  /// True when edgeCostGradient is exact (closed form) rather than central differences.
  [[nodiscard]] bool hasAnalyticGradient() const { return doHasAnalyticGradient(); }
  /// A short name ("path-length", "potential", ...).
  [[nodiscard]] virtual std::string name() const = 0;

  /// The generic rules, available to every objective for comparison with exact overrides.
  [[nodiscard]] double numericalEdgeCost(ConstStateRef a, ConstStateRef b) const;
  void numericalEdgeCostGradient(ConstStateRef a, ConstStateRef b, EdgeEnd end, StateRef out) const;
  [[nodiscard]] const IntegrationOptions& integration() const { return integration_; }

 protected:
  /// Throws Error unless dimension >= 1, minStateCost > 0 and the options are positive.
  Objective(int dimension, double minStateCost, IntegrationOptions integration = {});

  virtual double doStateCost(ConstStateRef x) const = 0;
  virtual double doEdgeCost(ConstStateRef a, ConstStateRef b) const {
    return numericalEdgeCost(a, b);
  }
  virtual void doEdgeCostGradient(ConstStateRef a, ConstStateRef b, EdgeEnd end,
                                  StateRef out) const {
    numericalEdgeCostGradient(a, b, end, out);
  }
  virtual bool doHasAnalyticGradient() const { return false; }

 private:
  int dimension_;
  double minStateCost_;
  IntegrationOptions integration_;
  mutable State scratchA_, scratchB_, scratchX_;
};

/// Path length: C(x) = 1, c(a, b) = ||b - a||, exact gradient.
class PathLengthObjective final : public Objective {
 public:
  explicit PathLengthObjective(int dimension) : Objective(dimension, 1.0) {}
  [[nodiscard]] std::string name() const override { return "path-length"; }

 protected:
  double doStateCost(ConstStateRef) const override { return 1.0; }
  double doEdgeCost(ConstStateRef a, ConstStateRef b) const override { return (b - a).norm(); }
  void doEdgeCostGradient(ConstStateRef a, ConstStateRef b, EdgeEnd end,
                          StateRef out) const override;
  bool doHasAnalyticGradient() const override { return true; }
};

}  // namespace lesplan
