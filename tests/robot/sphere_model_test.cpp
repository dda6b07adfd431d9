// SphereModel and coverPrimitive: conservative covers of every primitive type (checked on points
// sampled uniformly on each surface), the shipped robots and the mesh fixture arm, link bounds,
// the spherized URDF round trip, the Monte Carlo volumes and `lesplan spherize`.
#include "lesplan/robot/sphere_model.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <sstream>

#include "convex_hull.h"
#include "lesplan/core/rng.h"
#include "lesplan/robot/register_robot_environments.h"
#include "robot_test_util.h"
#include "test_util.h"

namespace lesplan {
namespace {

using testing::TempDir;
using Type = CollisionPrimitive::Type;
using V = Eigen::Vector3d;
constexpr double kPi = std::numbers::pi;

// ---- uniform surface samples --------------------------------------------------------------

/// A point uniform in the triangle abc.
V inTriangle(const V& a, const V& b, const V& c, Rng& rng) {
  const double s = std::sqrt(rng.uniform01()), t = rng.uniform01();
  return (1 - s) * a + s * (1 - t) * b + s * t * c;
}

/// Index i with probability weights[i] / sum.
std::size_t pick(const std::vector<double>& weights, Rng& rng) {
  double total = 0;
  for (double w : weights) total += w;
  double u = rng.uniform(0, total);
  for (std::size_t i = 0; i + 1 < weights.size(); ++i) {
    if ((u -= weights[i]) < 0) return i;
  }
  return weights.size() - 1;
}

V unitDirection(Rng& rng) {
  State d(3);
  rng.unitDirection(d);
  return V(d[0], d[1], d[2]);
}

/// A point of the unit disc's boundary circle (z = 0) scaled by r.
V onCircle(double r, Rng& rng) {
  const double a = rng.uniform(0, 2 * kPi);
  return V(r * std::cos(a), r * std::sin(a), 0);
}
V inDisc(double r, Rng& rng) { return std::sqrt(rng.uniform01()) * onCircle(r, rng); }

/// The flat mesh case: a unit square (five coplanar vertices).
CollisionPrimitive flatSquare() {
  CollisionPrimitive p;
  p.type = Type::kConvexMesh;
  p.vertices = {V(0, 0, 0), V(1, 0, 0), V(1, 1, 0), V(0, 1, 0), V(0.5, 0.5, 0)};
  return p;
}

/// `n` points uniform on the primitive's surface, in the frame its origin maps to (a flat mesh:
/// uniform on its polygon).
std::vector<V> surfacePoints(const CollisionPrimitive& p, int n, std::uint64_t seed) {
  Rng rng(seed);
  const V& s = p.size;
  const double r = s.x(), l = s.y();
  std::vector<double> faceAreas;
  ConvexHull hull;
  if (p.type == Type::kConvexMesh && p.vertices.size() != flatSquare().vertices.size()) {
    hull = convexHull(p.vertices);
    for (const auto& t : hull.triangles) {
      faceAreas.push_back((hull.points[t[1]] - hull.points[t[0]])
                              .cross(hull.points[t[2]] - hull.points[t[0]])
                              .norm());
    }
  }
  std::vector<V> out;
  for (int i = 0; i < n; ++i) {
    V x = V::Zero();
    switch (p.type) {
      case Type::kSphere:
        x = r * unitDirection(rng);
        break;
      case Type::kBox: {
        const auto axis =
            static_cast<int>(pick({s.y() * s.z(), s.x() * s.z(), s.x() * s.y()}, rng));
        for (int k = 0; k < 3; ++k) x[k] = rng.uniform(-0.5, 0.5) * s[k];
        x[axis] = (rng.uniform01() < 0.5 ? -0.5 : 0.5) * s[axis];
        break;
      }
      case Type::kCylinder:
        if (pick({2 * kPi * r * l, 2 * kPi * r * r}, rng) == 0) {
          x = onCircle(r, rng) + V(0, 0, rng.uniform(-0.5, 0.5) * l);
        } else {
          x = inDisc(r, rng) + V(0, 0, (rng.uniform01() < 0.5 ? -0.5 : 0.5) * l);
        }
        break;
      case Type::kCapsule:
        if (pick({2 * kPi * r * l, 4 * kPi * r * r}, rng) == 0) {
          x = onCircle(r, rng) + V(0, 0, rng.uniform(-0.5, 0.5) * l);
        } else {
          const V d = r * unitDirection(rng);
          x = d + V(0, 0, (d.z() >= 0 ? 0.5 : -0.5) * l);
        }
        break;
      case Type::kCone:
        if (pick({kPi * r * std::hypot(r, l), kPi * r * r}, rng) == 0) {
          const V apex(0, 0, 0.5 * l);
          x = apex + std::sqrt(rng.uniform01()) * (onCircle(r, rng) + V(0, 0, -0.5 * l) - apex);
        } else {
          x = inDisc(r, rng) + V(0, 0, -0.5 * l);
        }
        break;
      case Type::kConvexMesh: {
        if (faceAreas.empty()) {  // flat: the unit square of flatSquare()
          x = V(rng.uniform01(), rng.uniform01(), 0.0);
          break;
        }
        const auto& t = hull.triangles[pick(faceAreas, rng)];
        x = inTriangle(hull.points[t[0]], hull.points[t[1]], hull.points[t[2]], rng);
        break;
      }
    }
    out.push_back(p.origin * x);
  }
  return out;
}

/// Expects every point to lie in some sphere (relative slack 1e-12 of the radius only).
void expectCovered(const std::vector<V>& points, const std::vector<Sphere>& spheres,
                   const std::string& what) {
  int uncovered = 0;
  for (const V& x : points) {
    bool in = false;
    for (const Sphere& s : spheres) in = in || (x - s.centre).norm() <= s.radius * (1 + 1e-12);
    if (!in && ++uncovered <= 3) ADD_FAILURE() << what << ": (" << x.transpose() << ") uncovered";
  }
  EXPECT_EQ(uncovered, 0) << what << ": of " << points.size() << " surface points";
}

// ---- primitives ---------------------------------------------------------------------------

Eigen::Isometry3d somePose() {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.linear() = Eigen::AngleAxisd(0.7, V(1, 2, 3).normalized()).toRotationMatrix();
  t.translation() = V(0.3, -0.2, 0.5);
  return t;
}

CollisionPrimitive primitive(Type type, const V& size) {
  CollisionPrimitive p;
  p.type = type;
  p.size = size;
  p.origin = somePose();
  return p;
}

/// An irregular hull: 40 points in a squashed ball, seeded, plus some interior points.
CollisionPrimitive irregularMesh() {
  CollisionPrimitive p = primitive(Type::kConvexMesh, V::Zero());
  Rng rng(11);
  for (int i = 0; i < 40; ++i) {
    const V d = unitDirection(rng);
    p.vertices.push_back(V(0.12 * d.x(), 0.05 * d.y() + 0.02 * d.x(), 0.08 * d.z()) *
                         rng.uniform(0.7, 1.0));
  }
  return p;
}

struct Case {
  std::string name;
  CollisionPrimitive primitive;
};

std::vector<Case> allPrimitives() {
  return {{"sphere", primitive(Type::kSphere, V(0.07, 0, 0))},
          {"box", primitive(Type::kBox, V(0.3, 0.1, 0.05))},
          {"cube", primitive(Type::kBox, V(0.2, 0.2, 0.2))},
          {"cylinder", primitive(Type::kCylinder, V(0.06, 0.2, 0))},
          {"flat disc", primitive(Type::kCylinder, V(0.2, 0.01, 0))},
          {"capsule", primitive(Type::kCapsule, V(0.05, 0.3, 0))},
          {"ball capsule", primitive(Type::kCapsule, V(0.05, 0.0, 0))},
          {"cone", primitive(Type::kCone, V(0.1, 0.25, 0))},
          {"flat cone", primitive(Type::kCone, V(0.3, 0.02, 0))},
          {"convex mesh", irregularMesh()},
          {"flat mesh", flatSquare()}};
}

TEST(CoverPrimitive, EverySurfacePointIsCovered) {
  for (const Case& c : allPrimitives()) {
    const std::vector<V> points = surfacePoints(c.primitive, 20000, 5);
    for (int budget : {1, 2, 5, 16, 64}) {
      for (double tolerance : {0.05, 0.003}) {
        const std::vector<Sphere> spheres = coverPrimitive(c.primitive, {budget, tolerance});
        const std::string what = c.name + " budget " + std::to_string(budget) + " tolerance " +
                                 std::to_string(tolerance);
        ASSERT_FALSE(spheres.empty()) << what;
        EXPECT_LE(static_cast<int>(spheres.size()), budget) << what;
        for (const Sphere& s : spheres)
          EXPECT_TRUE(s.radius > 0 && std::isfinite(s.radius)) << what;
        expectCovered(points, spheres, what);
      }
    }
  }
}

TEST(CoverPrimitive, SphereIsItselfAndMoreBudgetProtrudesLess) {
  const CollisionPrimitive ball = primitive(Type::kSphere, V(0.07, 0, 0));
  const auto s = coverPrimitive(ball, {});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].centre, ball.origin.translation());
  EXPECT_EQ(s[0].radius, 0.07);
  // A cube with enough budget meets the tolerance: no sphere point is farther than it from the
  // cube (checked on points of each sphere's surface).
  CollisionPrimitive cube = primitive(Type::kBox, V(0.2, 0.2, 0.2));
  cube.origin = Eigen::Isometry3d::Identity();
  const auto cover = coverPrimitive(cube, {1000, 0.02});
  Rng rng(3);
  double worst = 0;
  for (const Sphere& b : cover) {
    for (int i = 0; i < 200; ++i) {
      const V x = b.centre + b.radius * unitDirection(rng);
      worst = std::max(worst, (x.cwiseAbs() - V::Constant(0.1)).cwiseMax(0.0).norm());
    }
  }
  EXPECT_LE(worst, 0.02);
  EXPECT_LT(cover.size(), 1000u);
}

