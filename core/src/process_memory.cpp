#include "lesplan/core/process_memory.h"

#include <cstdlib>  // defines __GLIBC__ with glibc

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

}  // namespace lesplan
