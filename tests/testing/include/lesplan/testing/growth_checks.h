#pragma once
/// @file growth_checks.h
/// A growth wrapper that checks the Growth contract (lesplan/core/growth.h) on every extend() of
/// the module it wraps, inside a real planner.

#include <cstddef>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "lesplan/core/growth.h"

namespace lesplan::testing {

/// Forwards extend() to the wrapped module and checks what it returns against the context, right
/// after the call (before the processing module sees the new vertices):
/// - the new vertices are the graph's last vertices, in order, each in the nearest-neighbour
///   structure (nearest(x) is at x) and counted by it; no parent, no children, g = lmc = infinity;
///   states finite, inside the bounds and free (the oracle `isFreeState`);
/// - `from` is an older vertex, listed among the vertex's edges, at most eta away;
/// - the listed edges are distinct, in the graph with the listed cost, which is the objective's
///   edge cost; they are all the edges added; each is free (the oracle `isFreeMotion`) and, when
///   `nearEdgesWithinEta`, at most eta long.
/// Violations are recorded as messages (the first 20) and counted.
class ContractCheckingGrowth final : public Growth {
 public:
  using StateOracle = std::function<bool(ConstStateRef)>;
  using MotionOracle = std::function<bool(ConstStateRef, ConstStateRef)>;
  ContractCheckingGrowth(std::unique_ptr<Growth> inner, StateOracle isFreeState,
                         MotionOracle isFreeMotion, bool nearEdgesWithinEta);

  [[nodiscard]] const std::vector<std::string>& violations() const { return violations_; }
  [[nodiscard]] std::size_t violationCount() const { return violationCount_; }
  [[nodiscard]] std::size_t calls() const { return calls_; }
  [[nodiscard]] std::size_t newVertices() const { return newVertices_; }
  [[nodiscard]] std::size_t edgesChecked() const { return edgesChecked_; }

 protected:
  std::span<const NewVertex> doExtend(ConstStateRef sample, GraphContext& context,
                                      Rng& rng) override;

 private:
  void violation(const std::string& message);

  std::unique_ptr<Growth> inner_;
  StateOracle isFreeState_;
  MotionOracle isFreeMotion_;
  bool nearEdgesWithinEta_;
  std::vector<std::string> violations_;
  std::size_t violationCount_ = 0;
  std::size_t calls_ = 0;
  std::size_t newVertices_ = 0;
  std::size_t edgesChecked_ = 0;
};

}  // namespace lesplan::testing