TEST(CoverPrimitive, DegeneratePrimitivesAndBadOptionsThrow) {
  using testing::errorOf;
  EXPECT_NE(errorOf([] {
              (void)coverPrimitive(primitive(Type::kBox, V(0.1, 0, 0.1)), {});
            }).find("box sizes must be > 0"),
            std::string::npos);
  CollisionPrimitive point;
  point.type = Type::kConvexMesh;
  point.vertices = {V(1, 1, 1), V(1, 1, 1)};
  EXPECT_NE(errorOf([&] { (void)coverPrimitive(point, {}); }).find("coincide"), std::string::npos);
  EXPECT_NE(errorOf([] {
              (void)coverPrimitive(primitive(Type::kSphere, V(1, 0, 0)), {0, 0.01});
            }).find("budget"),
            std::string::npos);
  EXPECT_NE(errorOf([] {
              (void)coverPrimitive(primitive(Type::kSphere, V(1, 0, 0)), {4, -1});
            }).find("tolerance"),
            std::string::npos);
}

TEST(ConvexHullTest, CubeWithInteriorPoints) {
  std::vector<V> points = testing::boxCorners(V::Zero(), V::Ones());
  points.push_back(V(0.5, 0.5, 0.5));
  points.push_back(V(0.5, 0.5, 1.0));  // on a face
  const ConvexHull hull = convexHull(points);
  double volume = 0;  // sum of the tetrahedra from the centre
  for (std::size_t j = 0; j < hull.triangles.size(); ++j) {
    const auto& t = hull.triangles[j];
    volume += std::abs((hull.points[t[0]] - V::Constant(0.5))
                           .dot((hull.points[t[1]] - V::Constant(0.5))
                                    .cross(hull.points[t[2]] - V::Constant(0.5)))) /
              6.0;
  }
  EXPECT_NEAR(volume, 1.0, 1e-12);
  EXPECT_NEAR(hull.depth(V::Constant(0.5)), 0.5, 1e-12);
  EXPECT_LE(hull.slack, 1e-12);
}

