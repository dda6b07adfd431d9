#include "lesplan/core/pool_allocator.h"

#include <bit>
#include <cstdint>
#include <cstdlib>
#include <vector>

namespace lesplan::detail {
namespace {

constexpr std::size_t kMinBlock = 16;
constexpr std::size_t kMaxBlock = 64 * 1024;
constexpr int kClasses = 13;  // 16 B .. 64 KiB
/// Chunks are 2 MiB and 2 MiB-aligned, in ordinary pages. They are not hinted as transparent huge
/// pages (MADV_HUGEPAGE): in a virtual machine whose memory the host backs on first touch, a huge
/// page's first fault costs the host's faults for all of its 2 MiB at once, and a growing graph
/// then spent up to half of a planning run in the kernel (BENCHMARKS.md, "The block pool's pages").
constexpr std::size_t kChunk = std::size_t{1} << 21;

void* newChunk() {
  void* p = std::aligned_alloc(kChunk, kChunk);
  if (p == nullptr) throw std::bad_alloc();
  return p;
}

struct FreeBlock {
  FreeBlock* next;
};

struct ThreadPool {
  FreeBlock* free[kClasses] = {};
  char* cursor = nullptr;
  char* end = nullptr;
  std::vector<void*> chunks;
  std::int64_t live = 0;  // blocks handed out and not yet returned

  ~ThreadPool() {
    if (live != 0) return;  // blocks still in use elsewhere: keep the chunks (see the contract)
    for (void* c : chunks) std::free(c);
  }
};

thread_local ThreadPool pool;

int sizeClass(std::size_t bytes) {
  const std::size_t size = std::bit_ceil(bytes < kMinBlock ? kMinBlock : bytes);
  return std::countr_zero(size) - std::countr_zero(kMinBlock);
}

}  // namespace

void* BlockPool::allocate(std::size_t bytes) {
  if (bytes > kMaxBlock) return ::operator new(bytes);
  const int c = sizeClass(bytes);
  ++pool.live;
  if (FreeBlock* b = pool.free[c]) {
    pool.free[c] = b->next;
    return b;
  }
  const std::size_t size = kMinBlock << c;
  if (static_cast<std::size_t>(pool.end - pool.cursor) < size) {
    pool.cursor = static_cast<char*>(newChunk());
    pool.end = pool.cursor + kChunk;
    pool.chunks.push_back(pool.cursor);
  }
  void* p = pool.cursor;
  pool.cursor += size;
  return p;
}

void BlockPool::deallocate(void* p, std::size_t bytes) noexcept {
  if (p == nullptr) return;
  if (bytes > kMaxBlock) {
    ::operator delete(p);
    return;
  }
  const int c = sizeClass(bytes);
  --pool.live;
  auto* b = static_cast<FreeBlock*>(p);
  b->next = pool.free[c];
  pool.free[c] = b;
}

}  // namespace lesplan::detail
