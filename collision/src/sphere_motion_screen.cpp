#include "sphere_motion_screen.h"

#include <algorithm>
#include <cmath>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace lesplan::spheres {

void MotionScreen::prepare(const Kernel& kernel, const RobotView& robot, const WorldView& world,
                           int dof, const std::vector<double>& travel,
                           const std::vector<float>& worldAabbs) {
  kernel_ = &kernel;
  robot_ = &robot;
  world_ = &world;
  dof_ = dof;
  q_.assign(static_cast<std::size_t>(std::max(1, dof_)), LaneBlock{});
  step_.assign(q_.size(), 0.0);
  rates_ = SphereMotionRates(robot, dof_, travel);
  double extent = 0.0;
  for (const float x : worldAabbs) extent = std::max(extent, std::abs(double(x)));
  screenMargin_ = static_cast<float>(kScreenMargin + kScreenRelativeMargin *
                                                         (extent + std::min(rates_.reach(), 1e4)));
  absDelta_.assign(q_.size(), 0.0);
  queue_.reserve(kQueueReserve);
  // Speeds of the links, then of the pairs (one slot even without pairs).
  speed_.assign(static_cast<std::size_t>(rates_.numLinks() + std::max(1, rates_.numPairs())), 0.0f);
}

bool MotionScreen::valid(ConstStateRef a, ConstStateRef b, long n, const Deadline& deadline,
                         std::uint64_t& checked, float* scratch) {
  checked = 0;
  for (int v = 0; v < dof_; ++v) {
    const double delta = b[v] - a[v];
    absDelta_[v] = std::abs(delta);
    step_[v] = delta / static_cast<double>(n);
  }
  if (n >= kLanes && probeCollides(a, n, checked, scratch)) return false;
  rates_.speeds(absDelta_.data(), speed_.data());
  Growth growth{speed_.data(), speed_.data() + rates_.numLinks(), half_.f, laneMargin_.f};
  queue_.clear();
  queue_.push_back({1, n});
  std::size_t head = 0;
  const bool polling = !deadline.isNever();
  int untilPoll = kDeadlinePollBatches;
  Stretch lane[kLanes];
  while (head < queue_.size()) {
    if (polling && --untilPoll == 0) {
      if (deadline.expired()) return false;
      untilPoll = kDeadlinePollBatches;
    }
    const int lanes = takeBatch(head, lane);
    // A single state that collides ends the motion, so the kernel may stop at it.
    growth.stopLanes = fillBatch(a, n, lane, lanes);
    checked += static_cast<std::uint64_t>(lanes);
    unsigned bits = kernel_->screen(*robot_, *world_, q_.front().f, growth, scratch);
    for (bits &= (1u << lanes) - 1u; bits != 0; bits &= bits - 1) {
      const Stretch& s = lane[__builtin_ctz(bits)];
      if (s.lo == s.hi) return false;  // a state collides
      const long mid = s.lo + (s.hi - s.lo) / 2;
      queue_.push_back({s.lo, mid});
      queue_.push_back({mid + 1, s.hi});
    }
    if (head > 256 && 2 * head > queue_.size()) {
      queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(head));
      head = 0;
    }
  }
  return true;
}

/// Whether one of kLanes states spread evenly over the motion, the last b, collides (checked
/// exactly, as single states, up to the first hit): most motions that collide do so at one of
/// them (VAMP's rake), and are then refused by one kernel call instead of a descent through
/// stretches.
bool MotionScreen::probeCollides(ConstStateRef a, long n, std::uint64_t& checked, float* scratch) {
  double state[kLanes];  // as fillBatch's middles of single states, without their growths
  for (int k = 0; k < kLanes; ++k) {
    state[k] = static_cast<double>((static_cast<long>(k) + 1) * n / kLanes);
  }
  fillLanes(a, state);
  checked += kLanes;
  return kernel_->collides(*robot_, *world_, q_.front().f, kLanes, scratch);
}

/// Up to kLanes stretches from the queue's head; while lanes are left, the widest of them is
/// halved. Returns how many.
int MotionScreen::takeBatch(std::size_t& head, Stretch* lane) {
  int count = 0;
  while (count < kLanes && head < queue_.size()) lane[count++] = queue_[head++];
  while (count < kLanes) {
    int widest = 0;
    for (int k = 1; k < count; ++k) {
      if (lane[k].hi - lane[k].lo > lane[widest].hi - lane[widest].lo) widest = k;
    }
    const Stretch s = lane[widest];
    if (s.hi == s.lo) break;
    const long mid = s.lo + (s.hi - s.lo) / 2;
    lane[widest] = {s.lo, mid};
    lane[count++] = {mid + 1, s.hi};
  }
  return count;
}

/// The lanes' configurations (each stretch's middle) and the half-widths (in t) and margins
/// of their growths (0 for a single state). Lanes beyond `lanes` repeat the first. Returns the
/// lane bits of the single states among the first `lanes`.
unsigned MotionScreen::fillBatch(ConstStateRef a, long n, const Stretch* lane, int lanes) {
  double middle[kLanes];
  unsigned single = 0;
  for (int k = 0; k < lanes; ++k) single |= lane[k].lo == lane[k].hi ? 1u << k : 0u;
  for (int k = 0; k < kLanes; ++k) {
    const Stretch& s = lane[k < lanes ? k : 0];
    middle[k] = 0.5 * static_cast<double>(s.lo + s.hi);
    half_.f[k] =
        static_cast<float>(0.5 * static_cast<double>(s.hi - s.lo) / static_cast<double>(n));
    laneMargin_.f[k] = s.hi == s.lo ? 0.0f : screenMargin_;
  }
  fillLanes(a, middle);
  return single;
}

/// The lanes' configurations a + t_k (b - a), t_k = middle[k] / n.
void MotionScreen::fillLanes(ConstStateRef a, const double* middle) {
#if defined(__SSE2__)
  // The same products, sums and roundings as below, two lanes per instruction.
  static_assert(kLanes % 4 == 0);
  __m128d m[kLanes / 2];
  for (int j = 0; j < kLanes / 2; ++j) m[j] = _mm_loadu_pd(middle + 2 * j);
  for (int v = 0; v < dof_; ++v) {
    const __m128d from = _mm_set1_pd(a[v]), step = _mm_set1_pd(step_[v]);
    float* out = q_[v].f;
    for (int j = 0; j < kLanes / 2; j += 2) {
      const __m128 lo = _mm_cvtpd_ps(_mm_add_pd(from, _mm_mul_pd(step, m[j])));
      const __m128 hi = _mm_cvtpd_ps(_mm_add_pd(from, _mm_mul_pd(step, m[j + 1])));
      _mm_store_ps(out + 2 * j, _mm_movelh_ps(lo, hi));
    }
  }
#else
  for (int v = 0; v < dof_; ++v) {
    const double from = a[v], step = step_[v];
    float* out = q_[v].f;
    for (int k = 0; k < kLanes; ++k) out[k] = static_cast<float>(from + step * middle[k]);
  }
#endif
}

const float* MotionScreen::speeds(ConstStateRef a, ConstStateRef b) {
  for (int v = 0; v < dof_; ++v) absDelta_[v] = std::abs(b[v] - a[v]);
  rates_.speeds(absDelta_.data(), speed_.data());
  return speed_.data();
}

}  // namespace lesplan::spheres
