#pragma once
/// @file process_memory.h
/// How the process keeps the memory it frees.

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

}  // namespace lesplan