// ---- robots -------------------------------------------------------------------------------

/// Every link's primitives' surfaces covered by its spheres, budgets respected, bounds contain
/// every sphere.
void expectRobotCovered(const RobotModel& robot, const SphereGenerationOptions& options) {
  const SphereModel model = SphereModel::fromRobot(robot, options);
  ASSERT_EQ(model.numLinks(), robot.numLinks());
  EXPECT_FALSE(model.exact());
  int total = 0;
  for (int i = 0; i < robot.numLinks(); ++i) {
    const RobotLink& link = robot.links()[static_cast<std::size_t>(i)];
    const auto& spheres = model.spheres(i);
    total += static_cast<int>(spheres.size());
    int budget = 0;
    for (const CollisionPrimitive& p : link.collisions) {
      budget += p.type == Type::kSphere ? 1 : options.budget;
      expectCovered(surfacePoints(p, 2000, 9), spheres, robot.name() + " " + link.name);
    }
    EXPECT_LE(static_cast<int>(spheres.size()), budget) << link.name;
    const Sphere& b = model.bound(i);
    if (spheres.empty()) {
      EXPECT_EQ(b.radius, 0.0) << link.name;
    }
    for (const Sphere& s : spheres) {
      EXPECT_LE((s.centre - b.centre).norm() + s.radius, b.radius) << link.name;
    }
  }
  EXPECT_EQ(model.numSpheres(), total);
}

