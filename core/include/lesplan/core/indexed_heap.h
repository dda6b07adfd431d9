#pragma once
/// @file indexed_heap.h
/// A binary min-heap over vertex ids with O(log n) insert, re-key and removal by id.

#include <cstdint>
#include <functional>
#include <vector>

#include "lesplan/core/types.h"

namespace lesplan {

/// Binary min-heap of vertex ids ordered by Key (operator< of Compare). Each id is in the heap at
/// most once; position lookups are O(1) through a per-vertex array. slot(i) exposes the heap's
/// array (slot 0 is the minimum) for samplers that choose among the first slots (Relevant Region).
/// Reference: Arslan & Tsiotras 2013 (RRT# needs a true min-priority queue with re-keying).
template <class Key, class Compare = std::less<Key>>
class IndexedMinHeap {
 public:
  [[nodiscard]] bool empty() const { return heap_.empty(); }
  [[nodiscard]] std::size_t size() const { return heap_.size(); }
  [[nodiscard]] bool contains(VertexId v) const {
    return v.value() < position_.size() && position_[v.value()] != kAbsent;
  }
  [[nodiscard]] VertexId top() const { return heap_.front().id; }
  [[nodiscard]] const Key& topKey() const { return heap_.front().key; }
  [[nodiscard]] VertexId slot(std::size_t i) const { return heap_[i].id; }
  [[nodiscard]] const Key& key(VertexId v) const { return heap_[position_[v.value()]].key; }

  /// Inserts v, or changes its key when it is already present.
  void insertOrUpdate(VertexId v, const Key& key) {
    if (v.value() >= position_.size()) position_.resize(v.value() + 1, kAbsent);
    std::uint32_t& pos = position_[v.value()];
    if (pos == kAbsent) {
      pos = static_cast<std::uint32_t>(heap_.size());
      heap_.push_back({v, key});
      siftUp(pos);
      return;
    }
    const bool decreased = less_(key, heap_[pos].key);
    heap_[pos].key = key;
    if (decreased) {
      siftUp(pos);
    } else {
      siftDown(pos);
    }
  }
  /// Removes v if present.
  void remove(VertexId v) {
    if (!contains(v)) return;
    const std::uint32_t pos = position_[v.value()];
    position_[v.value()] = kAbsent;
    const std::uint32_t last = static_cast<std::uint32_t>(heap_.size() - 1);
    if (pos != last) {
      const VertexId moved = heap_[last].id;
      place(pos, heap_[last]);
      heap_.pop_back();
      siftUp(pos);
      siftDown(position_[moved.value()]);
    } else {
      heap_.pop_back();
    }
  }
  /// Removes and returns the minimum. Precondition: !empty().
  VertexId pop() {
    const VertexId v = heap_.front().id;
    remove(v);
    return v;
  }
  void clear() {
    for (const Node& n : heap_) position_[n.id.value()] = kAbsent;
    heap_.clear();
  }

 private:
  static constexpr std::uint32_t kAbsent = 0xffffffffu;
  struct Node {
    VertexId id;
    Key key;
  };
  void place(std::uint32_t pos, const Node& n) {
    heap_[pos] = n;
    position_[n.id.value()] = pos;
  }
  void siftUp(std::uint32_t pos) {
    const Node n = heap_[pos];
    while (pos > 0) {
      const std::uint32_t parent = (pos - 1) / 2;
      if (!less_(n.key, heap_[parent].key)) break;
      place(pos, heap_[parent]);
      pos = parent;
    }
    place(pos, n);
  }
  void siftDown(std::uint32_t pos) {
    const Node n = heap_[pos];
    const std::uint32_t size = static_cast<std::uint32_t>(heap_.size());
    for (;;) {
      std::uint32_t child = 2 * pos + 1;
      if (child >= size) break;
      if (child + 1 < size && less_(heap_[child + 1].key, heap_[child].key)) ++child;
      if (!less_(heap_[child].key, n.key)) break;
      place(pos, heap_[child]);
      pos = child;
    }
    place(pos, n);
  }

  std::vector<Node> heap_;
  std::vector<std::uint32_t> position_;
  Compare less_;
};

}  // namespace lesplan
