#include "lesplan/collision/point_cloud_index.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "lesplan/core/types.h"

namespace lesplan {
namespace {

constexpr float kInf = std::numeric_limits<float>::infinity();
/// Deeper than any tree built here: median splits halve the leaves at each level, and a cloud
/// holds fewer than 2^32 points.
constexpr int kMaxDepth = 64;

/// The largest float <= v.
float roundDown(double v) {
  const float f = static_cast<float>(v);
  return static_cast<double>(f) > v ? std::nextafter(f, -kInf) : f;
}

/// The smallest float >= v.
float roundUp(double v) {
  const float f = static_cast<float>(v);
  return static_cast<double>(f) < v ? std::nextafter(f, kInf) : f;
}

}  // namespace

struct PointCloudIndex::BuildInput {
  const std::vector<Eigen::Vector3d>& points;
  std::vector<float> radii;  ///< padded, rounded up
  std::vector<std::uint32_t> order;
};

PointCloudIndex::PointCloudIndex(const std::vector<Eigen::Vector3d>& points,
                                 const std::vector<double>& radii, double padding)
    : numPoints_(points.size()), lower_(kInf, kInf, kInf), upper_(-kInf, -kInf, -kInf) {
  if (radii.size() != points.size()) {
    throw Error("point cloud index: " + std::to_string(points.size()) + " points but " +
                std::to_string(radii.size()) + " radii");
  }
  if (!(padding >= 0) || !std::isfinite(padding)) {
    throw Error("point cloud index: padding must be finite and >= 0");
  }
  if (points.size() >= std::numeric_limits<std::uint32_t>::max() / 2) {
    throw Error("point cloud index: too many points");
  }
  BuildInput in{points, std::vector<float>(points.size()), {}};
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double r = radii[i] + padding;
    if (!points[i].allFinite())
      throw Error("point cloud index: point " + std::to_string(i) + " is not finite");
    if (!(r > 0) || !(r <= std::numeric_limits<float>::max())) {
      throw Error("point cloud index: radius " + std::to_string(i) + " must be finite and > 0");
    }
    in.radii[i] = roundUp(r);
    maxRadius_ = std::max(maxRadius_, in.radii[i]);
  }
  if (points.empty()) return;
  in.order.resize(points.size());
  std::iota(in.order.begin(), in.order.end(), 0u);
  const std::size_t leaves = (points.size() + kLeafSize - 1) / kLeafSize;
  nodes_.reserve(2 * leaves - 1);
  for (auto* v : {&x_, &y_, &z_, &r_}) v->reserve(leaves * kLeafSize);
  nodes_.emplace_back();
  build(0, in, 0, static_cast<std::uint32_t>(points.size()));
  lower_ = Eigen::Vector3f(nodes_[0].lo[0], nodes_[0].lo[1], nodes_[0].lo[2]);
  upper_ = Eigen::Vector3f(nodes_[0].hi[0], nodes_[0].hi[1], nodes_[0].hi[2]);
}

void PointCloudIndex::build(std::uint32_t node, BuildInput& in, std::uint32_t begin,
                            std::uint32_t end) {
  const std::uint32_t n = end - begin;
  if (n <= kLeafSize) {
    makeLeaf(node, in, begin, end);
    return;
  }
  // Split along the longest axis of the points' box; the left part gets whole leaves.
  Eigen::Vector3d lo = in.points[in.order[begin]], hi = lo;
  for (std::uint32_t k = begin + 1; k < end; ++k) {
    lo = lo.cwiseMin(in.points[in.order[k]]);
    hi = hi.cwiseMax(in.points[in.order[k]]);
  }
  Eigen::Index axis = 0;
  (hi - lo).maxCoeff(&axis);
  const std::uint32_t leaves = (n + kLeafSize - 1) / kLeafSize;
  const std::uint32_t mid = begin + kLeafSize * ((leaves + 1) / 2);
  std::nth_element(
      in.order.begin() + begin, in.order.begin() + mid, in.order.begin() + end,
      [&](std::uint32_t a, std::uint32_t b) { return in.points[a][axis] < in.points[b][axis]; });
  const auto left = static_cast<std::uint32_t>(nodes_.size());
  nodes_.emplace_back();
  nodes_.emplace_back();
  build(left, in, begin, mid);
  build(left + 1, in, mid, end);
  Node& self = nodes_[node];  // taken after the recursion, which appends to nodes_
  const Node& a = nodes_[left];
  const Node& b = nodes_[left + 1];
  for (int d = 0; d < 3; ++d) {
    self.lo[d] = std::min(a.lo[d], b.lo[d]);
    self.hi[d] = std::max(a.hi[d], b.hi[d]);
  }
  self.first = left;
  self.count = 0;
}

