#pragma once
/// @file collision_conformance.h
/// The collision conformance suite every collision backend for point worlds passes: the same
/// point-robot scenes (2-D and 3-D), the same expected answers, as a value-parameterised
/// GoogleTest over registered backends.
///
/// Use, in exactly one .cpp file of a test executable linking lesplan::testing (and
/// GTest::gtest_main), at global namespace scope:
/// ```
/// #include "lesplan/testing/collision_conformance.h"
///
/// const lesplan::Registries& myRegistries();  // registerBuiltins() + my backend
///
/// LESPLAN_COLLISION_CONFORMANCE(Mine, myRegistries, lesplan::testing::CollisionCase{"mine"});
/// ```
/// Backends are created by registries.collision.create(name, params, environment) for
/// pointScene2d() and pointScene3d() (lesplan::PointWorld geometry, kind "point": axis-aligned
/// boxes and, in 2-D, one convex polygon); a backend's motion-check resolution is its
/// "resolution" parameter (0.01) when it declares one. Every tested state and segment keeps
/// >= 0.01 clearance from obstacle boundaries except where it crosses them, so exact and sampling
/// backends agree. Checked: free and colliding states, motions (also through a wall thinner than
/// a segment's length, found at the stated resolution; every state at the resolution checked),
/// zero-length motions, counters and a positive resolution(), an expired deadline stopping a
/// long motion check, and contact() answering exactly when isValid() does not, uncounted.
///
/// Backends that handle robot worlds (CollisionCase::robotWorlds) are also checked on
/// sphereArmScene(), a 4-joint arm of spheres among a box, a rotated box, a sphere, a cylinder and
/// a capsule, against sphereRobotClearance(), the exact clearance in double precision: on 20,000
/// uniform states every answer agrees with it (states within CollisionCase::robotShell of contact
/// excepted), and on 400 edges a motion is invalid when a state at the stated resolution collides
/// and valid when every state at a tenth of it is clear.

#include <gtest/gtest.h>

#include <cmath>

#include "lesplan/core/rng.h"
#include "lesplan/robot/point_world.h"
#include "lesplan/testing/collision_case.h"
#include "lesplan/testing/sphere_arm.h"
#include "lesplan/testing/test_problems.h"

