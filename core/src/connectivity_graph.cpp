#include "lesplan/core/connectivity_graph.h"

#include <cassert>

namespace lesplan {

ConnectivityGraph::ConnectivityGraph(int dimension) : dimension_(dimension) {
  if (dimension < 1) throw Error("connectivity graph: dimension must be at least 1");
}

void ConnectivityGraph::reserve(std::size_t vertices) {
  states_.reserve(vertices * static_cast<std::size_t>(dimension_));
  g_.reserve(vertices);
  lmc_.reserve(vertices);
  parentCost_.reserve(vertices);
  parent_.reserve(vertices);
  firstChild_.reserve(vertices);
  nextSibling_.reserve(vertices);
  prevSibling_.reserve(vertices);
  numChildren_.reserve(vertices);
  adjacency_.reserve(vertices);
}

VertexId ConnectivityGraph::addVertex(ConstStateRef x) {
  assert(x.size() == dimension_);
  const VertexId v(static_cast<std::uint32_t>(g_.size()));
  states_.insert(states_.end(), x.data(), x.data() + dimension_);
  g_.push_back(kInfinity);
  lmc_.push_back(kInfinity);
  parentCost_.push_back(kInfinity);
  parent_.push_back(kNoVertex);
  firstChild_.push_back(kNoVertex);
  nextSibling_.push_back(kNoVertex);
  prevSibling_.push_back(kNoVertex);
  numChildren_.push_back(0);
  adjacency_.emplace_back();
  log_.added.push_back(v);
  return v;
}

void ConnectivityGraph::addEdge(VertexId a, VertexId b, double cost) {
  assert(a != b && a.value() < numVertices() && b.value() < numVertices());
  assert(!edgeCost(a, b).has_value());
  adjacency_[index(a)].push_back({b, cost});
  adjacency_[index(b)].push_back({a, cost});
  ++numEdges_;
}

std::optional<double> ConnectivityGraph::edgeCost(VertexId a, VertexId b) const {
  std::optional<double> found;
  forEachNeighbor(a, [&](VertexId n, double cost) {
    if (n == b && !found) found = cost;
  });
  return found;
}

void ConnectivityGraph::unlinkChild(VertexId v) {
  const VertexId p = parent_[index(v)];
  const VertexId prev = prevSibling_[index(v)];
  const VertexId next = nextSibling_[index(v)];
  if (prev.valid()) {
    nextSibling_[index(prev)] = next;
  } else {
    firstChild_[index(p)] = next;
  }
  if (next.valid()) prevSibling_[index(next)] = prev;
  prevSibling_[index(v)] = kNoVertex;
  nextSibling_[index(v)] = kNoVertex;
  --numChildren_[index(p)];
}

void ConnectivityGraph::setParent(VertexId v, VertexId p, double edgeCost) {
  assert(v != p);
  const VertexId old = parent_[index(v)];
  parentCost_[index(v)] = p.valid() ? edgeCost : kInfinity;
  if (old == p) return;
  if (old.valid()) {
    unlinkChild(v);
    if (p.valid()) ++rewirings_;
  }
  parent_[index(v)] = p;
  if (p.valid()) {
    const VertexId head = firstChild_[index(p)];
    nextSibling_[index(v)] = head;
    if (head.valid()) prevSibling_[index(head)] = v;
    firstChild_[index(p)] = v;
    ++numChildren_[index(p)];
  }
  log_.reparented.push_back({v, old, p});
}

}  // namespace lesplan
