// The planner's default nearest-neighbour structure: one incremental k-d tree with buckets.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "lesplan/core/nearest_neighbors.h"

namespace lesplan {
namespace {

constexpr int kBucket = 32;

/// Four doubles (one AVX2 register; two SSE2 registers in the baseline clone).
using Double4 = double __attribute__((vector_size(32)));

/// d2[i] = squared distance from x to point i of a bucket stored coordinate-major (c[k * kBucket
/// + i]); returns min_i d2[i]. Eight points at a time are summed in registers, each over the
/// coordinates in order (so the distances do not depend on the blocking), and the minimum is kept
/// per slot and reduced once. Compiled for AVX2 (without FMA, so the sums round as in the
/// baseline) and for the baseline, chosen at load time.
__attribute__((target_clones("avx2", "default"))) double bucketDistances(const double* c,
                                                                         const double* x, int d,
                                                                         double* d2) {
  static_assert(kBucket % 8 == 0, "buckets are summed eight points at a time");
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Double4 low0 = {kInf, kInf, kInf, kInf}, low1 = low0;
  for (int i = 0; i < kBucket; i += 8) {
    Double4 sum0 = {}, sum1 = {};
    for (int k = 0; k < d; ++k) {
      const Double4 xk = {x[k], x[k], x[k], x[k]};
      const double* ck = c + k * kBucket + i;
      Double4 t0, t1;
      std::memcpy(&t0, ck, sizeof t0);
      std::memcpy(&t1, ck + 4, sizeof t1);
      t0 -= xk;
      t1 -= xk;
      sum0 += t0 * t0;
      sum1 += t1 * t1;
    }
    std::memcpy(d2 + i, &sum0, sizeof sum0);
    std::memcpy(d2 + i + 4, &sum1, sizeof sum1);
    low0 = sum0 < low0 ? sum0 : low0;
    low1 = sum1 < low1 ? sum1 : low1;
  }
  const Double4 low = low1 < low0 ? low1 : low0;
  return std::min(std::min(low[0], low[1]), std::min(low[2], low[3]));
}

/// A squared distance with the vertex it belongs to; ordered as the NearestNeighbors contract
/// orders results (distance, then vertex id).
struct Candidate {
  double d2;
  std::uint32_t id;
  bool operator<(const Candidate& o) const { return d2 < o.d2 || (d2 == o.d2 && id < o.id); }
};

/// One k-d tree over the graph's states, grown one point at a time: a point descends to its
/// bucket (at most kBucket points); a full bucket splits at the median of its widest coordinate,
/// so that every inner node keeps left <= split <= right. The tree is rebuilt balanced when its
/// depth exceeds twice the balanced depth and the size has doubled since the last rebuild, so a
/// pathological insertion order costs amortised O(log n) per point.
///
/// Queries are depth-first, near child first, with the incremental distance to each cell
/// (Arya & Mount 1993, "Algorithms for fast vector quantization") as the pruning bound. A
/// bucket keeps a copy of its points coordinate-major, so the distances to all its points are
/// one vectorisable loop per coordinate. Unlike a forest of static trees (the logarithmic
/// method), a query visits one tree.
///
/// Dim > 0 fixes the dimension at compile time (the loops unroll); Dim == 0 reads it at run time.
/// Storage grows geometrically: no allocation per point in steady state, none per query.
template <int Dim>
class BucketKdTree final : public NearestNeighbors {
 public:
  explicit BucketKdTree(const ConnectivityGraph& graph)
      : NearestNeighbors(graph),
        d_(graph.dimension()),
        splitCopy_(std::size_t(kBucket) * std::size_t(d_)),
        splitPoint_(std::size_t(d_)),
        off_(std::size_t(d_)) {
    newBucket();
    nodes_.push_back(Node::leaf(0));
  }

 protected:
  void doAdd(VertexId v) override {
    const double* p = graph().stateData() + std::size_t(v.value()) * std::size_t(dim());
    std::uint32_t node = 0;
    int depth = 0;
    while (!nodes_[node].isLeaf()) {
      const Node& n = nodes_[node];
      node = p[n.dim] < n.split ? n.left : n.right;
      ++depth;
    }
    std::uint32_t bucket = nodes_[node].left;
    if (counts_[bucket] == kBucket) {
      split(node);
      const Node& n = nodes_[node];
      node = p[n.dim] < n.split ? n.left : n.right;
      bucket = nodes_[node].left;
      ++depth;
    }
    put(bucket, p, v.value());
    maxDepth_ = std::max(maxDepth_, depth);
    if (size() + 1 >= 2 * rebuiltAt_ && maxDepth_ > 2 * balancedDepth(size() + 1) + 2) rebuild();
  }

