#pragma once
/// @file processing.h
/// The graph-processing interface (RRT* local rewiring, RRT# value iteration, ...).

#include <span>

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

 protected:
  Processing() = default;
  virtual void doSetup(GraphContext& context);
  virtual void doProcess(std::span<const NewVertex> added, GraphContext& context) = 0;
  virtual void doCounters(CounterList&) const {}
};

}  // namespace lesplan
