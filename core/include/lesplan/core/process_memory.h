#pragma once
/// @file process_memory.h
/// How the process keeps the memory it frees.

#include <cstddef>

namespace lesplan {

/// Makes the C library keep freed memory for the process's own later use instead of returning
/// it to the system: glibc's malloc otherwise trims the top of its heaps after each planner's
/// teardown and serves blocks of 128 KiB and more by fresh mmaps, so that every planner built
/// after another was destroyed (a bench trial, the next problem of a set) faults its working
/// memory in again, page by page, inside its timed run (BENCHMARKS.md, "Where the first
/// solution's microseconds go": 5x the time to a first solution on the Panda problem sets).
/// Sets M_TRIM_THRESHOLD and M_MMAP_THRESHOLD to 1 GiB and M_TOP_PAD to 64 MiB (mallopt(3));
/// memory is still freed at exit. A no-op with other C libraries. Call once, at process start,
/// before threads are started (the command-line tool and the benchmarks do).
void retainFreedMemory();

/// The heap a thread warms before its first timed run (prefaultHeap()): 32 MiB.
inline constexpr std::size_t kPrefaultBytes = std::size_t{32} << 20;

/// Allocates `bytes` from the calling thread's heap in blocks of 1 MiB, writes one byte of each
/// page and frees them, so that the kernel has mapped them when the thread's later allocations
/// reuse them (with retainFreedMemory(), the allocator keeps them). Memory the kernel has not
/// mapped yet costs a page fault on first touch, several microseconds on virtual machines: a
/// bench trial that followed one which used little memory (a refining pipeline's 200 iterations)
/// paid them inside its timed run, one after a big graph did not, so that the time to a first
/// solution depended on the trial before (BENCHMARKS.md, "lesplan against VAMP"). With glibc
/// each thread allocates from an arena of its own, so each worker calls this once, before its
/// first trial. Costs about 8k page faults once.
void prefaultHeap(std::size_t bytes = kPrefaultBytes);

}  // namespace lesplan
