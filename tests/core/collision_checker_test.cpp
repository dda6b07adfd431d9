#include "lesplan/core/collision_checker.h"

#include <gtest/gtest.h>

namespace lesplan {
namespace {

/// Invalid inside a thin slab |x0 - 0.5| < 0.004; records the order of checks.
class SlabChecker final : public CollisionChecker {
 public:
  explicit SlabChecker(double resolution) : CollisionChecker(resolution) {}
  std::vector<double> checked;

 protected:
  bool doIsValid(ConstStateRef x) override {
    checked.push_back(x[0]);
    return std::abs(x[0] - 0.5) >= 0.004;
  }
};

TEST(CollisionChecker, ThinObstacleFoundAtTheResolution) {
  State a = State::Zero(2), b = State::Zero(2);
  b[0] = 1.0;
  SlabChecker fine(0.005);
  EXPECT_FALSE(fine.isValidMotion(a, b));
  SlabChecker coarse(0.34);  // steps of 1/3: the checks at 1/3, 2/3 and 1 miss the slab
  EXPECT_TRUE(coarse.isValidMotion(a, b));
  EXPECT_EQ(coarse.counters().motionChecks, 1u);
  EXPECT_EQ(coarse.counters().stateChecks, 3u);
}

TEST(CollisionChecker, BisectionOrderChecksEndThenMidpointFirst) {
  State a = State::Zero(1), b = State::Ones(1);
  SlabChecker c(0.0625);  // 0.49 / 0.0625 = 7.84: eight segments
  b[0] = 0.49;            // the whole segment [0, 0.49] is outside the slab
  EXPECT_TRUE(c.isValidMotion(a, b));
  ASSERT_EQ(c.checked.size(), 8u);
  EXPECT_DOUBLE_EQ(c.checked[0], 0.49);        // the end state
  EXPECT_DOUBLE_EQ(c.checked[1], 0.49 * 0.5);  // the midpoint
  EXPECT_DOUBLE_EQ(c.checked[2], 0.49 * 0.25);
  EXPECT_DOUBLE_EQ(c.checked[3], 0.49 * 0.75);
}

TEST(CollisionChecker, BadResolutionIsAnError) {
  EXPECT_THROW(SlabChecker(0.0), Error);
  EXPECT_THROW(SlabChecker(std::nan("")), Error);
}

TEST(CollisionChecker, MotionNeedingTooManyStatesIsAnError) {
  SlabChecker c(1e-12);
  const State a = State::Zero(2);
  State b = State::Zero(2);
  b[1] = 1.0;  // 10^12 states: the motion is refused before any state is checked
  EXPECT_THROW((void)c.isValidMotion(a, b), Error);
  EXPECT_TRUE(c.checked.empty());
  EXPECT_THROW(c.requireResolutionFor(1.0), Error);
  EXPECT_NO_THROW(c.requireResolutionFor(1e-12 * static_cast<double>(kMaxStatesPerMotion)));
  EXPECT_EQ(c.statesFor(1e-12 * static_cast<double>(kMaxStatesPerMotion)), kMaxStatesPerMotion);
  EXPECT_THROW(c.requireResolutionFor(kInfinity), Error);
  // Exact backends (no states per motion) accept any finite length.
  NoCollisionChecker none;
  EXPECT_NO_THROW(none.requireResolutionFor(1e300));
}

TEST(CollisionChecker, ExpiredDeadlineEndsAMotionCheckAsInvalid) {
  SlabChecker c(1e-5);
  State a = State::Zero(2), b = State::Zero(2);
  a[1] = 1.0;
  b[1] = 2.0;  // valid everywhere (x0 = 0 is outside the slab): 10^5 states
  EXPECT_TRUE(c.isValidMotion(a, b));
  EXPECT_EQ(c.checked.size(), 100000u);
  c.checked.clear();
  c.setDeadline(Deadline::after(0.0));
  EXPECT_FALSE(c.isValidMotion(a, b));  // not checked to the end: not valid
  EXPECT_LE(c.checked.size(), CollisionChecker::kDeadlinePollStates);
  c.checked.clear();
  c.setDeadline(Deadline::never());
  EXPECT_TRUE(c.isValidMotion(a, b));
  EXPECT_EQ(c.checked.size(), 100000u);
}

}  // namespace
}  // namespace lesplan