void PointCloudIndex::makeLeaf(std::uint32_t node, const BuildInput& in, std::uint32_t begin,
                               std::uint32_t end) {
  Node& leaf = nodes_[node];
  leaf.first = static_cast<std::uint32_t>(x_.size());
  leaf.count = end - begin;
  std::fill(leaf.lo, leaf.lo + 3, kInf);
  std::fill(leaf.hi, leaf.hi + 3, -kInf);
  for (std::uint32_t k = begin; k < end; ++k) {
    const std::uint32_t i = in.order[k];
    const float p[3] = {static_cast<float>(in.points[i].x()), static_cast<float>(in.points[i].y()),
                        static_cast<float>(in.points[i].z())};
    const double r = in.radii[i];
    for (int d = 0; d < 3; ++d) {  // the box of the stored (float) ball, rounded outwards
      leaf.lo[d] = std::min(leaf.lo[d], roundDown(static_cast<double>(p[d]) - r));
      leaf.hi[d] = std::max(leaf.hi[d], roundUp(static_cast<double>(p[d]) + r));
    }
    x_.push_back(p[0]);
    y_.push_back(p[1]);
    z_.push_back(p[2]);
    r_.push_back(in.radii[i]);
  }
  for (std::uint32_t k = leaf.count; k < kLeafSize; ++k) {  // unreachable: infinitely far
    x_.push_back(kInf);
    y_.push_back(kInf);
    z_.push_back(kInf);
    r_.push_back(0);
  }
}

bool PointCloudIndex::leafHits(const Node& leaf, float x, float y, float z, float r) const {
  const float* px = x_.data() + leaf.first;
  const float* py = y_.data() + leaf.first;
  const float* pz = z_.data() + leaf.first;
  const float* pr = r_.data() + leaf.first;
  bool hit = false;
  for (std::uint32_t k = 0; k < kLeafSize; ++k) {  // fixed trip count, no branch: vectorised
    const float dx = px[k] - x, dy = py[k] - y, dz = pz[k] - z, s = r + pr[k];
    hit |= dx * dx + dy * dy + dz * dz < s * s;
  }
  return hit;
}

namespace {

/// The squared distance from (x, y, z) to the box [lo, hi] (0 inside).
inline float boxDistance2(const float* lo, const float* hi, float x, float y, float z) {
  const float dx = std::max({lo[0] - x, 0.0f, x - hi[0]});
  const float dy = std::max({lo[1] - y, 0.0f, y - hi[1]});
  const float dz = std::max({lo[2] - z, 0.0f, z - hi[2]});
  return dx * dx + dy * dy + dz * dz;
}

}  // namespace

float PointCloudIndex::centreDistance2(const Node& node, float x, float y, float z) {
  const float dx = node.lo[0] + node.hi[0] - 2 * x, dy = node.lo[1] + node.hi[1] - 2 * y,
              dz = node.lo[2] + node.hi[2] - 2 * z;
  return dx * dx + dy * dy + dz * dz;
}

bool PointCloudIndex::intersectsSphere(float x, float y, float z, float r) const {
  if (nodes_.empty()) return false;
  const float r2 = r * r;
  // Boxes are culled with <=, not <: conservative (touching a box is no proof of clearance).
  if (!(boxDistance2(nodes_[0].lo, nodes_[0].hi, x, y, z) <= r2)) return false;
  std::uint32_t stack[kMaxDepth];
  int top = 0;
  std::uint32_t n = 0;
  for (;;) {
    const Node& node = nodes_[n];
    if (node.count > 0) {
      if (leafHits(node, x, y, z, r)) return true;
      if (top == 0) return false;
      n = stack[--top];
      continue;
    }
    const std::uint32_t a = node.first, b = a + 1;
    const float da = boxDistance2(nodes_[a].lo, nodes_[a].hi, x, y, z);
    const float db = boxDistance2(nodes_[b].lo, nodes_[b].hi, x, y, z);
    const bool ha = da <= r2, hb = db <= r2;
    if (ha && hb) {  // nearer first (by box centre when inside both); the farther waits
      const bool aFirst =
          da != db ? da < db
                   : centreDistance2(nodes_[a], x, y, z) <= centreDistance2(nodes_[b], x, y, z);
      n = aFirst ? a : b;
      stack[top++] = aFirst ? b : a;
    } else if (ha || hb) {
      n = ha ? a : b;
    } else if (top > 0) {
      n = stack[--top];
    } else {
      return false;
    }
  }
}

bool PointCloudIndex::intersectsSphereBruteForce(float x, float y, float z, float r) const {
  for (std::size_t k = 0; k < x_.size(); ++k) {
    const float dx = x_[k] - x, dy = y_[k] - y, dz = z_[k] - z, s = r + r_[k];
    if (dx * dx + dy * dy + dz * dz < s * s) return true;
  }
  return false;
}

}  // namespace lesplan
