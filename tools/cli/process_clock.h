#pragma once
/// @file process_clock.h
/// The wall time of this process since it started, for `lesplan plan`'s process_seconds: what a
/// caller of the program waits for, start-up (the dynamic loader mapping and relocating the
/// libraries, static initialisers) included.

namespace lesplan::cli {

/// Seconds of wall time since the process was created. Before the program's first code ran (a
/// .preinit_array function, which runs before every library's initialiser) the kernel's
/// accounting of the task's time on a CPU and waiting for one (/proc/self/schedstat) stands in
/// for the wall time; from there on it is the monotonic clock. Time the task slept before that
/// point (rare: reading libraries that are not in the page cache) is not counted. Without
/// /proc/self/schedstat it counts from the .preinit_array function only.
[[nodiscard]] double processSeconds();

}  // namespace lesplan::cli