  VertexId doNearest(ConstStateRef x) const override {
    const Query q = query(x);
    Candidate best{kInfinity, std::numeric_limits<std::uint32_t>::max()};
    nearestIn(0, 0.0, q, best);
    return VertexId(best.id);
  }

  void doNearestK(ConstStateRef x, std::size_t k, std::vector<VertexId>& out) const override {
    const Query q = query(x);
    heap_.clear();
    k_ = k;
    nearestKIn(0, 0.0, q);
    std::sort_heap(heap_.begin(), heap_.end());
    for (const Candidate& c : heap_) out.push_back(VertexId(c.id));
  }

  void doWithinRadius(ConstStateRef x, double radius, std::vector<VertexId>& out) const override {
    const Query q = query(x);
    heap_.clear();
    withinIn(0, 0.0, radius * radius, q);
    std::sort(heap_.begin(), heap_.end());
    for (const Candidate& c : heap_) out.push_back(VertexId(c.id));
  }

  std::unique_ptr<NearestNeighbors> doMakeEmpty(const ConnectivityGraph& graph) const override {
    return makeBucketKdTreeNearestNeighbors(graph);
  }

 private:
  static constexpr std::uint32_t kLeaf = std::numeric_limits<std::uint32_t>::max();

  /// An inner node (dim, split, children) or a leaf (dim == kLeaf, left = its bucket).
  struct Node {
    std::uint32_t dim;
    std::uint32_t left;
    std::uint32_t right;
    double split;
    static Node leaf(std::uint32_t bucket) { return {kLeaf, bucket, 0, 0.0}; }
    [[nodiscard]] bool isLeaf() const { return dim == kLeaf; }
  };

  /// The query point and the per-coordinate offsets from it to the current cell.
  struct Query {
    const double* x;
    double* off;
  };

  [[nodiscard]] int dim() const { return Dim > 0 ? Dim : d_; }
  static int balancedDepth(std::size_t n) {
    int depth = 0;
    for (std::size_t leaves = (n + kBucket - 1) / kBucket; leaves > 1; leaves = (leaves + 1) / 2)
      ++depth;
    return depth;
  }

  Query query(ConstStateRef x) const {
    std::fill(off_.begin(), off_.end(), 0.0);
    return {x.data(), off_.data()};
  }

  double* coords(std::uint32_t bucket) {
    return points_.data() + std::size_t(bucket) * kBucket * std::size_t(dim());
  }
  const double* coords(std::uint32_t bucket) const {
    return points_.data() + std::size_t(bucket) * kBucket * std::size_t(dim());
  }

  std::uint32_t newBucket() {
    const auto b = static_cast<std::uint32_t>(counts_.size());
    counts_.push_back(0);
    ids_.resize(ids_.size() + kBucket);
    points_.resize(points_.size() + std::size_t(kBucket) * std::size_t(dim()));
    return b;
  }

  void put(std::uint32_t bucket, const double* p, std::uint32_t id) {
    const int i = counts_[bucket]++;
    double* c = coords(bucket);
    for (int k = 0; k < dim(); ++k) c[k * kBucket + i] = p[k];
    ids_[std::size_t(bucket) * kBucket + std::size_t(i)] = id;
  }

