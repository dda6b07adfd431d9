// The `spheres` kernel on 8 float32 lanes (AVX2 and FMA). This file is compiled with -mavx2
// -mfma; everything it defines is internal except avx2Kernel(), which callers reach only after
// hasAvx2Fma().
#include <immintrin.h>

#include "sphere_kernel.h"

namespace lesplan::spheres {
namespace {

using V = float __attribute__((vector_size(32), aligned(32)));
using I = int __attribute__((vector_size(32), aligned(32)));
constexpr int kW = 8;
static_assert(kW == kLanes);

inline V splat(float x) { return (V)_mm256_set1_ps(x); }
inline V loadLanes(const float* p) { return (V)_mm256_loadu_ps(p); }
inline void storeLanes(float* p, V v) { _mm256_storeu_ps(p, (__m256)v); }
inline V vmin(V a, V b) { return (V)_mm256_min_ps((__m256)a, (__m256)b); }
inline V vmax(V a, V b) { return (V)_mm256_max_ps((__m256)a, (__m256)b); }
inline V vabs(V a) { return (V)_mm256_andnot_ps(_mm256_set1_ps(-0.0f), (__m256)a); }
inline V vsqrt(V a) { return (V)_mm256_sqrt_ps((__m256)a); }
inline V roundNearest(V a) {
  return (V)_mm256_round_ps((__m256)a, _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC);
}
inline I quadrant(V j) { return (I)_mm256_cvtps_epi32((__m256)j); }
inline bool anyLane(I mask) { return _mm256_movemask_ps((__m256)mask) != 0; }
inline V gatherLanes(const float* base, const int* indices) {
  return (V)_mm256_i32gather_ps(base, _mm256_loadu_si256(reinterpret_cast<const __m256i*>(indices)),
                                4);
}
/// Lane k: x[variable[k]] as float (variable[k] < n), from x's doubles in registers: each
/// chunk of eight converted and permuted, the lanes whose variable it holds kept.
inline V variableLanes(const double* x, int n, const int* variable) {
  const __m256i index = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(variable));
  const __m256i upTo4 = _mm256_setr_epi64x(0, 1, 2, 3);
  __m256 out = _mm256_setzero_ps();
  for (int c = 0; 8 * c < n; ++c) {
    const int left = n - 8 * c;
    const __m256i low = _mm256_cmpgt_epi64(_mm256_set1_epi64x(left), upTo4);
    const __m256i high = _mm256_cmpgt_epi64(_mm256_set1_epi64x(left - 4), upTo4);
    const __m128 a = _mm256_cvtpd_ps(_mm256_maskload_pd(x + 8 * c, low));
    const __m128 b = _mm256_cvtpd_ps(_mm256_maskload_pd(x + 8 * c + 4, high));
    const __m256 chunk = _mm256_insertf128_ps(_mm256_castps128_ps256(a), b, 1);
    const __m256i mine = _mm256_cmpeq_epi32(_mm256_srli_epi32(index, 3), _mm256_set1_epi32(c));
    out = _mm256_blendv_ps(out, _mm256_permutevar8x32_ps(chunk, index), _mm256_castsi256_ps(mine));
  }
  return (V)out;
}
inline unsigned laneBits(I mask) { return static_cast<unsigned>(_mm256_movemask_ps((__m256)mask)); }
inline float laneMin(V a) {
  const __m128 m =
      _mm_min_ps(_mm256_castps256_ps128((__m256)a), _mm256_extractf128_ps((__m256)a, 1));
  const __m128 n = _mm_min_ps(m, _mm_movehl_ps(m, m));
  return _mm_cvtss_f32(_mm_min_ss(n, _mm_shuffle_ps(n, n, 1)));
}
inline float laneMax(V a) {
  const __m128 m =
      _mm_max_ps(_mm256_castps256_ps128((__m256)a), _mm256_extractf128_ps((__m256)a, 1));
  const __m128 n = _mm_max_ps(m, _mm_movehl_ps(m, m));
  return _mm_cvtss_f32(_mm_max_ss(n, _mm_shuffle_ps(n, n, 1)));
}

#include "sphere_kernel_impl.h"

bool collides(const RobotView& robot, const WorldView& world, const float* q, int lanes,
              float* scratch) {
  return collidesLanes(robot, world, q, lanes, scratch);
}

unsigned screen(const RobotView& robot, const WorldView& world, const float* q,
                const Growth& growth, float* scratch) {
  return screenLanes(robot, world, q, growth, scratch);
}

bool collidesOne(const RobotView& robot, const WorldView& world, const double* x, float* scratch) {
  return collidesOneConfiguration(robot, world, x, scratch);
}

void bodyPoses(const RobotView& robot, const float* q, int lane, float* scratch, float* poses) {
  bodyPosesLane(robot, q, lane, scratch, poses);
}

}  // namespace

const Kernel& avx2Kernel() {
  static const Kernel kernel{"avx2", &collides, &screen, &collidesOne, &bodyPoses};
  return kernel;
}

}  // namespace lesplan::spheres
