#pragma once
/// @file relevant_vertex_set.h
/// The relevant vertices V_rel with the chooseVertex heap, and the maximum step gamma_rel inside
/// the relevant region: the pieces shared by the Relevant Region and LES samplers.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lesplan/core/indexed_heap.h"
#include "lesplan/core/planner_view.h"
#include "lesplan/core/rng.h"
#include "lesplan/core/sampler.h"
#include "lesplan/samplers/local_sampling_options.h"

namespace lesplan {

/// Which guard of maxRelevantStep() replaced the closed form by the fallback step.
enum class RelevantStepGuard { kNone, kNegativeDiscriminant, kZeroDenominator, kNegativeStep };

/// The scalars of the gamma_rel equation c * gamma + ||v + gamma e - x_goal|| = G.
struct RelevantStepInput {
  double stateCost;     ///< c = C(v) / C_min
  double budget;        ///< G = (c_best - g(v)) / C_min
  double goalDistance;  ///< hv = ||v - x_goal||
  double projection;    ///< p = (v - x_goal) . e
};

struct RelevantStep {
  double gamma;
  RelevantStepGuard guard;
};

/// gamma_rel: the largest step along the unit direction e from v that stays in the relevant
/// region {x : C(v) ||x - v|| + g(v) + h(x) < c_best}, i.e. the positive root of
/// c gamma + ||v + gamma e - x_goal|| = G (exact when the state cost is constant along the step,
/// as for path length). With a = c^2 - 1, b = G c + p, k = G^2 - hv^2:
///   published, flat (|c - 1| < 0.1): gamma = k / (2 (p + G));
///   published, otherwise:            gamma = (b - sqrt(b^2 - a k)) / a;
///   stable (any c):                  gamma = k / (b + sqrt(b^2 - a k)).
/// Guards (absent from the published code): a negative discriminant, a zero denominator, or a
/// step that is not positive and finite give {fallback, guard}.
/// Reference: Joshi & Tsiotras, "Relevant Region Exploration", IROS 2020 (arXiv 1910.05361).
[[nodiscard]] RelevantStep maxRelevantStep(const RelevantStepInput& in, double fallback,
                                           RelevantStepForm form = RelevantStepForm::kPublished);

/// The relevant vertices V_rel = {v : g(v) + h(v) < c_best} in a binary min-heap keyed by
///   q_v = 10 n_expanded(v) + 5 |neighbours(v)| + 100 (g(v) + h(v)) / c_best
/// (the published Relevant Region code), kept in step with the planner through the ChangeLog:
/// - the heap is built by one pass over the vertices at the first solution (once);
/// - then each iteration re-evaluates only the vertices the log names: added vertices and their
///   neighbours (their degree changed), both ends of every parent change, every vertex whose g
///   changed, new goal vertices; each is inserted, re-keyed or removed in O(log n);
/// - on an improvement of c_best nothing is scanned: vertices that became irrelevant
///   (g + h >= c_best) are removed lazily when they reach one of the first heapSlots slots
///   (chooseVertex checks those slots before choosing). Keys carry the c_best of their last
///   re-key; a vertex whose g later drops is re-inserted by its costChanged event.
/// Amortised cost per sample: O(heapSlots + log n), no allocation in steady state.
class RelevantVertexSet final {
 public:
  /// chooseVertex picks uniformly among the first min(heap_slots, |heap|) slots; gamma_rel uses
  /// gamma_rel_form. With skipStartGoalLeaves (LES), the start, goal vertices and leaves are not
  /// eligible (dropped from the heap). Throws Error when an option is out of its declared range.
  explicit RelevantVertexSet(const LocalSamplingOptions& options = {},
                             bool skipStartGoalLeaves = false);

  void setup(const PlannerView& view);
  void update(const PlannerView& view, const ChangeLog& changes);

  /// chooseVertex: a vertex uniform among the first min(heapSlots, |heap|) slots after lazy
  /// removal of the ineligible ones; increments its n_expanded and re-keys it. kNoVertex when no
  /// vertex is eligible. Precondition: view.hasSolution().
  [[nodiscard]] VertexId chooseVertex(const PlannerView& view, Rng& rng);

  /// gamma_rel of vertex v along the unit direction e (fallback eta), counting guard hits.
  [[nodiscard]] RelevantStep maxStep(const PlannerView& view, VertexId v, ConstStateRef e);

  /// g(v) + h(v) < c_best (and g finite).
  [[nodiscard]] bool isRelevant(const PlannerView& view, VertexId v) const;
  /// Relevant and, with skipStartGoalLeaves, neither start nor goal nor leaf.
  [[nodiscard]] bool isEligible(const PlannerView& view, VertexId v) const;
  [[nodiscard]] bool inHeap(VertexId v) const { return heap_.contains(v); }
  [[nodiscard]] std::size_t heapSize() const { return heap_.size(); }
  [[nodiscard]] double heuristic(VertexId v) const { return h_[v.value()]; }
  [[nodiscard]] std::uint32_t expansions(VertexId v) const { return expanded_[v.value()]; }
  /// v's key q_v in the heap, as of its last re-key. Precondition: inHeap(v).
  [[nodiscard]] double heapKey(VertexId v) const { return heap_.key(v); }

  /// Appends counters named prefix + "...".
  void counters(const std::string& prefix, CounterList& out) const;

 private:
  void growTo(const PlannerView& view, std::size_t n);
  void markGoals(const PlannerView& view);
  [[nodiscard]] double key(const PlannerView& view, VertexId v) const;
  void refresh(const PlannerView& view, VertexId v);
  void touch(VertexId v);
  void rebuild(const PlannerView& view);
  bool pruneFirstSlots(const PlannerView& view);

  LocalSamplingOptions options_;
  bool skipStartGoalLeaves_;
  IndexedMinHeap<double> heap_;
  std::vector<double> h_;          ///< h(v), cached when v is added
  std::vector<double> stateCost_;  ///< C(v) / C_min, cached when v is added
  std::vector<std::uint32_t> expanded_;
  std::vector<std::uint8_t> isGoal_;
  std::vector<std::uint32_t> stamp_;  ///< de-duplication of touched vertices per update
  std::vector<VertexId> touched_;
  std::uint32_t epoch_ = 0;
  std::size_t goalsSeen_ = 0;
  bool built_ = false;
  std::int64_t lazyRemovals_ = 0;
  std::int64_t guardNegativeDiscriminant_ = 0;
  std::int64_t guardZeroDenominator_ = 0;
  std::int64_t guardNegativeStep_ = 0;
};

}  // namespace lesplan