  /// Splits the full leaf `node` at the median of its bucket's widest coordinate.
  void split(std::uint32_t node) {
    const std::uint32_t bucket = nodes_[node].left;
    const double* c = coords(bucket);
    int widest = 0;
    double spread = -1.0;
    for (int k = 0; k < dim(); ++k) {
      const auto [lo, hi] = std::minmax_element(c + k * kBucket, c + (k + 1) * kBucket);
      if (*hi - *lo > spread) spread = *hi - *lo, widest = k;
    }
    std::array<Candidate, kBucket> order;
    for (int i = 0; i < kBucket; ++i)
      order[std::size_t(i)] = {c[widest * kBucket + i], std::uint32_t(i)};
    std::nth_element(order.begin(), order.begin() + kBucket / 2, order.end());
    const double median = order[kBucket / 2].d2;
    const std::uint32_t right = newBucket();  // may move points_: reread coordinates below
    std::array<std::uint32_t, kBucket> ids;
    std::copy_n(coords(bucket), splitCopy_.size(), splitCopy_.begin());
    std::copy_n(ids_.begin() + std::ptrdiff_t(bucket) * kBucket, kBucket, ids.begin());
    counts_[bucket] = 0;
    for (int r = 0; r < kBucket; ++r) {
      const int i = static_cast<int>(order[std::size_t(r)].id);
      for (int k = 0; k < dim(); ++k)
        splitPoint_[std::size_t(k)] = splitCopy_[std::size_t(k * kBucket + i)];
      put(r < kBucket / 2 ? bucket : right, splitPoint_.data(), ids[std::size_t(i)]);
    }
    const auto leftNode = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(Node::leaf(bucket));
    nodes_.push_back(Node::leaf(right));
    nodes_[node] = {std::uint32_t(widest), leftNode, leftNode + 1, median};
  }

  /// Rebuilds the tree balanced over every point (median splits of the widest coordinate).
  void rebuild() {
    const std::size_t n = size() + 1;
    std::vector<std::uint32_t> all(n);
    for (std::uint32_t i = 0; i < n; ++i) all[i] = i;
    nodes_.clear();
    counts_.clear();
    ids_.clear();
    points_.clear();
    nodes_.push_back(Node::leaf(0));
    maxDepth_ = 0;
    build(0, all.data(), all.data() + n, 0);
    rebuiltAt_ = n;
  }

  void build(std::uint32_t node, std::uint32_t* first, std::uint32_t* last, int depth) {
    const double* data = graph().stateData();
    const std::size_t d = std::size_t(dim());
    if (last - first <= kBucket * 3 / 4) {
      const std::uint32_t b = newBucket();
      nodes_[node] = Node::leaf(b);
      for (auto* it = first; it != last; ++it) put(b, data + std::size_t(*it) * d, *it);
      maxDepth_ = std::max(maxDepth_, depth);
      return;
    }
    int widest = 0;
    double spread = -1.0;
    for (std::size_t k = 0; k < d; ++k) {
      double lo = kInfinity, hi = -kInfinity;
      for (auto* it = first; it != last; ++it) {
        lo = std::min(lo, data[*it * d + k]);
        hi = std::max(hi, data[*it * d + k]);
      }
      if (hi - lo > spread) spread = hi - lo, widest = int(k);
    }
    std::uint32_t* mid = first + (last - first) / 2;
    std::nth_element(first, mid, last, [&](std::uint32_t a, std::uint32_t b) {
      return data[a * d + std::size_t(widest)] < data[b * d + std::size_t(widest)];
    });
    const auto leftNode = static_cast<std::uint32_t>(nodes_.size());
    nodes_.push_back(Node::leaf(0));
    nodes_.push_back(Node::leaf(0));
    nodes_[node] = {std::uint32_t(widest), leftNode, leftNode + 1,
                    data[std::size_t(*mid) * d + std::size_t(widest)]};
    build(leftNode, first, mid, depth + 1);
    build(leftNode + 1, mid, last, depth + 1);
  }

  /// Squared distances from q.x to every slot of `bucket` (slots past its count are stale or
  /// zero: finite, so their minimum with the rest is a lower bound of the bucket's distances);
  /// returns that minimum.
  double distances(std::uint32_t bucket, const Query& q, double* d2) const {
    return bucketDistances(coords(bucket), q.x, dim(), d2);
  }

  /// Visits the far child of `n` (whose own cell is at squared distance rd from the query) if
  /// the far cell is within `bound`; restores the offset afterwards.
  template <class Visit>
  void visitFar(const Node& n, double rd, const Query& q, double bound, Visit&& visit) const {
    const double diff = q.x[n.dim] - n.split;
    const std::uint32_t far = diff < 0 ? n.right : n.left;
    double& off = q.off[n.dim];
    const double old = off;
    const double farRd = rd - old * old + diff * diff;
    if (farRd > bound) return;
    off = diff;
    visit(far, farRd);
    off = old;
  }

