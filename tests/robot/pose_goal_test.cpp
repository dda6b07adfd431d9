// Pose goals: MoveIt's position and orientation constraint decisions on hand-computed cases (box,
// sphere and cylinder regions; XYZ Euler angles and rotation vectors, wrapping and the pitch
// singularity), and the goal region of the Panda hand: membership, samples inside it, the
// distance a lower bound of the distance to the samples, determinism per seed.
#include "lesplan/robot/pose_goal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "lesplan/robot/register_robot_environments.h"

namespace lesplan {
namespace {

constexpr double kPi = 3.14159265358979323846;

Eigen::Matrix3d rx(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).matrix(); }
Eigen::Matrix3d ry(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).matrix(); }
Eigen::Matrix3d rz(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).matrix(); }

RegionShape shape(RegionShape::Type type, Eigen::Vector3d size, Eigen::Vector3d at,
                  const Eigen::Matrix3d& rotation = Eigen::Matrix3d::Identity()) {
  RegionShape s;
  s.type = type;
  s.size = size;
  s.pose.linear() = rotation;
  s.pose.translation() = at;
  return s;
}

TEST(RegionShape, AMeshRegionIsTheConvexHullOfItsVertices) {
  // A unit tetrahedron (with two points inside it) posed at (1, 2, 3), and an L-shaped prism:
  // MoveIt's bodies::ConvexMesh contains what the hull of the vertices contains, the L's notch
  // included.
  const std::vector<Eigen::Vector3d> corners = {{0, 0, 0}, {1, 0, 0},     {0, 1, 0},
                                                {0, 0, 1}, {0.2, 0.2, 0}, {0.1, 0.1, 0.1}};
  Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
  at.translation() = Eigen::Vector3d(1, 2, 3);
  const RegionShape mesh = RegionShape::mesh(corners, at);
  EXPECT_TRUE(regionContains(mesh, Eigen::Vector3d(1.2, 2.2, 3.2)));   // x + y + z = 0.6
  EXPECT_TRUE(regionContains(mesh, Eigen::Vector3d(1.0, 2.0, 4.0)));   // a vertex
  EXPECT_FALSE(regionContains(mesh, Eigen::Vector3d(1.5, 2.5, 3.5)));  // x + y + z = 1.5
  EXPECT_FALSE(regionContains(mesh, Eigen::Vector3d(0.9, 2.1, 3.1)));  // x < 0
  EXPECT_DOUBLE_EQ(regionDistance(mesh, Eigen::Vector3d(1.2, 2.2, 3.2)), 0.0);
  // (1, 1, 1) locally: 2 / sqrt(3) beyond the face x + y + z = 1, which is also its distance
  // to the tetrahedron (its projection (1/3, 1/3, 1/3) lies on that face).
  EXPECT_NEAR(regionDistance(mesh, Eigen::Vector3d(2, 3, 4)), 2 / std::sqrt(3.0), 1e-9);
  // (-1, -1, -1): the bound is the largest plane violation (1), below the true distance sqrt 3.
  EXPECT_NEAR(regionDistance(mesh, Eigen::Vector3d(0, 1, 2)), 1.0, 1e-9);
  EXPECT_THROW((void)RegionShape::mesh({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}}, at), Error);
  std::vector<Eigen::Vector3d> l;
  for (const double z : {0.0, 1.0}) {
    for (const auto& [x, y] :
         std::vector<std::pair<double, double>>{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}}) {
      l.emplace_back(x, y, z);
    }
  }
  const RegionShape lShape = RegionShape::mesh(l, Eigen::Isometry3d::Identity());
  EXPECT_TRUE(regionContains(lShape, Eigen::Vector3d(1.4, 1.4, 0.5)));   // the notch: x + y < 3
  EXPECT_FALSE(regionContains(lShape, Eigen::Vector3d(1.6, 1.6, 0.5)));  // x + y > 3
}

TEST(PositionRegion, BoxIsClosedAndRotated) {
  const RegionShape box = shape(RegionShape::Type::kBox, {0.2, 0.4, 0.6}, {1, 0, 0}, rz(kPi / 2));
  // Rotated by 90 degrees about z: the box spans 0.4 along x and 0.2 along y.
  EXPECT_TRUE(regionContains(box, {1.15, 0, 0}));
  EXPECT_FALSE(regionContains(box, {1, 0.15, 0}));
  EXPECT_TRUE(regionContains(box, {1, 0.0999, 0.3}));
  EXPECT_FALSE(regionContains(box, {1, 0, 0.3001}));
  const RegionShape axisAligned = shape(RegionShape::Type::kBox, {0.25, 0.5, 1.0}, {1, 0, 0});
  EXPECT_TRUE(regionContains(axisAligned, {1.125, 0.25, 0.5}));  // a corner (exact in binary)
  EXPECT_DOUBLE_EQ(regionDistance(axisAligned, {1.5, 0, 0}), 0.375);
  EXPECT_NEAR(regionDistance(axisAligned, {1.125 + 0.3, 0.25 + 0.4, 0}), 0.5, 1e-12);
  EXPECT_EQ(regionDistance(axisAligned, {1.1, 0.1, 0.1}), 0.0);
}

