#pragma once
/// @file sampler.h
/// The sampler interface: where the next sample x_rand comes from.

#include "lesplan/core/counters.h"
#include "lesplan/core/planner_view.h"
#include "lesplan/core/rng.h"

namespace lesplan {

/// A sampler produces one state per planner iteration. It may read the whole planner state through
/// the PlannerView and keeps whatever bookkeeping it needs in step with the planner through
/// update(), which delivers the batch of graph changes of each iteration (added vertices, parent
/// changes, cost changes, best-cost improvement). Contract of sample(): the state written to `out`
/// is finite and inside the space's bounds (checked in debug builds); every random choice draws
/// from `rng`. A sampler written outside this repository has exactly the same powers as the
/// built-in ones.
class Sampler {
 public:
  virtual ~Sampler() = default;
  Sampler(const Sampler&) = delete;
  Sampler& operator=(const Sampler&) = delete;

  /// Called once before planning, after the start vertex exists.
  void setup(const PlannerView& view) { doSetup(view); }
  /// Writes the next sample into out (size = view.space.dimension()).
  void sample(const PlannerView& view, Rng& rng, StateRef out);
  /// Called once per iteration after graph processing, with that iteration's changes.
  void update(const PlannerView& view, const ChangeLog& changes) { doUpdate(view, changes); }
  /// Appends this sampler's counters (none by default).
  void counters(CounterList& out) const { doCounters(out); }

 protected:
  Sampler() = default;
  virtual void doSetup(const PlannerView&) {}
  virtual void doSample(const PlannerView& view, Rng& rng, StateRef out) = 0;
  virtual void doUpdate(const PlannerView&, const ChangeLog&) {}
  virtual void doCounters(CounterList&) const {}
};

}  // namespace lesplan
