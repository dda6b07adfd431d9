#pragma once
/// @file processing.h
/// The graph-processing interface (RRT* local rewiring, RRT# value iteration, ...).

#include <span>
#include <string>
#include <vector>

#include "lesplan/core/counters.h"
#include "lesplan/core/graph_context.h"

namespace lesplan {

/// Graph processing improves the cost-to-come of the graph's vertices after growth. Contract:
/// - setup() is called once with the start vertex in the graph; it sets g(start) = lmc(start) = 0.
/// - process() is called once per iteration with the vertices growth added; it gives each a parent
///   when it can and keeps the tree consistent: children lists follow parents (the graph does
///   that), lmc(v) = g(parent(v)) + c(parent(v), v) for every vertex with a parent, and for
///   modules other than RRT# g = lmc. The best solution cost is min lmc over the goal vertices.
/// Parent changes go through ConnectivityGraph::setParent, which counts rewirings.
class Processing {
 public:
  virtual ~Processing() = default;
  Processing(const Processing&) = delete;
  Processing& operator=(const Processing&) = delete;

  void setup(GraphContext& context) { doSetup(context); }
  void process(std::span<const NewVertex> added, GraphContext& context) {
    if (!added.empty()) doProcess(added, context);
  }
  void counters(CounterList& out) const { doCounters(out); }
  /// Appends one line per violation of the module's own invariants, beyond the tree consistency
  /// Planner::invariantViolations checks for every module, to `out`. For tests and debug runs
  /// (after an iteration; never on the planning path). Default: g = lmc at every vertex.
  void checkInvariants(const PlannerView& view, std::vector<std::string>& out) const {
    doCheckInvariants(view, out);
  }

 protected:
  Processing() = default;
  virtual void doSetup(GraphContext& context);
  virtual void doProcess(std::span<const NewVertex> added, GraphContext& context) = 0;
  virtual void doCounters(CounterList&) const {}
  virtual void doCheckInvariants(const PlannerView& view, std::vector<std::string>& out) const;
};

}  // namespace lesplan
