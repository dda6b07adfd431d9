#pragma once
/// @file sphere_motion_screen.h
/// The `spheres` backend's motion check: stretches of a straight motion screened in the
/// kernel's lanes, each with the robot grown by how far it can move within it (private to
/// lesplan::collision).

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lesplan/core/collision_checker.h"
#include "lesplan/core/deadline.h"
#include "lesplan/core/types.h"
#include "sphere_kernel.h"
#include "sphere_motion_rates.h"

namespace lesplan::spheres {

/// kLanes floats, aligned as the kernel's vectors.
struct alignas(32) LaneBlock {
  float f[kLanes] = {};
};

/// Checks straight motions of the robot of `robot` in the world of `world` (views the checker
/// owns, borrowed: they may be rebuilt in place between calls, with the same links and pairs).
/// Allocates nothing per motion.
class MotionScreen {
 public:
  MotionScreen() = default;
  /// Prepares for motions once the checks are ordered: the motion bounds (SphereMotionRates)
  /// and the buffers. travel[v]: the largest |q_v| a prismatic variable reaches; worldAabbs: the
  /// obstacles' boxes (WorldView::aabbs), whose extent sets the float rounding margin.
  void prepare(const Kernel& kernel, const RobotView& robot, const WorldView& world, int dof,
               const std::vector<double>& travel, const std::vector<float>& worldAabbs);

  /// Whether states a + (i/n)(b - a), i = 1..n, are all free: the answer of
  /// checking each, found by checking stretches of the motion first. A kernel call screens
  /// kLanes stretches, each at its middle with the robot grown by how far it can move within
  /// the stretch (SphereMotionRates); a stretch that may collide is halved, down to single
  /// states, which are checked exactly; the rest are free. Stretches go breadth first, so the
  /// motion is searched coarse to fine. False once `deadline` has passed (polled every
  /// kDeadlinePollBatches calls; the motion is then not checked to the end, so not valid).
  /// `checked` returns the number of kernel lanes used (stretches and states). `scratch`:
  /// scratchFloats(robot) floats, 32-byte aligned.
  bool valid(ConstStateRef a, ConstStateRef b, long n, const Deadline& deadline,
             std::uint64_t& checked, float* scratch);

  /// The speed bounds of the motion a -> b (SphereMotionRates::speeds): link l's at [l], then
  /// pair p's at [numLinks() + p].
  [[nodiscard]] const float* speeds(ConstStateRef a, ConstStateRef b);
  [[nodiscard]] int numLinks() const { return rates_.numLinks(); }
  [[nodiscard]] int numPairs() const { return rates_.numPairs(); }

  /// Batches of kLanes states between two polls of the deadline: the default motion check's
  /// kDeadlinePollStates states.
  static constexpr int kDeadlinePollBatches =
      static_cast<int>(CollisionChecker::kDeadlinePollStates) / kLanes;

  /// Growth added to every screened radius (metres) on top of the motion bound: float32
  /// rounding of the poses and distances, bounded by 1e-4 m plus 1e-5 of the coordinates'
  /// magnitude (the robot's reach and the obstacles' extent), far above float32's 6e-8.
  static constexpr double kScreenMargin = 1e-4;
  static constexpr double kScreenRelativeMargin = 1e-5;

  /// Stretches validMotion's queue holds without allocating: the queue holds disjoint stretches
  /// and, until it is compacted, at most 256 checked ones before them, so every motion of up to
  /// 1,900 states fits; a longer one grows it once, for good.
  static constexpr std::size_t kQueueReserve = 4096;

 private:
  /// States lo..hi of a motion (state i is a + (i/n)(b - a)).
  struct Stretch {
    long lo, hi;
  };

  bool probeCollides(ConstStateRef a, long n, std::uint64_t& checked, float* scratch);
  int takeBatch(std::size_t& head, Stretch* lane);
  unsigned fillBatch(ConstStateRef a, long n, const Stretch* lane, int lanes);
  void fillLanes(ConstStateRef a, const double* middle);

  const Kernel* kernel_ = nullptr;
  const RobotView* robot_ = nullptr;
  const WorldView* world_ = nullptr;
  int dof_ = 0;
  SphereMotionRates rates_;
  float screenMargin_ = kScreenMargin;
  std::vector<LaneBlock> q_;      ///< q_[v].f[k]: variable v of lane k
  std::vector<double> step_;      ///< per variable: the motion's step between interpolated states
  std::vector<double> absDelta_;  ///< per variable: |b - a| of the motion
  std::vector<float> speed_;      ///< of the motion's links and pairs (SphereMotionRates::speeds)
  LaneBlock half_, laneMargin_;   ///< of the batch's stretches (Growth)
  std::vector<Stretch> queue_;    ///< stretches still to check
};

}  // namespace lesplan::spheres