TEST(SphereModelTest, ShippedRobotsAndTheMeshArmAreCovered) {
  for (const char* name : {"panda.urdf", "baxter.urdf"}) {
    const RobotModel robot = RobotModel::loadUrdfFile(robotDataDirectory() + "/" + name);
    expectRobotCovered(robot, {8, 0.01});
    expectRobotCovered(robot, {1, 0.01});
  }
  const RobotModel arm =
      RobotModel::loadUrdfFile((testing::fixturePackage() / "urdf/lesplan_test_arm.urdf").string(),
                               {{testing::testDataDir().string()}});
  expectRobotCovered(arm, {8, 0.01});
  expectRobotCovered(arm, {32, 0.002});
}

TEST(SphereModelTest, ShippedSpherizedRobotsCoverTheirOriginals) {
  for (const std::string name : {"panda", "baxter"}) {
    const RobotModel original =
        RobotModel::loadUrdfFile(robotDataDirectory() + "/" + name + ".urdf");
    const RobotModel spheres =
        RobotModel::loadUrdfFile(robotDataDirectory() + "/" + name + "-spheres.urdf");
    const SphereModel model = SphereModel::fromRobot(spheres);
    EXPECT_TRUE(model.exact()) << name;
    ASSERT_EQ(spheres.numLinks(), original.numLinks()) << name;
    for (int i = 0; i < original.numLinks(); ++i) {
      const RobotLink& link = original.links()[static_cast<std::size_t>(i)];
      EXPECT_EQ(spheres.links()[static_cast<std::size_t>(i)].name, link.name);
      for (const CollisionPrimitive& p : link.collisions) {
        expectCovered(surfacePoints(p, 2000, 13), model.spheres(i), name + " " + link.name);
      }
    }
  }
}

TEST(SphereModelTest, ACylinderWithEndSpheresIsCoveredAsACapsule) {
  const RobotModel robot = RobotModel::loadUrdfString(R"(<robot name="capsule"><link name="a">
    <collision><geometry><cylinder radius="0.06" length="0.12"/></geometry></collision>
    <collision><origin xyz="0 0 -0.06"/><geometry><sphere radius="0.06"/></geometry></collision>
    <collision><origin xyz="0 0 0.06"/><geometry><sphere radius="0.06"/></geometry></collision>
  </link></robot>)");
  // The lateral surface only: two slices of radius sqrt(0.06^2 + 0.03^2) (protrusion 0.0071
  // against the capsule; one slice would reach 0.025 beyond it).
  const SphereModel model = SphereModel::fromRobot(robot, {8, 0.01});
  const std::vector<Sphere>& s = model.spheres(0);
  ASSERT_EQ(s.size(), 4u);
  EXPECT_NEAR(s[0].radius, std::hypot(0.06, 0.03), 1e-15);
  EXPECT_NEAR(s[0].centre.z(), -0.03, 1e-15);
  EXPECT_NEAR(s[1].centre.z(), 0.03, 1e-15);
  for (const CollisionPrimitive& p : robot.links()[0].collisions) {
    expectCovered(surfacePoints(p, 20000, 3), s, "capsule");
  }
}

const char* kTwoLinks = R"(<?xml version="1.0"?>
<robot name="two">
  <link name="a">
    <visual><geometry><box size="1 1 1"/></geometry></visual>
    <collision><origin xyz="0 0 0.1" rpy="0.3 0.2 0.1"/><geometry><box size="0.2 0.1 0.3"/></geometry></collision>
    <collision><origin xyz="0.1 0 0"/><geometry><cylinder radius="0.05" length="0.2"/></geometry></collision>
  </link>
  <link name="b">
    <collision><origin xyz="0.1 0.2 0.3"/><geometry><sphere radius="0.1"/></geometry></collision>
  </link>
  <link name="c"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="k" type="fixed"><parent link="b"/><child link="c"/></joint>
