#include "lesplan/core/process_memory.h"

#include <cstdlib>  // defines __GLIBC__ with glibc
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace lesplan {

void retainFreedMemory() {
#if defined(__GLIBC__)
  constexpr int kGiB = 1 << 30;
  mallopt(M_TRIM_THRESHOLD, kGiB);
  mallopt(M_MMAP_THRESHOLD, kGiB);
  mallopt(M_TOP_PAD, 64 << 20);
#endif
}

void prefaultHeap(std::size_t bytes) {
  constexpr std::size_t kBlock = std::size_t{1} << 20, kPage = 4096;
  std::vector<void*> blocks;
  blocks.reserve(bytes / kBlock + 1);
  for (std::size_t done = 0; done < bytes; done += kBlock) {
    void* block = std::malloc(kBlock);
    if (block == nullptr) break;
    // Volatile writes: the compiler may not drop the allocation as unused.
    volatile char* bytesOf = static_cast<char*>(block);
    for (std::size_t i = 0; i < kBlock; i += kPage) bytesOf[i] = 0;
    blocks.push_back(block);
  }
  for (auto it = blocks.rbegin(); it != blocks.rend(); ++it) std::free(*it);
}

}  // namespace lesplan
