#include "lesplan/core/deadline.h"

#include <algorithm>

#include "lesplan/core/types.h"

namespace lesplan {

using Clock = std::chrono::steady_clock;

Deadline Deadline::after(double seconds) {
  Deadline d;
  if (seconds == kInfinity) return d;
  d.never_ = false;
  if (!(seconds > 0.0)) {
    d.at_ = Clock::time_point::min();
    return d;
  }
  d.at_ = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                             std::chrono::duration<double>(std::min(seconds, 1e9)));
  return d;
}

bool Deadline::expired() const { return !never_ && Clock::now() >= at_; }

}  // namespace lesplan
