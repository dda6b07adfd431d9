#include "lesplan/core/collision_checker.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace lesplan {

CollisionChecker::CollisionChecker(double resolution, bool sampledMotions)
    : resolution_(resolution), sampledMotions_(sampledMotions) {
  if (!(resolution > 0.0) || !std::isfinite(resolution)) {
    throw Error("collision checker: resolution must be positive and finite, got " +
                std::to_string(resolution));
  }
}

std::uint64_t CollisionChecker::statesFor(double length) const {
  if (!(length >= 0.0) || !std::isfinite(length)) {
    throw Error("collision checker: motion length is not finite (" + std::to_string(length) + ")");
  }
  const double n = std::ceil(length / resolution_);
  if (n > static_cast<double>(kMaxStatesPerMotion)) {
    std::ostringstream s;
    s << "collision resolution " << resolution_ << " needs " << n
      << " states to check a motion of length " << length << ", more than the maximum of "
      << kMaxStatesPerMotion << " states per motion";
    throw Error(s.str());
  }
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(n));
}

void CollisionChecker::requireResolutionFor(double longestEdge) const {
  if (!sampledMotions_) {
    if (!(longestEdge >= 0.0) || !std::isfinite(longestEdge)) (void)statesFor(longestEdge);
    return;
  }
  (void)statesFor(longestEdge);
}

std::optional<ContactPair> CollisionChecker::doContact(ConstStateRef x) {
  if (doIsValid(x)) return std::nullopt;
  return ContactPair{};
}

bool CollisionChecker::doIsValidMotion(ConstStateRef a, ConstStateRef b) {
  const long n = static_cast<long>(statesFor((b - a).norm()));
  if (scratch_.size() != a.size()) scratch_.resize(a.size());
  const bool polling = !deadline_.isNever();
  long untilPoll = static_cast<long>(kDeadlinePollStates);
  ++counters_.stateChecks;
  if (!doIsValid(b)) return false;
  // Interior points i / n, i = 1 .. n-1, coarse to fine: odd multiples of stride s for
  // s = 2^k, 2^(k-1), ..., 1 (bisection order without a queue).
  long stride = 1;
  while (stride * 2 < n) stride *= 2;
  for (; stride >= 1; stride /= 2) {
    for (long i = stride; i < n; i += 2 * stride) {
      if (polling && --untilPoll == 0) {
        if (deadline_.expired()) return false;  // unchecked: not valid
        untilPoll = static_cast<long>(kDeadlinePollStates);
      }
      scratch_ = a + (static_cast<double>(i) / static_cast<double>(n)) * (b - a);
      ++counters_.stateChecks;
      if (!doIsValid(scratch_)) return false;
    }
  }
  return true;
}

}  // namespace lesplan
