#pragma once
/// @file collision_conformance.h
/// The conformance suite every collision backend passes: the same point-robot scenes (2-D and
/// 3-D), the same expected answers. Include this header from exactly one test source (it defines
/// GoogleTest tests) and instantiate it for your backend:
/// ```
/// #include "lesplan/collision/collision_conformance.h"
/// LESPLAN_INSTANTIATE_COLLISION_CONFORMANCE(MyBackend, lesplan::conformance::Backend{
///     "mine", [](const lesplan::Environment& env, double resolution) {
///       return std::make_unique<MyChecker>(env, resolution); }});
/// ```
/// The environments carry lesplan::PointWorld geometry (kind "point"): axis-aligned boxes and, in
/// 2-D, one convex polygon. Every tested state and segment keeps >= 0.01 clearance from obstacle
/// boundaries except where it crosses them, so exact and sampling backends agree.

#include <gtest/gtest.h>

#include <functional>
#include <memory>
#include <ostream>
#include <string>

#include "lesplan/core/collision_checker.h"
#include "lesplan/core/goal.h"
#include "lesplan/core/objective.h"
#include "lesplan/core/problem.h"
#include "lesplan/robot/point_world.h"

namespace lesplan::conformance {

/// A backend under test: makes a checker for an environment at a motion-check resolution
/// (exact backends ignore it).
struct Backend {
  std::string name;
  std::function<std::unique_ptr<CollisionChecker>(const Environment&, double resolution)> make;
};
/// GoogleTest prints a parameter by its name.
inline void PrintTo(const Backend& backend, std::ostream* os) { *os << backend.name; }

/// 2-D scene in [-5, 5]^2: box A = [-1, 1] x [1, 2]; thin wall W = [2, 2.02] x [-3, 3];
/// triangle T = (-4, -4), (-2, -4), (-3, -2).
inline std::unique_ptr<Environment> scene2d() {
  std::vector<AxisBox> boxes{
      {State((State(2) << -1, 1).finished()), State((State(2) << 1, 2).finished())},
      {State((State(2) << 2, -3).finished()), State((State(2) << 2.02, 3).finished())}};
  std::vector<std::vector<Eigen::Vector2d>> polygons{{{-4, -4}, {-2, -4}, {-3, -2}}};
  return std::make_unique<Environment>(Environment{
      "conformance-2d",
      Problem{RealVectorSpace(State::Constant(2, -5), State::Constant(2, 5)), State::Zero(2),
              std::make_unique<GoalState>((State(2) << 4, 0).finished(), 0.0),
              std::make_unique<PathLengthObjective>(2)},
      0.5, "none", std::make_unique<PointWorld>(2, std::move(boxes), std::move(polygons), 0.01)});
}

/// 3-D scene in [-5, 5]^3: box A = [-1, 1]^2 x [1, 2]; thin slab S = [-5, 5]^2 x [3, 3.02].
inline std::unique_ptr<Environment> scene3d() {
  std::vector<AxisBox> boxes{
      {State((State(3) << -1, -1, 1).finished()), State((State(3) << 1, 1, 2).finished())},
      {State((State(3) << -5, -5, 3).finished()), State((State(3) << 5, 5, 3.02).finished())}};
  return std::make_unique<Environment>(Environment{
      "conformance-3d",
      Problem{RealVectorSpace(State::Constant(3, -5), State::Constant(3, 5)), State::Zero(3),
              std::make_unique<GoalState>((State(3) << 0, 0, 4).finished(), 0.0),
              std::make_unique<PathLengthObjective>(3)},
      0.5, "none",
      std::make_unique<PointWorld>(3, std::move(boxes), std::vector<std::vector<Eigen::Vector2d>>{},
                                   0.01)});
}

inline State s2(double x, double y) { return (State(2) << x, y).finished(); }
inline State s3(double x, double y, double z) { return (State(3) << x, y, z).finished(); }

class CollisionConformance : public ::testing::TestWithParam<Backend> {};

TEST_P(CollisionConformance, FreeAndCollidingStates2d) {
  const auto env = scene2d();
  auto c = GetParam().make(*env, 0.01);
  for (const State& x :
       {s2(0, 0), s2(-3, 0), s2(4, 0), s2(1.5, 1.5), s2(-2.5, -2.5), s2(-3, -1.9)}) {
    EXPECT_TRUE(c->isValid(x)) << x.transpose();
  }
  for (const State& x : {s2(0, 1.5), s2(-0.99, 1.01), s2(2.01, 0), s2(-3, -3.5), s2(-3, -2.1)}) {
    EXPECT_FALSE(c->isValid(x)) << x.transpose();
  }
}

TEST_P(CollisionConformance, Motions2d) {
  const auto env = scene2d();
  auto c = GetParam().make(*env, 0.01);
  EXPECT_TRUE(c->isValidMotion(s2(0, 0), s2(-3, 0)));
  EXPECT_TRUE(c->isValidMotion(s2(-4.5, -1.5), s2(-1.5, -1.5)));  // passes above the triangle
  EXPECT_TRUE(c->isValidMotion(s2(1.5, -4), s2(1.5, 4)));         // between box A and the wall
  EXPECT_FALSE(c->isValidMotion(s2(0, 0), s2(0, 3)));             // through box A
  EXPECT_FALSE(c->isValidMotion(s2(-4, -3), s2(-2, -3)));         // through the triangle
  EXPECT_FALSE(c->isValidMotion(s2(0, 0), s2(4, 0)));             // through the thin wall
}

// The thin wall (0.02 wide) lies strictly between the endpoints of a segment of length 1: a
// check of the endpoints alone misses it; the stated resolution 0.01 finds it.
TEST_P(CollisionConformance, ThinWallFoundAtStatedResolution) {
  const auto env = scene2d();
  auto c = GetParam().make(*env, 0.01);
  ASSERT_TRUE(c->isValid(s2(1.5, 0.3)));
  ASSERT_TRUE(c->isValid(s2(2.5, 0.3)));
  EXPECT_FALSE(c->isValidMotion(s2(1.5, 0.3), s2(2.5, 0.3)));
  EXPECT_FALSE(c->isValidMotion(s2(2.5, 0.3), s2(1.5, 0.3)));
}

TEST_P(CollisionConformance, ZeroLengthMotion) {
  const auto env = scene2d();
  auto c = GetParam().make(*env, 0.01);
  EXPECT_TRUE(c->isValidMotion(s2(-3, 0), s2(-3, 0)));
  EXPECT_FALSE(c->isValidMotion(s2(0, 1.5), s2(0, 1.5)));
}

TEST_P(CollisionConformance, CountersIncrease) {
  const auto env = scene2d();
  auto c = GetParam().make(*env, 0.01);
  const CollisionCounters before = c->counters();
  (void)c->isValid(s2(0, 0));
  EXPECT_EQ(c->counters().stateChecks, before.stateChecks + 1);
  (void)c->isValidMotion(s2(0, 0), s2(-3, 0));
  EXPECT_EQ(c->counters().motionChecks, before.motionChecks + 1);
  EXPECT_GE(c->counters().stateChecks, before.stateChecks + 1);
  EXPECT_GT(c->resolution(), 0.0);
}

TEST_P(CollisionConformance, StatesAndMotions3d) {
  const auto env = scene3d();
  auto c = GetParam().make(*env, 0.01);
  EXPECT_TRUE(c->isValid(s3(0, 0, 0)));
  EXPECT_TRUE(c->isValid(s3(0, 0, 2.5)));
  EXPECT_TRUE(c->isValid(s3(0, 0, 4)));
  EXPECT_FALSE(c->isValid(s3(0.5, -0.5, 1.5)));
  EXPECT_FALSE(c->isValid(s3(4, 4, 3.01)));
  EXPECT_TRUE(c->isValidMotion(s3(-2, 2, 0), s3(2, 2, 2.5)));        // passes beside box A
  EXPECT_FALSE(c->isValidMotion(s3(0, 0, 0), s3(0, 0, 2.5)));        // through box A
  EXPECT_FALSE(c->isValidMotion(s3(0, 0, 2.5), s3(0.2, 0.1, 3.5)));  // through the thin slab
}

}  // namespace lesplan::conformance

/// Instantiates the conformance suite for the given lesplan::conformance::Backend values (use at
/// global scope; the expansion opens namespace lesplan::conformance).
#define LESPLAN_INSTANTIATE_COLLISION_CONFORMANCE(Prefix, ...)                           \
  namespace lesplan::conformance {                                                       \
  INSTANTIATE_TEST_SUITE_P(Prefix, CollisionConformance, ::testing::Values(__VA_ARGS__), \
                           [](const ::testing::TestParamInfo<Backend>& info) {           \
                             return info.param.name;                                     \
                           });                                                           \
  }