TEST(PositionRegion, SphereAndCylinder) {
  // On the surface (exact in binary) is inside.
  const RegionShape sphere = shape(RegionShape::Type::kSphere, {0.625, 0, 0}, {0, 0, 1});
  EXPECT_TRUE(regionContains(sphere, {0.375, 0.5, 1}));
  EXPECT_FALSE(regionContains(sphere, {0.375, 0.5, 1.01}));
  EXPECT_NEAR(regionDistance(sphere, {0, 0, 2}), 0.375, 1e-15);
  // Cylinder of radius 0.1, height 0.4, its axis along world x (rotated about y).
  const RegionShape cyl =
      shape(RegionShape::Type::kCylinder, {0.1, 0.4, 0}, {0, 0, 0}, ry(kPi / 2));
  EXPECT_TRUE(regionContains(cyl, {0.19, 0.05, 0.05}));
  EXPECT_FALSE(regionContains(cyl, {0.21, 0, 0}));
  EXPECT_FALSE(regionContains(cyl, {0, 0.08, 0.08}));
  EXPECT_NEAR(regionDistance(cyl, {0.5, 0.4, 0}), std::hypot(0.3, 0.3), 1e-12);
}

OrientationGoal orientation(OrientationParameterization p, Eigen::Vector3d tolerance,
                            const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  OrientationGoal g;
  g.link = "l";
  g.orientation = q;
  g.tolerance = tolerance;
  g.parameterization = p;
  return g;
}

TEST(OrientationConstraint, RotationVector) {
  const Eigen::Quaterniond desired(Eigen::AngleAxisd(1.0, Eigen::Vector3d(1, 2, 2) / 3));
  const Eigen::Matrix3d r =
      desired.toRotationMatrix() * Eigen::AngleAxisd(0.3, Eigen::Vector3d(0, -0.6, 0.8)).matrix();
  const auto rv = OrientationParameterization::kRotationVector;
  const Eigen::Vector3d e = orientationError(orientation(rv, {0, 0, 0}, desired), r);
  EXPECT_NEAR(e[0], 0.0, 1e-12);
  EXPECT_NEAR(e[1], 0.18, 1e-12);
  EXPECT_NEAR(e[2], 0.24, 1e-12);
  EXPECT_TRUE(orientationSatisfied(orientation(rv, {0.01, 0.19, 0.25}, desired), r));
  EXPECT_FALSE(orientationSatisfied(orientation(rv, {0.01, 0.17, 0.25}, desired), r));
  EXPECT_FALSE(orientationSatisfied(orientation(rv, {0.01, 0.19, 0.23}, desired), r));
}

TEST(OrientationConstraint, XyzEulerAngles) {
  const auto xyz = OrientationParameterization::kXyzEulerAngles;
  const Eigen::Vector3d e =
      orientationError(orientation(xyz, {0, 0, 0}), rx(0.1) * ry(-0.2) * rz(0.3));
  EXPECT_NEAR(e[0], 0.1, 1e-12);
  EXPECT_NEAR(e[1], 0.2, 1e-12);
  EXPECT_NEAR(e[2], 0.3, 1e-12);
  // Wrapping: 3.5 rad about x is -2.78 rad.
  EXPECT_NEAR(orientationError(orientation(xyz, {0, 0, 0}), rx(3.5))[0], 2 * kPi - 3.5, 1e-12);
  // A rotation by 0.6 about (1, 1, 0)/sqrt(2): a rotation vector without z, but a yaw of
  // atan2(1 - cos 0.6, 1 + cos 0.6) in XYZ Euler angles.
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 1, 0).normalized()).matrix();
  const Eigen::Vector3d tol(0.5, 0.5, 0.05);
  EXPECT_TRUE(
      orientationSatisfied(orientation(OrientationParameterization::kRotationVector, tol), r));
  EXPECT_FALSE(orientationSatisfied(orientation(xyz, tol), r));
  EXPECT_NEAR(orientationError(orientation(xyz, tol), r)[2],
              std::atan2(1 - std::cos(0.6), 1 + std::cos(0.6)), 1e-12);
}

