// The nanoflann-backed nearest-neighbour structure. nanoflann is used only in this file.
#include <algorithm>
#include <nanoflann.hpp>

#include "lesplan/core/nearest_neighbors.h"

namespace lesplan {
namespace {

/// nanoflann's dataset interface over the graph's contiguous state storage.
struct GraphDataset {
  const ConnectivityGraph* graph;
  const std::size_t* count;
  [[nodiscard]] std::size_t kdtree_get_point_count() const { return *count; }
  [[nodiscard]] double kdtree_get_pt(std::size_t idx, std::size_t dim) const {
    return graph->stateData()[idx * static_cast<std::size_t>(graph->dimension()) + dim];
  }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

/// Dynamic k-d tree (logarithmic method: a forest of static trees rebuilt by doubling), so that
/// insertion is amortised O(log^2 n) and queries visit O(log n) trees. The dimension is a
/// template parameter for d <= kMaxFixedDimension: nanoflann then keeps its per-query distance
/// buffer in a std::array instead of allocating a std::vector in every sub-tree of every query.
template <int Dim>
class KdTreeNearestNeighbors final : public NearestNeighbors {
  using Tree =
      nanoflann::KDTreeSingleIndexDynamicAdaptor<nanoflann::L2_Simple_Adaptor<double, GraphDataset>,
                                                 GraphDataset, Dim, std::size_t>;

 public:
  explicit KdTreeNearestNeighbors(const ConnectivityGraph& graph)
      : NearestNeighbors(graph),
        dataset_{&graph, &count_},
        tree_(graph.dimension(), dataset_, nanoflann::KDTreeSingleIndexAdaptorParams(16)) {}

 protected:
  void doAdd(VertexId v) override {
    count_ = v.value() + 1;
    tree_.addPoints(v.value(), v.value());
  }
  VertexId doNearest(ConstStateRef x) const override {
    std::size_t index = 0;
    double d2 = 0.0;
    nanoflann::KNNResultSet<double, std::size_t> result(1);
    result.init(&index, &d2);
    tree_.findNeighbors(result, x.data(), nanoflann::SearchParams());
    return VertexId(static_cast<std::uint32_t>(index));
  }
  void doNearestK(ConstStateRef x, std::size_t k, std::vector<VertexId>& out) const override {
    indices_.resize(k);
    distances_.resize(k);
    nanoflann::KNNResultSet<double, std::size_t> result(k);
    result.init(indices_.data(), distances_.data());
    tree_.findNeighbors(result, x.data(), nanoflann::SearchParams());
    pairs_.clear();
    for (std::size_t i = 0; i < result.size(); ++i) pairs_.emplace_back(distances_[i], indices_[i]);
    emitSorted(out);
  }
  void doWithinRadius(ConstStateRef x, double radius, std::vector<VertexId>& out) const override {
    matches_.clear();
    // nanoflann compares squared distances; inflate by one ulp-ish so that boundary points
    // (distance == radius) are included as in the brute-force oracle.
    nanoflann::RadiusResultSet<double, std::size_t> result(radius * radius * (1.0 + 1e-12),
                                                           matches_);
    tree_.findNeighbors(result, x.data(), nanoflann::SearchParams(32, 0.0f, false));
    pairs_.clear();
    const double r2 = radius * radius;
    for (const auto& [idx, d2] : matches_) {
      if (d2 <= r2) pairs_.emplace_back(d2, idx);
    }
    emitSorted(out);
  }
  std::unique_ptr<NearestNeighbors> doMakeEmpty(const ConnectivityGraph& graph) const override {
    return makeKdTreeNearestNeighbors(graph);
  }

 private:
  void emitSorted(std::vector<VertexId>& out) const {
    std::sort(pairs_.begin(), pairs_.end());
    for (const auto& [d2, idx] : pairs_) out.push_back(VertexId(static_cast<std::uint32_t>(idx)));
  }

  std::size_t count_ = 0;
  GraphDataset dataset_;
  Tree tree_;
  mutable std::vector<std::size_t> indices_;
  mutable std::vector<double> distances_;
  mutable std::vector<std::pair<std::size_t, double>> matches_;
  mutable std::vector<std::pair<double, std::size_t>> pairs_;
};

constexpr int kMaxFixedDimension = 16;

template <int Dim>
std::unique_ptr<NearestNeighbors> makeFixed(const ConnectivityGraph& graph) {
  if constexpr (Dim > kMaxFixedDimension) {
    return std::make_unique<KdTreeNearestNeighbors<-1>>(graph);
  } else {
    if (graph.dimension() == Dim) return std::make_unique<KdTreeNearestNeighbors<Dim>>(graph);
    return makeFixed<Dim + 1>(graph);
  }
}

}  // namespace

std::unique_ptr<NearestNeighbors> makeKdTreeNearestNeighbors(const ConnectivityGraph& graph) {
  return makeFixed<1>(graph);
}

}  // namespace lesplan