namespace lesplan::testing {

TEST_P(CollisionConformance, FreeAndCollidingStates2d) {
  const auto env = pointScene2d();
  auto c = GetParam().make(*env, 0.01);
  for (const State& x : {state2(0, 0), state2(-3, 0), state2(4, 0), state2(1.5, 1.5),
                         state2(-2.5, -2.5), state2(-3, -1.9)}) {
    EXPECT_TRUE(c->isValid(x)) << x.transpose();
  }
  for (const State& x :
       {state2(0, 1.5), state2(-0.99, 1.01), state2(2.01, 0), state2(-3, -3.5), state2(-3, -2.1)}) {
    EXPECT_FALSE(c->isValid(x)) << x.transpose();
  }
}

TEST_P(CollisionConformance, ContactExactlyForInvalidStates) {
  const auto env = pointScene2d();
  auto c = GetParam().make(*env, 0.01);
  for (const State& x : {state2(0, 0), state2(-3, 0), state2(1.5, 1.5), state2(0, 1.5),
                         state2(-0.99, 1.01), state2(2.01, 0), state2(-3, -3.5)}) {
    const bool valid = c->isValid(x);
    const CollisionCounters before = c->counters();
    EXPECT_EQ(c->contact(x).has_value(), !valid) << x.transpose();
    EXPECT_EQ(c->counters().stateChecks, before.stateChecks) << x.transpose();
  }
}

TEST_P(CollisionConformance, Motions2d) {
  const auto env = pointScene2d();
  auto c = GetParam().make(*env, 0.01);
  EXPECT_TRUE(c->isValidMotion(state2(0, 0), state2(-3, 0)));
  EXPECT_TRUE(
      c->isValidMotion(state2(-4.5, -1.5), state2(-1.5, -1.5)));   // passes above the triangle
  EXPECT_TRUE(c->isValidMotion(state2(1.5, -4), state2(1.5, 4)));  // between box A and the wall
  EXPECT_FALSE(c->isValidMotion(state2(0, 0), state2(0, 3)));      // through box A
  EXPECT_FALSE(c->isValidMotion(state2(-4, -3), state2(-2, -3)));  // through the triangle
  EXPECT_FALSE(c->isValidMotion(state2(0, 0), state2(4, 0)));      // through the thin wall
}

// The thin wall (0.02 wide) lies strictly between the endpoints of a segment of length 1: a
// check of the endpoints alone misses it; the stated resolution 0.01 finds it.
TEST_P(CollisionConformance, ThinWallFoundAtStatedResolution) {
  const auto env = pointScene2d();
  auto c = GetParam().make(*env, 0.01);
  ASSERT_TRUE(c->isValid(state2(1.5, 0.3)));
  ASSERT_TRUE(c->isValid(state2(2.5, 0.3)));
  EXPECT_FALSE(c->isValidMotion(state2(1.5, 0.3), state2(2.5, 0.3)));
  EXPECT_FALSE(c->isValidMotion(state2(2.5, 0.3), state2(1.5, 0.3)));
}

// Every state of a motion at the stated resolution is checked, the end state included: a motion
// of n = 37 and n = 64 steps (length (n - 1/2) 0.01) is invalid with a box around any one of its
// states k/n (k = 1..n) that no other state reaches (half width 0.3 of a step).
TEST_P(CollisionConformance, EveryStateAtTheResolutionIsChecked) {
  for (const int n : {37, 64}) {
    const double length = (n - 0.5) * 0.01, step = length / n;
    for (int k = 1; k <= n; ++k) {
      const double x = k * step;
      std::vector<AxisBox> boxes{{state2(x - 0.3 * step, -0.5), state2(x + 0.3 * step, 0.5)}};
      const Environment env{
          "one-box",
          Problem{RealVectorSpace(State::Constant(2, -5), State::Constant(2, 5)), state2(-1, -1),
                  std::make_unique<GoalState>(state2(1, 1), 0.0),
                  std::make_unique<PathLengthObjective>(2)},
          0.5, "none",
          std::make_unique<PointWorld>(2, std::move(boxes),
                                       std::vector<std::vector<Eigen::Vector2d>>{}, 0.01)};
      auto c = GetParam().make(env, 0.01);
      EXPECT_FALSE(c->isValidMotion(state2(0, 0), state2(length, 0))) << "n " << n << ", k " << k;
    }
  }
}

TEST_P(CollisionConformance, ZeroLengthMotion) {
  const auto env = pointScene2d();
  auto c = GetParam().make(*env, 0.01);
  EXPECT_TRUE(c->isValidMotion(state2(-3, 0), state2(-3, 0)));
  EXPECT_FALSE(c->isValidMotion(state2(0, 1.5), state2(0, 1.5)));
}

TEST_P(CollisionConformance, CountersIncrease) {
  const auto env = pointScene2d();
  auto c = GetParam().make(*env, 0.01);
  const CollisionCounters before = c->counters();
  (void)c->isValid(state2(0, 0));
  EXPECT_EQ(c->counters().stateChecks, before.stateChecks + 1);
  (void)c->isValidMotion(state2(0, 0), state2(-3, 0));
  EXPECT_EQ(c->counters().motionChecks, before.motionChecks + 1);
  EXPECT_GE(c->counters().stateChecks, before.stateChecks + 1);
  EXPECT_GT(c->resolution(), 0.0);
}

// The deadline contract: a motion check that tests states at the resolution gives up once the
// deadline has passed and reports the motion invalid, within kDeadlinePollStates states (plus
// one batch of at most 8 for backends that test states in batches). A free motion of length 3 at
// resolution 1e-5 (300,000 states) is valid without a deadline and invalid, after few states,
// with an expired one. Backends that check few states of this motion (exact ones, and ones that
// certify stretches of a motion free, as `spheres` does) have nothing to stop here.
TEST_P(CollisionConformance, ExpiredDeadlineStopsALongMotion) {
  const auto env = pointScene2d();
  auto c = GetParam().make(*env, 1e-5);
  std::uint64_t before = c->counters().stateChecks;
  EXPECT_TRUE(c->isValidMotion(state2(0, 0), state2(-3, 0)));
  const std::uint64_t full = c->counters().stateChecks - before;
  if (full <= 2 * CollisionChecker::kDeadlinePollStates) GTEST_SKIP() << "exact motion checks";
  EXPECT_GE(full, 300000u);
  c->setDeadline(Deadline::after(0.0));
  before = c->counters().stateChecks;
  EXPECT_FALSE(c->isValidMotion(state2(0, 0), state2(-3, 0)));  // not checked to the end
  EXPECT_LE(c->counters().stateChecks - before, CollisionChecker::kDeadlinePollStates + 8);
  c->setDeadline(Deadline::never());
  EXPECT_TRUE(c->isValidMotion(state2(0, 0), state2(-3, 0)));
}

TEST_P(CollisionConformance, StatesAndMotions3d) {
  const auto env = pointScene3d();
  auto c = GetParam().make(*env, 0.01);
  EXPECT_TRUE(c->isValid(state3(0, 0, 0)));
  EXPECT_TRUE(c->isValid(state3(0, 0, 2.5)));
  EXPECT_TRUE(c->isValid(state3(0, 0, 4)));
  EXPECT_FALSE(c->isValid(state3(0.5, -0.5, 1.5)));
  EXPECT_FALSE(c->isValid(state3(4, 4, 3.01)));
  EXPECT_TRUE(c->isValidMotion(state3(-2, 2, 0), state3(2, 2, 2.5)));  // passes beside box A
  EXPECT_FALSE(c->isValidMotion(state3(0, 0, 0), state3(0, 0, 2.5)));  // through box A
  EXPECT_FALSE(
      c->isValidMotion(state3(0, 0, 2.5), state3(0.2, 0.1, 3.5)));  // through the thin slab
}

TEST_P(CollisionConformance, RobotStatesAgreeWithExactClearance) {
  if (!GetParam().robotWorlds) GTEST_SKIP() << "the backend handles no robot worlds";
  const auto env = sphereArmScene();
  const auto& world = dynamic_cast<const RobotWorld&>(*env->geometry);
  auto c = GetParam().make(*env, 0.01);
  const double shell = GetParam().robotShell;
  Rng rng(7);
  State q(4);
  int checked = 0, colliding = 0, wrong = 0;
  for (int i = 0; i < 20000; ++i) {
    env->problem.space.sampleUniform(rng, q);
    const double clearance = sphereRobotClearance(world, q);
    if (std::abs(clearance) <= shell) continue;
    ++checked;
    colliding += clearance < 0;
    if (c->isValid(q) != (clearance > 0) && ++wrong <= 5) {
      ADD_FAILURE() << "state " << q.transpose() << ": exact clearance " << clearance;
    }
  }
  EXPECT_EQ(wrong, 0);
  EXPECT_GT(colliding, checked / 10);  // the scene is neither empty nor full
  EXPECT_LT(colliding, checked * 9 / 10);
}

TEST_P(CollisionConformance, RobotMotionsAtStatedResolution) {
  if (!GetParam().robotWorlds) GTEST_SKIP() << "the backend handles no robot worlds";
  const auto env = sphereArmScene();
  const auto& world = dynamic_cast<const RobotWorld&>(*env->geometry);
  auto c = GetParam().make(*env, 0.01);
  const double shell = GetParam().robotShell;
  Rng rng(11);
  State a(4), dir(4);
  int valid = 0, invalid = 0;
  // The smallest exact clearance over a + (i / n)(b - a), i = 1 .. n.
  auto minClearance = [&](const State& from, const State& to, long n) {
    double m = kInfinity;
    for (long i = 1; i <= n; ++i) {
      const State x = from + (static_cast<double>(i) / static_cast<double>(n)) * (to - from);
      m = std::min(m, sphereRobotClearance(world, x));
    }
    return m;
  };
  while (valid + invalid < 400) {
    env->problem.space.sampleUniform(rng, a);
    if (sphereRobotClearance(world, a) <= shell) continue;
    rng.unitDirection(dir);
    State b = a + 0.5 * dir;
    env->problem.space.clamp(b);
    const long n = std::max(1L, static_cast<long>(std::ceil((b - a).norm() / 0.01)));
    const double coarse = minClearance(a, b, n);
    const double fine = minClearance(a, b, 10 * n);
    if (coarse < -shell) {
      EXPECT_FALSE(c->isValidMotion(a, b)) << a.transpose() << " -> " << b.transpose();
      ++invalid;
    } else if (fine > shell) {
      EXPECT_TRUE(c->isValidMotion(a, b)) << a.transpose() << " -> " << b.transpose();
      ++valid;
    }
  }
  EXPECT_GT(valid, 20);
  EXPECT_GT(invalid, 20);
}

}  // namespace lesplan::testing

/// Instantiates the collision conformance suite under `Prefix` for the given CollisionCase values,
/// created through the registries `registriesProvider()` returns (a RegistriesProvider). Use at
/// global namespace scope, in one source file (the expansion opens namespace lesplan::testing).
#define LESPLAN_COLLISION_CONFORMANCE(Prefix, registriesProvider, ...)                        \
  namespace lesplan::testing {                                                                \
  INSTANTIATE_TEST_SUITE_P(                                                                   \
      Prefix, CollisionConformance,                                                           \
      ::testing::ValuesIn(bindRegistries(registriesProvider,                                  \
                                         std::vector<CollisionCase>{__VA_ARGS__})),           \
      [](const ::testing::TestParamInfo<CollisionCase>& info) { return info.param.name(); }); \
  }
