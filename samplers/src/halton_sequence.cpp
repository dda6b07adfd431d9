#include "lesplan/samplers/halton_sequence.h"

#include <cmath>
#include <string>

namespace lesplan {

double radicalInverse(std::uint64_t i, std::uint32_t base) {
  const double inverse = 1.0 / static_cast<double>(base);
  double value = 0.0, scale = inverse;
  for (; i > 0; i /= base, scale *= inverse) value += static_cast<double>(i % base) * scale;
  return value;
}

HaltonSequence::HaltonSequence(int dimension, bool shift) : shift_(shift) {
  if (dimension < 1 || dimension > 64) {
    throw Error("Halton sequence: dimension " + std::to_string(dimension) + " is outside [1, 64]");
  }
  for (std::uint32_t n = 3; static_cast<int>(bases_.size()) < dimension; n += 2) {
    bool prime = true;
    for (std::uint32_t p = 3; p * p <= n && prime; p += 2) prime = n % p != 0;
    if (prime) bases_.push_back(n);
  }
  offsets_.assign(bases_.size(), 0.0);
}

void HaltonSequence::next(const RealVectorSpace& space, Rng& rng, StateRef out) {
  if (!drawn_) {
    if (shift_) {
      for (double& o : offsets_) o = rng.uniform01();
    }
    drawn_ = true;
  }
  ++index_;
  const State& lower = space.lower();
  const State& upper = space.upper();
  for (Eigen::Index k = 0; k < out.size(); ++k) {
    const auto kk = static_cast<std::size_t>(k);
    double u = radicalInverse(index_, bases_[kk]) + offsets_[kk];
    u -= std::floor(u);
    out[k] = lower[k] + (upper[k] - lower[k]) * u;
  }
}

}  // namespace lesplan
