#include "lesplan/samplers/les_objective.h"

#include <charconv>

namespace lesplan {

int parseLesDepth(const std::string& text) {
  if (text == "exact") return kExactDepth;
  int depth = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, depth);
  if (ec != std::errc() || ptr != end || depth < 1) {
    throw Error("must be an integer >= 1 or 'exact', got '" + text + "'");
  }
  return depth;
}

std::string formatLesDepth(int depth) {
  return depth == kExactDepth ? std::string("exact") : std::to_string(depth);
}

std::uint32_t descendantsWithinDepth(const ConnectivityGraph& graph, VertexId u, int k) {
  if (k <= 0) return 0;
  if (k == 1) return graph.numChildren(u);
  std::uint32_t total = 0;
  graph.forEachChild(u, [&](VertexId c) { total += 1 + descendantsWithinDepth(graph, c, k - 1); });
  return total;
}

void LesObjective::assign(const ConnectivityGraph& graph, VertexId v,
                          std::span<const VertexId> subset, int depth, const SubtreeSizes* sizes) {
  vertex_ = v;
  parent_ = graph.parent(v);
  children_.assign(subset.begin(), subset.end());
  childCoefficients_.resize(children_.size());
  double a = 1.0 + static_cast<double>(children_.size());
  for (std::size_t i = 0; i < children_.size(); ++i) {
    const VertexId u = children_[i];
    const std::uint32_t below =
        depth == kExactDepth ? sizes->descendants(u) : descendantsWithinDepth(graph, u, depth - 1);
    childCoefficients_[i] = 1.0 + below;
    a += below;
  }
  parentCoefficient_ = a;
}

double LesObjective::value(const Objective& objective, const ConnectivityGraph& graph,
                           ConstStateRef x) const {
  double j = parentCoefficient_ * objective.edgeCost(graph.state(parent_), x);
  for (std::size_t i = 0; i < children_.size(); ++i) {
    j += childCoefficients_[i] * objective.edgeCost(x, graph.state(children_[i]));
  }
  return j;
}

double LesObjective::valueAtVertex(const ConnectivityGraph& graph) const {
  double j = parentCoefficient_ * graph.parentEdgeCost(vertex_);
  for (std::size_t i = 0; i < children_.size(); ++i) {
    j += childCoefficients_[i] * graph.parentEdgeCost(children_[i]);
  }
  return j;
}

void LesObjective::gradient(const Objective& objective, const ConnectivityGraph& graph,
                            ConstStateRef x, GradientMode mode, StateRef out) {
  edgeGradient_.resize(x.size());
  const auto edge = [&](ConstStateRef a, ConstStateRef b, EdgeEnd end) {
    if (mode == GradientMode::kAnalytic) {
      objective.edgeCostGradient(a, b, end, edgeGradient_);
    } else {
      objective.numericalEdgeCostGradient(a, b, end, edgeGradient_);
    }
  };
  edge(graph.state(parent_), x, EdgeEnd::kTo);
  out = parentCoefficient_ * edgeGradient_;
  for (std::size_t i = 0; i < children_.size(); ++i) {
    edge(x, graph.state(children_[i]), EdgeEnd::kFrom);
    out += childCoefficients_[i] * edgeGradient_;
  }
}

}  // namespace lesplan
