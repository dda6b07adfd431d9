#include "lesplan/core/nearest_neighbors.h"

#include <algorithm>
#include <cassert>

namespace lesplan {

void NearestNeighbors::add(VertexId v) {
  assert(v.value() == size_ && v.value() < graph_.numVertices());
  doAdd(v);
  ++size_;
}

VertexId NearestNeighbors::nearest(ConstStateRef x) const {
  if (size_ == 0) return kNoVertex;
  return doNearest(x);
}

void NearestNeighbors::nearestK(ConstStateRef x, std::size_t k, std::vector<VertexId>& out) const {
  out.clear();
  if (size_ == 0 || k == 0) return;
  doNearestK(x, std::min(k, size_), out);
}

void NearestNeighbors::withinRadius(ConstStateRef x, double radius,
                                    std::vector<VertexId>& out) const {
  out.clear();
  if (size_ == 0 || !(radius >= 0.0)) return;
  doWithinRadius(x, radius, out);
}

namespace {

double squaredDistance(const double* a, ConstStateRef x) {
  double d2 = 0.0;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    const double diff = a[i] - x[i];
    d2 += diff * diff;
  }
  return d2;
}

}  // namespace

VertexId BruteForceNearestNeighbors::doNearest(ConstStateRef x) const {
  const double* data = graph().stateData();
  const std::size_t d = static_cast<std::size_t>(x.size());
  double best = kInfinity;
  VertexId bestId;
  for (std::size_t i = 0; i < size(); ++i) {
    const double d2 = squaredDistance(data + i * d, x);
    if (d2 < best) {
      best = d2;
      bestId = VertexId(static_cast<std::uint32_t>(i));
    }
  }
  return bestId;
}

void BruteForceNearestNeighbors::doNearestK(ConstStateRef x, std::size_t k,
                                            std::vector<VertexId>& out) const {
  const double* data = graph().stateData();
  const std::size_t d = static_cast<std::size_t>(x.size());
  scratch_.clear();
  for (std::size_t i = 0; i < size(); ++i) {
    scratch_.emplace_back(squaredDistance(data + i * d, x),
                          VertexId(static_cast<std::uint32_t>(i)));
  }
  std::partial_sort(scratch_.begin(), scratch_.begin() + static_cast<std::ptrdiff_t>(k),
                    scratch_.end());
  for (std::size_t i = 0; i < k; ++i) out.push_back(scratch_[i].second);
}

void BruteForceNearestNeighbors::doWithinRadius(ConstStateRef x, double radius,
                                                std::vector<VertexId>& out) const {
  const double* data = graph().stateData();
  const std::size_t d = static_cast<std::size_t>(x.size());
  const double r2 = radius * radius;
  scratch_.clear();
  for (std::size_t i = 0; i < size(); ++i) {
    const double d2 = squaredDistance(data + i * d, x);
    if (d2 <= r2) scratch_.emplace_back(d2, VertexId(static_cast<std::uint32_t>(i)));
  }
  std::sort(scratch_.begin(), scratch_.end());
  for (const auto& [d2, id] : scratch_) out.push_back(id);
}

}  // namespace lesplan
