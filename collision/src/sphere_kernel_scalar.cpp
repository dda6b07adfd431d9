// The `spheres` kernel on one float32 lane, for CPUs without AVX2: the same source as the AVX2
// kernel (sphere_kernel_impl.h), run lane by lane.
#include <cmath>
#include <cstdint>

#include "sphere_kernel.h"

namespace lesplan::spheres {
namespace {

using V = float;
constexpr int kW = 1;

inline V splat(float x) { return x; }
inline V loadLanes(const float* p) { return *p; }
inline void storeLanes(float* p, V v) { *p = v; }
inline V vmin(V a, V b) { return b < a ? b : a; }
inline V vmax(V a, V b) { return a < b ? b : a; }
inline V vabs(V a) { return std::fabs(a); }
inline V vsqrt(V a) { return std::sqrt(a); }
inline V roundNearest(V a) { return std::nearbyint(a); }
inline int quadrant(V j) { return static_cast<int>(j); }
inline bool anyLane(bool mask) { return mask; }
inline unsigned laneBits(bool mask) { return mask ? 1u : 0u; }
inline V gatherLanes(const float* base, const int* indices) { return base[indices[0]]; }
inline V variableLanes(const double* x, int, const int* variable) {
  return static_cast<float>(x[variable[0]]);
}
inline float laneMin(V a) { return a; }
inline float laneMax(V a) { return a; }

#include "sphere_kernel_impl.h"

bool collides(const RobotView& robot, const WorldView& world, const float* q, int lanes,
              float* scratch) {
  for (int k = 0; k < lanes; ++k) {
    if (collidesLanes(robot, world, q + k, 1, scratch)) return true;
  }
  return false;
}

unsigned screen(const RobotView& robot, const WorldView& world, const float* q,
                const Growth& growth, float* scratch) {
  unsigned bits = 0;
  for (int k = 0; k < kLanes; ++k) {
    const unsigned stop = (growth.stopLanes >> k) & 1u;
    const Growth lane{growth.linkSpeed, growth.pairSpeed, growth.half + k, growth.margin + k, stop};
    const unsigned hit = screenLanes(robot, world, q + k, lane, scratch);
    bits |= hit << k;
    if ((hit & stop) != 0) break;
  }
  return bits;
}

bool collidesOne(const RobotView& robot, const WorldView& world, const double* x, float* scratch) {
  return collidesOneConfiguration(robot, world, x, scratch);
}

void bodyPoses(const RobotView& robot, const float* q, int lane, float* scratch, float* poses) {
  bodyPosesLane(robot, q + lane, 0, scratch, poses);
}

}  // namespace

const Kernel& scalarKernel() {
  static const Kernel kernel{"scalar", &collides, &screen, &collidesOne, &bodyPoses};
  return kernel;
}

bool hasAvx2Fma() {
  static const bool has = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return has;
}

std::int64_t scratchFloats(const RobotView& robot) {
  // Batch layout: pose 12 lane-vectors per body; centres and bounds: 3 each; ready flags: one
  // float per link. Sized for the widest kernel (kLanes floats per vector).
  const std::int64_t vectors =
      12LL * robot.numBodies + 3LL * robot.linkBegin[robot.numLinks] + 3LL * robot.numLinks;
  const std::int64_t lanes = vectors * kLanes + robot.numLinks + kLanes;
  // One-configuration layout: 3 * kLanes centres per block, a pose of four four-float columns
  // per body, 4 per link, sines and cosines of the padded bodies, ready flags.
  const std::int64_t padded = (robot.numBodies + kLanes - 1) / kLanes * kLanes;
  const std::int64_t one = 3LL * kLanes * robot.linkBlock[robot.numLinks] + 16LL * robot.numBodies +
                           5LL * robot.numLinks + 2 * padded + kLanes;
  return lanes > one ? lanes : one;
}

}  // namespace lesplan::spheres
