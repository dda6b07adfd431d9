#pragma once
/// @file progress_display.h
/// The progress output of `lesplan bench` on stderr.

#include <atomic>
#include <chrono>
#include <cstddef>

#include "bench_lib/bench_task.h"
#include "bench_lib/experiment_config.h"

namespace lesplan::bench {

/// The progress display: a bar with ETA on a terminal (redrawn by trialDone() and tick()), one
/// plain line per finished trial otherwise; nothing when quiet. The bar says so while
/// `interrupts` (which must outlive the display) is positive.
class ProgressDisplay final {
 public:
  ProgressDisplay(std::size_t total, bool quiet, const std::atomic<int>& interrupts);

  /// Counts one finished trial and shows it.
  void trialDone(const ExperimentConfig& c, const BenchTask& task, const TrialResult& r);
  /// Counts one trial out of the total: another process stored it.
  void notRun();
  /// Redraws the bar (elapsed time, ETA) on a terminal.
  void tick();
  /// Ends the bar's line on a terminal.
  void finish();
  /// Seconds since construction.
  [[nodiscard]] double elapsed() const;

 private:
  [[nodiscard]] double etaSeconds() const;
  void draw();

  std::size_t total_;
  std::size_t done_ = 0;
  bool quiet_;
  bool tty_;
  const std::atomic<int>& interrupts_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace lesplan::bench
