#include "lesplan/core/collision_checker.h"

#include <cmath>

namespace lesplan {

CollisionChecker::CollisionChecker(double resolution) : resolution_(resolution) {
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw Error("collision checker: resolution must be positive and finite, got " +
                std::to_string(resolution));
  }
}

bool CollisionChecker::doIsValidMotion(ConstStateRef a, ConstStateRef b) {
  const double length = (b - a).norm();
  const long n = std::max(1L, static_cast<long>(std::ceil(length / resolution_)));
  if (scratch_.size() != a.size()) scratch_.resize(a.size());
  ++counters_.stateChecks;
  if (!doIsValid(b)) return false;
  // Interior points i / n, i = 1 .. n-1, coarse to fine: odd multiples of stride s for
  // s = 2^k, 2^(k-1), ..., 1 (bisection order without a queue).
  long stride = 1;
  while (stride * 2 < n) stride *= 2;
  for (; stride >= 1; stride /= 2) {
    for (long i = stride; i < n; i += 2 * stride) {
      scratch_ = a + (static_cast<double>(i) / static_cast<double>(n)) * (b - a);
      ++counters_.stateChecks;
      if (!doIsValid(scratch_)) return false;
    }
  }
  return true;
}

}  // namespace lesplan
