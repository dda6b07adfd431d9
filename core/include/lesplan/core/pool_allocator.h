#pragma once
/// @file pool_allocator.h
/// A size-class pool allocator for the graph's per-vertex adjacency arrays.

#include <cstddef>
#include <new>

namespace lesplan::detail {

/// Thread-local pool of power-of-two blocks (16 B .. 64 KiB) carved from 2 MiB chunks; freed blocks
/// go to per-class free lists and are reused. A growing graph's per-vertex adjacency then costs no
/// call to the system allocator in steady state beyond one chunk per 2 MiB of adjacency. Larger
/// blocks go to ::operator new. Contract: a block is freed on the thread that allocated it (a graph
/// is built and destroyed on one thread, as planners are); chunks are returned at thread exit once
/// every block of the thread is free.
class BlockPool final {
 public:
  static void* allocate(std::size_t bytes);
  static void deallocate(void* p, std::size_t bytes) noexcept;
};

/// Stateless std allocator over BlockPool.
template <class T>
struct PoolAllocator {
  using value_type = T;
  PoolAllocator() noexcept = default;
  template <class U>
  PoolAllocator(const PoolAllocator<U>&) noexcept {}
  T* allocate(std::size_t n) { return static_cast<T*>(BlockPool::allocate(n * sizeof(T))); }
  void deallocate(T* p, std::size_t n) noexcept { BlockPool::deallocate(p, n * sizeof(T)); }
  template <class U>
  bool operator==(const PoolAllocator<U>&) const noexcept {
    return true;
  }
};

}  // namespace lesplan::detail
