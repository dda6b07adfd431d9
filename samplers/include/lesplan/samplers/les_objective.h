#pragma once
/// @file les_objective.h
/// The LES objective J-hat with depth k around one vertex, and its gradient.

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "lesplan/core/connectivity_graph.h"
#include "lesplan/core/objective.h"
#include "lesplan/samplers/subtree_sizes.h"

namespace lesplan {

/// Depth value meaning "the full subtree": J-hat is then the exact J_T(v) of eq. (JTv_2), up to
/// the constant k_1.
inline constexpr int kExactDepth = -1;

/// Parses a depth parameter: "1", "2", ... or "exact"; throws Error otherwise.
[[nodiscard]] int parseLesDepth(const std::string& text);
/// The inverse of parseLesDepth().
[[nodiscard]] std::string formatLesDepth(int depth);

/// Number of descendants of u within depth k of u (D_k(u): 0 for k = 0, n_u for k = 1, ...),
/// by a walk of the children lists.
[[nodiscard]] std::uint32_t descendantsWithinDepth(const ConnectivityGraph& graph, VertexId u,
                                                   int k);

/// How the gradient of the edge costs is taken.
enum class GradientMode {
  kAnalytic,  ///< Objective::edgeCostGradient (exact where hasAnalyticGradient())
  kNumeric,   ///< central differences of the edge cost (the paper's way, step 1e-5)
};

/// J-hat around a vertex v with parent v_p and a subset S of its children:
///   J(x) = A c(v_p, x) + sum_{u in S} B_u c(x, u),
///   A = 1 + |S| + sum_{u in S} D_{k-1}(u),   B_u = 1 + D_{k-1}(u),
/// (depth k = 2: the paper's eq. (JTv_hat) with d-hat = |S| + sum n_u; depth exact: eq. (JTv_2)
/// with the full subtree sizes d_u, from SubtreeSizes). Buffers are reused: assign() allocates
/// only while the largest subset seen so far grows.
/// Reference: Joshi, Hutchinson & Tsiotras, LES, eq. (JTv_2), (JTv_hat), Algorithm 2.
class LesObjective final {
 public:
  /// Sets v, its subset S and the coefficients for depth k (>= 1 or kExactDepth; exact needs
  /// `sizes`). Precondition: v has a parent.
  void assign(const ConnectivityGraph& graph, VertexId v, std::span<const VertexId> subset,
              int depth, const SubtreeSizes* sizes);

  [[nodiscard]] VertexId vertex() const { return vertex_; }
  [[nodiscard]] VertexId parent() const { return parent_; }
  [[nodiscard]] double parentCoefficient() const { return parentCoefficient_; }
  [[nodiscard]] std::span<const VertexId> children() const { return children_; }
  [[nodiscard]] std::span<const double> childCoefficients() const { return childCoefficients_; }

  /// J(x) with edge costs from the objective (|S| + 1 edge-cost calls).
  [[nodiscard]] double value(const Objective& objective, const ConnectivityGraph& graph,
                             ConstStateRef x) const;
  /// J(v) from the tree's cached edge costs (no edge-cost call; equal to value(state(v)) for
  /// symmetric objectives).
  [[nodiscard]] double valueAtVertex(const ConnectivityGraph& graph) const;
  /// grad J(x), written into out (size d).
  void gradient(const Objective& objective, const ConnectivityGraph& graph, ConstStateRef x,
                GradientMode mode, StateRef out);

 private:
  VertexId vertex_, parent_;
  double parentCoefficient_ = 1.0;
  std::vector<VertexId> children_;
  std::vector<double> childCoefficients_;
  State edgeGradient_;
};

}  // namespace lesplan