</robot>
)";

void expectSameSpheres(const SphereModel& a, const SphereModel& b) {
  ASSERT_EQ(a.numLinks(), b.numLinks());
  for (int i = 0; i < a.numLinks(); ++i) {
    ASSERT_EQ(a.spheres(i).size(), b.spheres(i).size()) << "link " << i;
    for (std::size_t k = 0; k < a.spheres(i).size(); ++k) {
      EXPECT_EQ(a.spheres(i)[k].centre, b.spheres(i)[k].centre) << "link " << i;
      EXPECT_EQ(a.spheres(i)[k].radius, b.spheres(i)[k].radius) << "link " << i;
    }
  }
}

TEST(SpherizedUrdf, RoundTripGivesTheSameSpheresAndIsExact) {
  const RobotModel robot = RobotModel::loadUrdfString(kTwoLinks);
  const SphereModel model = SphereModel::fromRobot(robot, {6, 0.01});
  EXPECT_FALSE(model.exact());
  const std::string xml = spherizedUrdf(kTwoLinks, robot, model, " made by a test ");
  EXPECT_NE(xml.find("<!-- made by a test -->"), std::string::npos);
  EXPECT_NE(xml.find("<visual>"), std::string::npos);
  EXPECT_EQ(xml.find("<box"), xml.find("<box size=\"1 1 1\"/>"));  // only the visual box is left
  EXPECT_EQ(xml.find("<cylinder"), std::string::npos);
  const RobotModel back = RobotModel::loadUrdfString(xml);
  EXPECT_EQ(back.numLinks(), robot.numLinks());
  EXPECT_EQ(back.links()[1].jointName, "j");
  const SphereModel again = SphereModel::fromRobot(back);
  EXPECT_TRUE(again.exact());
  expectSameSpheres(model, again);
  // A URDF of spheres only: exact, and written back unchanged in its spheres.
  const std::string twice = spherizedUrdf(xml, back, again);
  expectSameSpheres(again, SphereModel::fromRobot(RobotModel::loadUrdfString(twice)));
}

TEST(SpherizedUrdf, ShippedRobotsRoundTrip) {
  for (const char* name : {"panda.urdf", "baxter.urdf"}) {
    const std::string path = robotDataDirectory() + "/" + name;
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    const RobotModel robot = RobotModel::loadUrdfFile(path);
    const SphereModel model = SphereModel::fromRobot(robot, {8, 0.01});
    const RobotModel back = RobotModel::loadUrdfString(spherizedUrdf(text.str(), robot, model));
    expectSameSpheres(model, SphereModel::fromRobot(back));
    EXPECT_EQ(back.links().size(), robot.links().size());
  }
}

// ---- volumes ------------------------------------------------------------------------------

TEST(Volumes, SphereAndBox) {
  const RobotModel robot = RobotModel::loadUrdfString(kTwoLinks);
  const SphereModel model = SphereModel::fromRobot(robot, {6, 0.01});
  const VolumeEstimateOptions options{400000, 7};
  const std::vector<LinkVolumes> v = estimateVolumes(robot, model, options);
  ASSERT_EQ(v.size(), 3u);
  // Link b: one sphere of radius 0.1 in a box of side 0.2: standard error of the volume
  // 0.008 sqrt(p (1 - p) / n), p = pi / 6.
  const double ball = 4.0 / 3.0 * kPi * 0.001;
  const double error = 0.008 * std::sqrt((kPi / 6) * (1 - kPi / 6) / 400000.0);
  EXPECT_EQ(v[1].link, "b");
  EXPECT_EQ(v[1].spheres, 1);
  EXPECT_NEAR(v[1].originalVolume, ball, 4 * error);
  EXPECT_NEAR(v[1].sphereVolume, ball, 4 * error);
  EXPECT_LE(v[1].addedVolume, 1e-9);
  EXPECT_EQ(v[2].spheres, 0);
  EXPECT_EQ(v[2].sphereVolume, 0.0);
  // Link a: the spheres contain the box and the cylinder.
  EXPECT_EQ(v[0].primitives, 2);
  EXPECT_GE(v[0].sphereVolume, 0.2 * 0.1 * 0.3);
  EXPECT_GE(v[0].sphereVolume, v[0].originalVolume);
  EXPECT_NEAR(v[0].sphereVolume - v[0].addedVolume, v[0].originalVolume, 1e-12);
  EXPECT_EQ(estimateVolumes(robot, model, options)[0].addedVolume, v[0].addedVolume);  // seeded
}

