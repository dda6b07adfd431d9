#include "lesplan/samplers/subtree_sizes.h"

namespace lesplan {

std::vector<std::uint32_t> SubtreeSizes::count(const ConnectivityGraph& graph) {
  const std::size_t n = graph.numVertices();
  std::vector<std::uint32_t> size(n, 1);
  // Post-order without recursion: a pre-order list from every root, then accumulate backwards.
  std::vector<VertexId> order;
  order.reserve(n);
  std::vector<VertexId> stack;
  for (std::size_t i = 0; i < n; ++i) {
    const VertexId root(static_cast<std::uint32_t>(i));
    if (graph.parent(root).valid()) continue;
    stack.push_back(root);
    while (!stack.empty()) {
      const VertexId v = stack.back();
      stack.pop_back();
      order.push_back(v);
      graph.forEachChild(v, [&](VertexId c) { stack.push_back(c); });
    }
  }
  for (auto it = order.rbegin(); it != order.rend(); ++it) {
    const VertexId p = graph.parent(*it);
    if (p.valid()) size[p.value()] += size[it->value()];
  }
  return size;
}

void SubtreeSizes::setup(const ConnectivityGraph& graph) {
  size_ = count(graph);
  parent_.resize(graph.numVertices());
  for (std::size_t i = 0; i < parent_.size(); ++i) {
    parent_[i] = graph.parent(VertexId(static_cast<std::uint32_t>(i)));
  }
}

bool SubtreeSizes::addAlongAncestors(VertexId from, std::int64_t amount) {
  std::size_t steps = 0;
  const std::size_t limit = size_.size();
  for (VertexId a = from; a.valid(); a = parent_[a.value()]) {
    size_[a.value()] = static_cast<std::uint32_t>(size_[a.value()] + amount);
    if (++steps > limit) return false;
  }
  return true;
}

void SubtreeSizes::update(const ConnectivityGraph& graph, const ChangeLog& changes) {
  const std::size_t n = graph.numVertices();
  if (size_.size() < n) {
    // Added vertices: no children and no parent until their reparented events.
    size_.resize(n, 1);
    parent_.resize(n, kNoVertex);
  }
  bool consistent = true;
  for (const ParentChange& pc : changes.reparented) {
    const VertexId v = pc.vertex;
    const std::int64_t s = size_[v.value()];
    if (parent_[v.value()].valid()) consistent &= addAlongAncestors(parent_[v.value()], -s);
    parent_[v.value()] = pc.newParent;
    if (pc.newParent.valid()) consistent &= addAlongAncestors(pc.newParent, s);
    if (!consistent) break;
  }
  if (!consistent) {
    ++recounts_;
    setup(graph);
  }
}

}  // namespace lesplan
