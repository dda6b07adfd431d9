#pragma once
/// @file types.h
/// Basic value types shared by every module: states, strong vertex ids, errors.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace lesplan {

/// A configuration: a point of R^d. Owned states are Eigen vectors.
using State = Eigen::VectorXd;
/// A borrowed, read-only view of a state (an Eigen vector, a map of graph storage, ...).
using ConstStateRef = Eigen::Ref<const Eigen::VectorXd>;
/// A borrowed, writable view of a state (output parameters on the hot path never allocate).
using StateRef = Eigen::Ref<Eigen::VectorXd>;

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// Every error the framework reports to its user: one line naming the problem.
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Strong id of a vertex of the connectivity graph. Ids are dense: 0 .. numVertices()-1.
class VertexId {
 public:
  static constexpr std::uint32_t kInvalidValue = std::numeric_limits<std::uint32_t>::max();
  constexpr VertexId() = default;
  constexpr explicit VertexId(std::uint32_t value) : value_(value) {}
  [[nodiscard]] constexpr std::uint32_t value() const { return value_; }
  [[nodiscard]] constexpr bool valid() const { return value_ != kInvalidValue; }
  constexpr auto operator<=>(const VertexId&) const = default;

 private:
  std::uint32_t value_ = kInvalidValue;
};

/// The id no vertex has ("no parent", "not found").
inline constexpr VertexId kNoVertex{};

/// Throws Error(message) unless the vector has the given size and only finite entries.
void requireFiniteState(ConstStateRef x, Eigen::Index dimension, const std::string& what);

}  // namespace lesplan