TEST(Volumes, PrimitiveSolidsHaveTheirVolumes) {
  Rng rng(2);
  for (const Case& c : allPrimitives()) {
    if (c.name == "flat mesh") continue;
    const PrimitiveSolid solid(c.primitive);
    const V& s = c.primitive.size;
    double expected = 0, half = 0;  // closed forms, and a box half-side around the primitive
    switch (c.primitive.type) {
      case Type::kSphere:
        expected = 4.0 / 3 * kPi * std::pow(s.x(), 3), half = s.x();
        break;
      case Type::kBox:
        expected = s.prod(), half = 0.5 * s.norm();
        break;
      case Type::kCylinder:
        expected = kPi * s.x() * s.x() * s.y(), half = std::hypot(s.x(), s.y());
        break;
      case Type::kCapsule:
        expected = kPi * s.x() * s.x() * (s.y() + 4.0 / 3 * s.x()), half = s.x() + s.y();
        break;
      case Type::kCone:
        expected = kPi * s.x() * s.x() * s.y() / 3, half = std::hypot(s.x(), s.y());
        break;
      case Type::kConvexMesh:
        expected = -1, half = 0.2;
        break;
    }
    const int n = 200000;
    int in = 0;
    for (int i = 0; i < n; ++i) {
      const V x = c.primitive.origin.translation() +
                  V(rng.uniform(-half, half), rng.uniform(-half, half), rng.uniform(-half, half));
      in += solid.contains(x);
    }
    const double box = std::pow(2 * half, 3), p = static_cast<double>(in) / n;
    if (expected > 0) {
      EXPECT_NEAR(box * p, expected, 5 * box * std::sqrt(p * (1 - p) / n)) << c.name;
    }
    EXPECT_GT(in, 0) << c.name;
  }
}

// ---- the command line ---------------------------------------------------------------------

/// Runs `lesplan <args>`.
testing::CommandResult runCli(const std::string& args) {
  return testing::runCommand(std::string(LESPLAN_CLI_PATH) + " " + args);
}

TEST(SpherizeCommand, WritesALoadableUrdf) {
  TempDir tmp("spherize_cli");
  const std::string panda = robotDataDirectory() + "/panda.urdf";
  const std::string out = (tmp / "panda-spheres.urdf").string();
  const testing::CommandResult r =
      runCli("spherize " + panda + " -o " + out + " --budget 6 --tolerance 0.01 --samples 2000");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("panda_link0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("total"), std::string::npos) << r.output;
  const RobotModel robot = RobotModel::loadUrdfFile(out);
  const SphereModel model = SphereModel::fromRobot(robot);
  EXPECT_TRUE(model.exact());
  expectSameSpheres(model, SphereModel::fromRobot(RobotModel::loadUrdfFile(panda), {6, 0.01}));
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("Generated by: lesplan spherize"), std::string::npos);
}

TEST(SpherizeCommand, PackagePathsMayPrecedeTheUrdf) {
  TempDir tmp("spherize_cli_arm");
  const std::string out = (tmp / "arm.urdf").string();
  const testing::CommandResult r = runCli(
      "spherize -p " + tmp.path().string() + " --package-path " + testing::testDataDir().string() +
      " " + (testing::fixturePackage() / "urdf/lesplan_test_arm.urdf").string() + " -o " + out +
      " --samples 1000");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_TRUE(SphereModel::fromRobot(RobotModel::loadUrdfFile(out)).exact());
  std::ifstream in(out);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find(" -p " + tmp.path().string() + " -p "), std::string::npos);
}

TEST(SpherizeCommand, BadInputIsOneLineAndStatus2) {
  const std::string panda = robotDataDirectory() + "/panda.urdf";
  for (const std::string& args :
       {"spherize " + panda + " --budget 0", "spherize " + panda + " --tolerance -0.5",
        std::string("spherize /no/such/robot.urdf")}) {
    const testing::CommandResult r = runCli(args);
    EXPECT_EQ(r.status, 2) << args << ": " << r.output;
    ASSERT_FALSE(r.output.empty()) << args;
    EXPECT_EQ(r.output.find('\n'), r.output.size() - 1) << args << ": " << r.output;
  }
}

}  // namespace
}  // namespace lesplan
