#include "lesplan/core/types.h"

#include <cmath>

namespace lesplan {

void requireFiniteState(ConstStateRef x, Eigen::Index dimension, const std::string& what) {
  if (x.size() != dimension) {
    throw Error(what + " has dimension " + std::to_string(x.size()) + ", expected " +
                std::to_string(dimension));
  }
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i])) {
      throw Error(what + " has a non-finite coordinate " + std::to_string(i) + " (" +
                  std::to_string(x[i]) + ")");
    }
  }
}

}  // namespace lesplan
