// prefaultHeap(): memory a thread warmed once is reused without page faults. Counted with the
// thread's own minor-fault counter (getrusage RUSAGE_THREAD), not timed. Its own test binary,
// so that the thread below starts on an arena no other test used.
#include "lesplan/core/process_memory.h"

#include <gtest/gtest.h>
#include <sys/resource.h>

#include <cstdlib>
#include <thread>
#include <vector>

#include "test_budget.h"

namespace lesplan {
namespace {

constexpr std::size_t kMiB = std::size_t{1} << 20;

long threadMinorFaults() {
  rusage u{};
  getrusage(RUSAGE_THREAD, &u);
  return u.ru_minflt;
}

/// Minor faults of allocating `mib` blocks of 1 MiB and writing every page of them; the blocks
/// are appended to `held`.
long faultsOfTouching(std::size_t mib, std::vector<void*>& held) {
  const long before = threadMinorFaults();
  for (std::size_t b = 0; b < mib; ++b) {
    auto* block = static_cast<volatile char*>(std::malloc(kMiB));
    for (std::size_t i = 0; i < kMiB; i += 4096) block[i] = 1;
    held.push_back(const_cast<char*>(block));
  }
  return threadMinorFaults() - before;
}

TEST(ProcessMemory, PrefaultedMemoryIsReusedWithoutPageFaults) {
#if !defined(__GLIBC__)
  GTEST_SKIP() << "prefaultHeap() relies on glibc's malloc keeping freed memory";
#else
  if (testing::kSanitizedBuild) GTEST_SKIP() << "the sanitizers' allocator keeps no arenas";
  retainFreedMemory();
  long warm = -1, fresh = -1;
  std::thread([&] {
    prefaultHeap(16 * kMiB);
    std::vector<void*> held;
    warm = faultsOfTouching(8, held);    // within the prefaulted 16 MiB
    fresh = faultsOfTouching(24, held);  // 8 MiB more of it, then 16 MiB beyond it
    for (void* p : held) std::free(p);
  }).join();
  // 8 MiB is 2048 pages: a handful of faults (the allocator's own bookkeeping) is all that is
  // left; fresh memory faults once a page (16 MiB: 4096).
  EXPECT_LT(warm, 64);
  EXPECT_GT(fresh, 3500);
#endif
}

}  // namespace
}  // namespace lesplan