TEST(OrientationConstraint, PitchSingularity) {
  const auto xyz = OrientationParameterization::kXyzEulerAngles;
  const Eigen::Matrix3d r = ry(kPi / 2) * rz(0.3);
  // The combined angle 0.3 is roll while within the z tolerance, yaw otherwise.
  const Eigen::Vector3d small = orientationError(orientation(xyz, {0, 0, 0.1}), r);
  EXPECT_NEAR(small[0], 0.0, 1e-12);
  EXPECT_NEAR(small[1], kPi / 2, 1e-12);
  EXPECT_NEAR(small[2], 0.3, 1e-12);
  const Eigen::Vector3d large = orientationError(orientation(xyz, {0, 0, 0.5}), r);
  EXPECT_NEAR(large[0], 0.3, 1e-12);
  EXPECT_NEAR(large[2], 0.0, 1e-12);
}

const std::vector<std::string> kPandaJoints = {"panda_joint1", "panda_joint2", "panda_joint3",
                                               "panda_joint4", "panda_joint5", "panda_joint6",
                                               "panda_joint7"};

RobotModel panda() {
  return RobotModel::fromUrdfFile(robotDataDirectory() + "/panda.urdf", kPandaJoints);
}

struct HandGoal {
  State q0;
  std::vector<PositionGoal> positions;
  std::vector<OrientationGoal> orientations;
};

/// A box of edge 2 cm around the pose of the hand (offset 0.1 m along z) at a configuration, and
/// an orientation tolerance of 0.05 rad per axis.
HandGoal handGoal(const RobotModel& m, OrientationParameterization p) {
  HandGoal g;
  g.q0 = State(7);
  g.q0 << 0.3, -0.4, 0.2, -2.0, 0.1, 1.8, 0.6;
  const KinematicChain chain(m, "panda_hand", Eigen::Isometry3d(Eigen::Translation3d(0, 0, 0.1)));
  const Eigen::Isometry3d pose = chain.pose(g.q0);
  PositionGoal pg;
  pg.link = "panda_hand";
  pg.offset = Eigen::Vector3d(0, 0, 0.1);
  pg.region = {shape(RegionShape::Type::kBox, {0.02, 0.02, 0.02}, pose.translation())};
  OrientationGoal og = orientation(p, {0.05, 0.05, 0.05}, Eigen::Quaterniond(pose.linear()));
  og.link = "panda_hand";
  g.positions = {pg};
  g.orientations = {og};
  return g;
}

TEST(PoseGoal, SamplesMeetTheConstraintsAndBoundTheDistance) {
  const RobotModel m = panda();
  for (const auto p : {OrientationParameterization::kXyzEulerAngles,
                       OrientationParameterization::kRotationVector}) {
    const HandGoal h = handGoal(m, p);
    const PoseGoal goal(m, h.positions, h.orientations);
    EXPECT_TRUE(goal.isSatisfied(h.q0));
    EXPECT_TRUE(goal.isSatisfied(goal.representative()));
    EXPECT_FALSE(goal.isPointGoal());
    Rng rng(3);
    std::vector<State> samples;
    State s(7);
    for (int k = 0; k < 40; ++k) {
      goal.sample(rng, s);
      EXPECT_TRUE(goal.satisfies(s));
      EXPECT_TRUE((s.array() >= m.lower().array()).all() && (s.array() <= m.upper().array()).all());
      samples.push_back(s);
    }
    // Several distinct goal states (inverse kinematics from random seeds).
    int distinct = 0;
    for (const State& x : samples) distinct += (x - samples.front()).norm() > 1e-3 ? 1 : 0;
    EXPECT_GT(distinct, 20);
    // distance() is positive outside and at most the distance to any goal state.
    Rng other(4);
    for (int k = 0; k < 200; ++k) {
      State x(7);
      for (int j = 0; j < 7; ++j) x[j] = other.uniform(m.lower()[j], m.upper()[j]);
      const double d = goal.distance(x);
      EXPECT_EQ(d == 0.0, goal.satisfies(x));
      for (const State& g : samples) EXPECT_LE(d, (x - g).norm());
    }
  }
}

// sampleNear: inverse kinematics from the seed lands on a goal state near it. Seeds are goal
// states of the box moved by up to 0.1 rad per joint; the solution is then within the seed's
// distance to that goal state plus the region's slack, and far nearer than the goal's samples
// drawn from random seeds.
TEST(PoseGoal, SampleNearFindsAGoalStateNearTheSeed) {
  const RobotModel m = panda();
  const HandGoal h = handGoal(m, OrientationParameterization::kRotationVector);
  const PoseGoal goal(m, h.positions, h.orientations);
  Rng rng(5);
  State seed(7), near(7), far(7);
  double nearSum = 0.0, farSum = 0.0;
  for (int k = 0; k < 30; ++k) {
    for (int j = 0; j < 7; ++j) seed[j] = h.q0[j] + rng.uniform(-0.1, 0.1);
    ASSERT_TRUE(goal.sampleNear(seed, rng, near)) << k;
    EXPECT_TRUE(goal.satisfies(near));
    EXPECT_LT((near - seed).norm(), (h.q0 - seed).norm() + 0.1) << k;
    goal.sample(rng, far);
    nearSum += (near - seed).norm();
    farSum += (far - seed).norm();
  }
  EXPECT_LT(nearSum, 0.25 * farSum);
}