  [[nodiscard]] std::uint32_t nearChild(const Node& n, const Query& q) const {
    return q.x[n.dim] < n.split ? n.left : n.right;
  }

  void nearestIn(std::uint32_t node, double rd, const Query& q, Candidate& best) const {
    const Node& n = nodes_[node];
    if (n.isLeaf()) {
      alignas(32) double d2[kBucket];
      if (distances(n.left, q, d2) > best.d2) return;
      const std::uint32_t* ids = ids_.data() + std::size_t(n.left) * kBucket;
      for (int i = 0; i < counts_[n.left]; ++i) {
        const Candidate c{d2[i], ids[i]};
        if (c < best) best = c;
      }
      return;
    }
    nearestIn(nearChild(n, q), rd, q, best);
    visitFar(n, rd, q, best.d2,
             [&](std::uint32_t far, double farRd) { nearestIn(far, farRd, q, best); });
  }

  void nearestKIn(std::uint32_t node, double rd, const Query& q) const {
    const Node& n = nodes_[node];
    if (n.isLeaf()) {
      alignas(32) double d2[kBucket];
      const double lowest = distances(n.left, q, d2);
      if (heap_.size() == k_ && lowest > heap_.front().d2) return;
      const std::uint32_t* ids = ids_.data() + std::size_t(n.left) * kBucket;
      for (int i = 0; i < counts_[n.left]; ++i) offer({d2[i], ids[i]});
      return;
    }
    nearestKIn(nearChild(n, q), rd, q);
    const double bound = heap_.size() < k_ ? kInfinity : heap_.front().d2;
    visitFar(n, rd, q, bound, [&](std::uint32_t far, double farRd) { nearestKIn(far, farRd, q); });
  }

  /// Keeps the k_ smallest candidates in a max-heap.
  void offer(const Candidate& c) const {
    if (heap_.size() < k_) {
      heap_.push_back(c);
      std::push_heap(heap_.begin(), heap_.end());
    } else if (c < heap_.front()) {
      std::pop_heap(heap_.begin(), heap_.end());
      heap_.back() = c;
      std::push_heap(heap_.begin(), heap_.end());
    }
  }

  void withinIn(std::uint32_t node, double rd, double r2, const Query& q) const {
    const Node& n = nodes_[node];
    if (n.isLeaf()) {
      alignas(32) double d2[kBucket];
      if (distances(n.left, q, d2) > r2) return;
      const std::uint32_t* ids = ids_.data() + std::size_t(n.left) * kBucket;
      for (int i = 0; i < counts_[n.left]; ++i)
        if (d2[i] <= r2) heap_.push_back({d2[i], ids[i]});
      return;
    }
    withinIn(nearChild(n, q), rd, r2, q);
    visitFar(n, rd, q, r2, [&](std::uint32_t far, double farRd) { withinIn(far, farRd, r2, q); });
  }

  int d_;
  std::vector<double> splitCopy_;
  std::vector<double> splitPoint_;
  std::vector<Node> nodes_;
  std::vector<int> counts_;
  std::vector<std::uint32_t> ids_;
  std::vector<double> points_;  // per bucket: kBucket values of coordinate 0, then 1, ...
  int maxDepth_ = 0;
  std::size_t rebuiltAt_ = 1;
  mutable std::vector<double> off_;
  mutable std::vector<Candidate> heap_;
  mutable std::size_t k_ = 0;
};

constexpr int kMaxFixedBucketDimension = 16;

template <int Dim>
std::unique_ptr<NearestNeighbors> makeFixedBucket(const ConnectivityGraph& graph) {
  if constexpr (Dim > kMaxFixedBucketDimension) {
    return std::make_unique<BucketKdTree<0>>(graph);
  } else {
    if (graph.dimension() == Dim) return std::make_unique<BucketKdTree<Dim>>(graph);
    return makeFixedBucket<Dim + 1>(graph);
  }
}

}  // namespace

std::unique_ptr<NearestNeighbors> makeBucketKdTreeNearestNeighbors(const ConnectivityGraph& graph) {
  return makeFixedBucket<1>(graph);
}

}  // namespace lesplan
