#pragma once
/// @file process_clock.h
/// The wall time of this process since it started, for `lesplan plan`'s process_seconds: what a
/// caller of the program waits for, start-up (the dynamic loader mapping and relocating the
/// libraries, static initialisers) included.

namespace lesplan::cli {

/// A point in the process's life: the monotonic clock, and the task's time on a CPU plus time
/// waiting for one since the process was created (/proc/self/schedstat; 0 without it), in ns.
struct ProcessStart {
  long long clockNs = -1;
  long long taskNs = 0;
};

/// The present point. System calls only: the launcher calls it from a .preinit_array function,
/// before every library's initialiser (launcher.cpp).
[[nodiscard]] ProcessStart processStartNow();

/// The point processSeconds() counts from (the launcher's); without it, the first call's.
void setProcessStart(const ProcessStart& start);

/// Seconds of wall time since the process was created: the task's CPU and run-queue time up to
/// the start point (which stands in for the wall time of exec and the dynamic loader; time the
/// task slept then, rare, is missed), plus the monotonic clock since.
[[nodiscard]] double processSeconds();

}  // namespace lesplan::cli
