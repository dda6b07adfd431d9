// The bullet backend on the scene entries the sphere backend is tested against: point clouds
// (one sphere obstacle per point) and capsules, with and without padding; and both backends on a
// padded capsule's and cylinder's ends along their axes, at contact positions computed by hand.
#include <gtest/gtest.h>

#include "lesplan/collision/bullet_collision_checker.h"
#include "lesplan/collision/sphere_collision_checker.h"
#include "lesplan/robot/allowed_collision_matrix.h"
#include "lesplan/robot/robot_world.h"

namespace lesplan {
namespace {

/// A ball of radius 0.1 on a prismatic joint along the world x axis, q in [-2, 2].
constexpr const char* kSliderUrdf = R"(<?xml version="1.0"?>
<robot name="slider">
  <link name="base"/>
  <link name="ball">
    <collision><geometry><sphere radius="0.1"/></geometry></collision>
  </link>
  <joint name="slide" type="prismatic">
    <parent link="base"/><child link="ball"/>
    <axis xyz="1 0 0"/><limit lower="-2" upper="2" effort="1" velocity="1"/>
  </joint>
</robot>)";

RobotWorld sliderWorld(const std::string& sceneYaml, double padding) {
  RobotModel robot = RobotModel::fromUrdfString(kSliderUrdf, {"slide"});
  AllowedCollisionMatrix allowed = adjacentLinkPairs(robot);
  return {std::move(robot), Scene::fromYamlString(sceneYaml), padding, 0.01, std::move(allowed)};
}

State at(double x) { return State::Constant(1, x); }

// Points at x = 1 (radius 0.05) and x = -1 (its own radius 0.2); the ball's surface is 0.1 from q.
constexpr const char* kCloud =
    "obstacles:\n"
    "  - {name: cloud, type: points, radius: 0.05, points: [[0, 1, 0], [1, 0, 0], "
    "[-1, 0, 0, 0.2]]}\n";

TEST(BulletScene, PointCloudPointsAreSphereObstacles) {
  const RobotWorld world = sliderWorld(kCloud, 0.0);
  BulletCollisionChecker c(world, world.resolution());
  EXPECT_EQ(c.numObjects(), 1 + 3);
  EXPECT_TRUE(c.isValid(at(0)));
  EXPECT_TRUE(c.isValid(at(0.84)));   // 0.16 from the point: gap 0.01
  EXPECT_FALSE(c.isValid(at(0.86)));  // 0.14: overlap 0.01
  EXPECT_FALSE(c.isValid(at(1)));
  EXPECT_TRUE(c.isValid(at(1.16)));
  EXPECT_TRUE(c.isValid(at(-0.69)));  // the per-point radius 0.2 overrides 0.05
  EXPECT_FALSE(c.isValid(at(-0.71)));
  const auto contact = c.findContact(at(0.9));
  ASSERT_TRUE(contact.has_value());
  EXPECT_EQ(contact->first, "ball");
  EXPECT_EQ(contact->second, "cloud[1]");
  EXPECT_EQ(c.findContact(at(-0.8))->second, "cloud[2]");
  EXPECT_FALSE(c.findContact(at(0)).has_value());
}

TEST(BulletScene, PointCloudGrowsByThePadding) {
  const RobotWorld world = sliderWorld(kCloud, 0.02);
  BulletCollisionChecker c(world, world.resolution());
  EXPECT_TRUE(c.isValid(at(0.82)));   // 0.18 from the point: gap 0.01 to 0.1 + 0.05 + 0.02
  EXPECT_FALSE(c.isValid(at(0.84)));  // free without padding
  EXPECT_FALSE(c.isValid(at(-0.69)));
  EXPECT_TRUE(c.isValid(at(-0.67)));
}

// A capsule along x from x = -1.2 to -0.8 (radius 0.05): it reaches x = -0.75 on its axis (the
// rounded end), and y = 0.05 around its segment.
constexpr const char* kCapsule =
    "obstacles:\n"
    "  - {name: rod, type: capsule, radius: 0.05, length: 0.4, centre: [-1, 0, 0], "
    "rpy: [0, 1.5707963267948966, 0]}\n";

TEST(BulletScene, CapsuleWithPadding) {
  const RobotWorld bare = sliderWorld(kCapsule, 0.0);
  BulletCollisionChecker c(bare, bare.resolution());
  EXPECT_TRUE(c.isValid(at(-0.64)));   // ball from -0.74: gap 0.01 to the cap
  EXPECT_FALSE(c.isValid(at(-0.66)));  // overlap 0.01
  EXPECT_EQ(c.findContact(at(-0.7))->second, "rod");
  const RobotWorld padded = sliderWorld(kCapsule, 0.03);
  BulletCollisionChecker p(padded, padded.resolution());
  EXPECT_FALSE(p.isValid(at(-0.64)));  // the cap grows to -0.72
  EXPECT_TRUE(p.isValid(at(-0.61)));
  EXPECT_FALSE(p.isValid(at(-0.63)));
}

// Along its axis, a capsule grows by the padding at its rounded end (it is a segment's
// Minkowski sum with a ball: padding grows its radius) and a cylinder at its flat end (boxes and
// cylinders grow by the padding in every direction). The capsule of kCapsule ends at x = -0.75
// (-0.72 padded by 0.03), so the ball of radius 0.1 touches it at q = -0.65 (-0.62); a cylinder
// of radius 0.05 along x from x = 0.8 to 1.2 ends at 0.8 (0.77), touched at q = 0.7 (0.67).
// Both backends give these answers, 0.01 either side of contact.
constexpr const char* kRodAndPost =
    "obstacles:\n"
    "  - {name: rod, type: capsule, radius: 0.05, length: 0.4, centre: [-1, 0, 0], "
    "rpy: [0, 1.5707963267948966, 0]}\n"
    "  - {name: post, type: cylinder, radius: 0.05, length: 0.4, centre: [1, 0, 0], "
    "rpy: [0, 1.5707963267948966, 0]}\n";

void expectEndsAt(CollisionChecker& c, double capsuleContact, double cylinderContact) {
  EXPECT_TRUE(c.isValid(at(capsuleContact + 0.01)));
  EXPECT_FALSE(c.isValid(at(capsuleContact - 0.01)));
  EXPECT_TRUE(c.isValid(at(cylinderContact - 0.01)));
  EXPECT_FALSE(c.isValid(at(cylinderContact + 0.01)));
}

TEST(BulletAndSpheres, PaddingGrowsCapsuleAndCylinderEndsAlongTheAxis) {
  for (const double padding : {0.0, 0.03}) {
    SCOPED_TRACE("padding " + std::to_string(padding));
    const RobotWorld world = sliderWorld(kRodAndPost, padding);
    BulletCollisionChecker bullet(world, world.resolution());
    SphereCollisionChecker spheres(world);
    ASSERT_EQ(spheres.numObstacles(), 2);
    for (CollisionChecker* c :
         {static_cast<CollisionChecker*>(&bullet), static_cast<CollisionChecker*>(&spheres)}) {
      expectEndsAt(*c, -0.65 + padding, 0.7 - padding);
      EXPECT_TRUE(c->isValid(at(0)));
    }
  }
}

}  // namespace
}  // namespace lesplan
