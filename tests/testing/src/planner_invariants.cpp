#include "lesplan/testing/planner_invariants.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "lesplan/processing/rrt_sharp_processing.h"

namespace lesplan::testing {
namespace {

/// a = b up to rounding (relative 1e-9; both infinite counts as equal).
bool nearlyEqual(double a, double b) {
  if (a == b) return true;
  return std::abs(a - b) <= 1e-9 * (1.0 + std::max(std::abs(a), std::abs(b)));
}

std::string describe(const char* what, std::uint32_t vertex, double got, double want) {
  std::ostringstream s;
  s.precision(17);
  s << "vertex " << vertex << ": " << what << " " << got << ", expected " << want;
  return s.str();
}

/// Parent chains: acyclic, reaching `start`; children lists are the inverse of the parent map.
void checkParentMap(const ConnectivityGraph& graph, VertexId start, std::vector<std::string>& out) {
  const std::size_t n = graph.numVertices();
  std::vector<std::uint32_t> childCount(n, 0);
  for (std::uint32_t i = 0; i < n; ++i) {
    const VertexId v(i);
    std::uint32_t listed = 0;
    graph.forEachChild(v, [&](VertexId c) {
      if (graph.parent(c) != v)
        out.push_back("vertex " + std::to_string(i) + ": lists child " + std::to_string(c.value()) +
                      " of another parent");
      ++childCount[c.value()];
      ++listed;
    });
    if (listed != graph.numChildren(v))
      out.push_back("vertex " + std::to_string(i) + ": child count");
    VertexId u = v;
    std::size_t steps = 0;
    while (graph.parent(u).valid() && steps <= n) {
      u = graph.parent(u);
      ++steps;
    }
    if (steps > n) {
      out.push_back("vertex " + std::to_string(i) + ": its parent chain has a cycle");
      return;
    }
    if (graph.parent(v).valid() && u != start) {
      out.push_back("vertex " + std::to_string(i) + ": its parent chain ends at " +
                    std::to_string(u.value()) + ", not at the start");
    }
  }
  for (std::uint32_t i = 0; i < n; ++i) {
    if (childCount[i] != (graph.parent(VertexId(i)).valid() ? 1u : 0u)) {
      out.push_back("vertex " + std::to_string(i) + ": listed as a child " +
                    std::to_string(childCount[i]) + " times");
    }
  }
}

/// lmc(v) = g(parent) + c(parent, v) through a graph edge; parentless vertices are unreached.
void checkTreeCosts(const ConnectivityGraph& graph, VertexId start, std::vector<std::string>& out) {
  if (graph.g(start) != 0.0 || graph.lmc(start) != 0.0 || graph.parent(start).valid()) {
    out.push_back("the start has a parent or a cost other than 0");
  }
  for (std::uint32_t i = 0; i < graph.numVertices(); ++i) {
    const VertexId v(i);
    const VertexId p = graph.parent(v);
    if (!p.valid()) {
      if (v != start && graph.lmc(v) != kInfinity) {
        out.push_back(describe("lmc without a parent", i, graph.lmc(v), kInfinity));
      }
      continue;
    }
    const std::optional<double> c = graph.edgeCost(p, v);
    if (!c) {
      out.push_back("vertex " + std::to_string(i) + ": tree edge from " +
                    std::to_string(p.value()) + " is not a graph edge");
      continue;
    }
    if (graph.parentEdgeCost(v) != *c) {
      out.push_back(describe("cached parent-edge cost", i, graph.parentEdgeCost(v), *c));
    }
    if (!nearlyEqual(graph.lmc(v), graph.g(p) + *c)) {
      out.push_back(describe("lmc (g(parent) + edge cost)", i, graph.lmc(v), graph.g(p) + *c));
    }
  }
}

/// g = lmc at every vertex (every processing module but RRT#).
void checkGEqualsLmc(const ConnectivityGraph& graph, std::vector<std::string>& out) {
  for (std::uint32_t i = 0; i < graph.numVertices(); ++i) {
    const VertexId v(i);
    if (graph.g(v) != graph.lmc(v)) out.push_back(describe("g", i, graph.g(v), graph.lmc(v)));
  }
}

/// c_best: the least lmc over the goal vertices, the cost along its tree path and the
/// objective's cost of the path.
void checkBestCost(const Planner& planner, std::vector<std::string>& out) {
  const ConnectivityGraph& graph = planner.graph();
  const double reported = planner.stats().bestCost;
  const BestGoal best = planner.view().currentBestGoal();
  const VertexId bestGoal = planner.bestGoalVertex();
  if (best.cost != reported || best.vertex != bestGoal) {
    out.push_back(describe("best cost (least lmc over the goal vertices)",
                           best.vertex.valid() ? best.vertex.value() : 0, reported, best.cost));
  }
  if (!bestGoal.valid()) return;
  double along = 0.0;
  for (VertexId u = bestGoal; graph.parent(u).valid(); u = graph.parent(u)) {
    along += graph.parentEdgeCost(u);
  }
  if (!nearlyEqual(reported, along)) {
    out.push_back(describe("best cost against its tree path's edge costs", bestGoal.value(),
                           reported, along));
  }
  const double recomputed = planner.solutionPathCost();
  if (!nearlyEqual(reported, recomputed)) {
    out.push_back(describe("best cost against the objective's cost of the path", bestGoal.value(),
                           reported, recomputed));
  }
}

}  // namespace

std::vector<std::string> plannerInvariantViolations(const Planner& planner,
                                                    const Processing& processing) {
  std::vector<std::string> out;
  const ConnectivityGraph& graph = planner.graph();
  checkParentMap(graph, planner.startVertex(), out);
  if (!out.empty()) return out;  // the cost checks walk parent chains
  checkTreeCosts(graph, planner.startVertex(), out);
  if (const auto* sharp = dynamic_cast<const RrtSharpProcessing*>(&processing)) {
    sharp->checkInvariants(planner.view(), out);
  } else {
    checkGEqualsLmc(graph, out);
  }
  for (VertexId g : planner.goalVertices()) {
    if (!planner.problem().goal->isSatisfied(graph.state(g))) {
      out.push_back("goal vertex " + std::to_string(g.value()) + " does not satisfy the goal");
    }
  }
  checkBestCost(planner, out);
  return out;
}

}  // namespace lesplan::testing
