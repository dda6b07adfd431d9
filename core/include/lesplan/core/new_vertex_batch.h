#pragma once
/// @file new_vertex_batch.h
/// The vertices one growth call adds, with their edges, in buffers reused across calls.

#include <cstddef>
#include <span>
#include <vector>

#include "lesplan/core/graph_context.h"

namespace lesplan {

/// What a growth module returns from one extend(): any number of new vertices, each with the
/// edges added to it. Edges go to one flat buffer; the NewVertex spans into it are built by
/// finish(), once the call has added everything (the buffer may move while it grows). Buffers
/// keep their capacity across clear(): no allocation in steady state.
class NewVertexBatch final {
 public:
  void clear() {
    edges_.clear();
    entries_.clear();
    vertices_.clear();
  }
  /// Starts the record of new vertex `id`, steered from `from`; the next addEdge() calls are its.
  void beginVertex(VertexId id, VertexId from) { entries_.push_back({id, from, edges_.size()}); }
  /// An edge of the vertex begun last. Precondition: beginVertex() was called since clear().
  void addEdge(VertexId other, double cost) { edges_.push_back({other, cost}); }
  [[nodiscard]] std::size_t size() const { return entries_.size(); }

  /// The vertices recorded since clear(), in order; valid until the next change of the batch.
  std::span<const NewVertex> finish() {
    vertices_.clear();
    for (std::size_t i = 0; i < entries_.size(); ++i) {
      const std::size_t end = i + 1 < entries_.size() ? entries_[i + 1].begin : edges_.size();
      const std::span<const NearEdge> near(edges_.data() + entries_[i].begin,
                                           end - entries_[i].begin);
      vertices_.push_back(NewVertex{entries_[i].id, entries_[i].from, near});
    }
    return vertices_;
  }

 private:
  struct Entry {
    VertexId id;
    VertexId from;
    std::size_t begin;
  };
  std::vector<NearEdge> edges_;
  std::vector<Entry> entries_;
  std::vector<NewVertex> vertices_;
};

}  // namespace lesplan
