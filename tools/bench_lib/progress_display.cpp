#include "bench_lib/progress_display.h"

#include <unistd.h>

#include <cstdio>
#include <string>

namespace lesplan::bench {
namespace {

/// "1h05m" from an hour on, "4m07s" below.
std::string formatDuration(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  char buf[32];
  if (s >= 3600) {
    std::snprintf(buf, sizeof buf, "%ldh%02ldm", s / 3600, (s / 60) % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%ldm%02lds", s / 60, s % 60);
  }
  return buf;
}

}  // namespace

ProgressDisplay::ProgressDisplay(std::size_t total, bool quiet, const std::atomic<int>& interrupts)
    : total_(total),
      quiet_(quiet),
      tty_(isatty(STDERR_FILENO) == 1),
      interrupts_(interrupts),
      start_(std::chrono::steady_clock::now()) {}

void ProgressDisplay::trialDone(const ExperimentConfig& c, const BenchTask& task,
                                const TrialResult& r) {
  ++done_;
  if (quiet_) return;
  if (tty_) return draw();
  const double eta = etaSeconds();
  std::fprintf(stderr,
               "[%zu/%zu] %s %s trial %d (seed %llu): %s, cost %.6g, first solution "
               "%.3g s, %llu iterations; ETA %s\n",
               done_, total_, c.environments[task.environment].name.c_str(),
               c.pipelines[task.pipeline].name.c_str(), task.trial,
               static_cast<unsigned long long>(r.seed),
               statusEnumDescriptions()[static_cast<std::size_t>(r.status)].c_str(),
               r.stats.bestCost, r.stats.firstSolutionTime,
               static_cast<unsigned long long>(r.stats.iterations), formatDuration(eta).c_str());
}

void ProgressDisplay::notRun() {
  if (total_ > done_) --total_;
}

void ProgressDisplay::tick() {
  if (!quiet_ && tty_) draw();
}

void ProgressDisplay::finish() {
  if (!quiet_ && tty_) std::fprintf(stderr, "\n");
}

double ProgressDisplay::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

double ProgressDisplay::etaSeconds() const {
  if (done_ == 0) return 0.0;
  return elapsed() / static_cast<double>(done_) * static_cast<double>(total_ - done_);
}

void ProgressDisplay::draw() {
  const int width = 40;
  const int filled = total_ ? static_cast<int>(width * done_ / total_) : width;
  std::string bar(static_cast<std::size_t>(filled), '#');
  bar.resize(width, '.');
  std::fprintf(stderr, "\r[%s] %zu/%zu trials  elapsed %s  ETA %s%s ", bar.c_str(), done_, total_,
               formatDuration(elapsed()).c_str(),
               done_ ? formatDuration(etaSeconds()).c_str() : "?",
               interrupts_.load() ? "  (interrupted: finishing running trials)" : "");
  std::fflush(stderr);
}

}  // namespace lesplan::bench