TEST(PoseGoal, DeterministicPerSeedAndPositionOnly) {
  const RobotModel m = panda();
  HandGoal h = handGoal(m, OrientationParameterization::kRotationVector);
  const PoseGoal a(m, h.positions, h.orientations), b(m, h.positions, h.orientations);
  EXPECT_EQ(a.representative(), b.representative());
  Rng ra(9), rb(9);
  State sa(7), sb(7);
  for (int k = 0; k < 5; ++k) {
    a.sample(ra, sa);
    b.sample(rb, sb);
    EXPECT_EQ(sa, sb);
  }
  const PoseGoal positionOnly(m, h.positions, {});
  Rng r(1);
  positionOnly.sample(r, sa);
  EXPECT_TRUE(positionOnly.satisfies(sa));
  const PoseGoal orientationOnly(m, {}, h.orientations);
  orientationOnly.sample(r, sa);
  EXPECT_TRUE(orientationOnly.satisfies(sa));
}

TEST(PoseGoal, Errors) {
  const RobotModel m = panda();
  HandGoal h = handGoal(m, OrientationParameterization::kRotationVector);
  EXPECT_THROW(PoseGoal(m, {}, {}), Error);
  auto o = h.orientations;
  o[0].link = "panda_link3";
  EXPECT_THROW(PoseGoal(m, h.positions, o), Error);
  auto p = h.positions;
  p[0].weight = 0;
  EXPECT_THROW(PoseGoal(m, p, h.orientations), Error);
  p[0].weight = std::nan("");
  EXPECT_THROW(PoseGoal(m, p, h.orientations), Error);
  p = h.positions;
  p[0].region[0].pose.translation() = Eigen::Vector3d(3, 0, 0);  // out of reach
  PoseGoalSettings fast;
  fast.ik.maxAttempts = 2;
  fast.sampleTries = 1;
  try {
    PoseGoal(m, p, h.orientations, fast);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("no configuration within the joint limits"),
              std::string::npos);
  }
  p = h.positions;
  p[0].link = "no_such_link";
  EXPECT_THROW(PoseGoal(m, p, {}), Error);
}

// The baseline of one IK configuration: the oracle draws the same solutions from the same seed,
// computes their distances to the start and picks the least; a collision test that rejects the
// nearest moves the choice to the next nearest; bad values are errors.
TEST(NearestIkGoal, PicksTheNearestValidSolution) {
  const RobotModel m = panda();
  const HandGoal h = handGoal(m, OrientationParameterization::kXyzEulerAngles);
  const PoseGoal pose(m, h.positions, h.orientations);
  const State start = State::Zero(7);
  const NearestIkGoal goal(pose, start, 16, 5);
  Rng rng(5);
  std::vector<State> drawn;
  State q(7);
  for (int k = 0; k < 16; ++k) {
    pose.sample(rng, q);
    if (pose.satisfies(q)) drawn.push_back(q);
  }
  ASSERT_EQ(goal.solutions(), drawn);
  ASSERT_GT(drawn.size(), 2U);
  std::vector<std::size_t> order(drawn.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return (drawn[a] - start).norm() < (drawn[b] - start).norm();
  });
  EXPECT_EQ(goal.representative(), drawn[order[0]]);
  EXPECT_TRUE(goal.isPointGoal());
  EXPECT_TRUE(goal.isSatisfied(drawn[order[0]]));
  EXPECT_TRUE(pose.satisfies(goal.representative()));
  const State nearest = drawn[order[0]];
  goal.prepare([&](ConstStateRef x) { return (x - nearest).norm() > 1e-12; });
  EXPECT_EQ(goal.representative(), drawn[order[1]]);
  EXPECT_THROW(goal.prepare([](ConstStateRef) { return false; }), Error);
  EXPECT_THROW(NearestIkGoal(pose, start, 0, 5), Error);
}

TEST(NearestIkGoal, ModeNames) {
  EXPECT_EQ(parsePoseGoalMode("region"), PoseGoalMode::kRegion);
  EXPECT_EQ(parsePoseGoalMode("nearest-ik"), PoseGoalMode::kNearestIk);
  try {
    (void)parsePoseGoalMode("nearest_ik");
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean 'nearest-ik'"), std::string::npos);
  }
}

}  // namespace
}  // namespace lesplan
