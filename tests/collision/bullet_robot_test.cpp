// The bullet backend on the paper's manipulator scenes, the robot environments and boxes-2d.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "lesplan/collision/bullet_collision_checker.h"
#include "lesplan/collision/cgal_collision_checker.h"
#include "lesplan/collision/register_collision.h"
#include "lesplan/core/goal.h"
#include "lesplan/core/registry.h"
#include "lesplan/robot/register_robot_environments.h"

namespace lesplan {
namespace {

State vec(std::initializer_list<double> v) {
  State s(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) s[i++] = x;
  return s;
}

struct Loaded {
  std::unique_ptr<Environment> env;
  const RobotWorld* world;
};

Loaded load(const std::string& name) {
  Registries r;
  registerRobotEnvironments(r);
  auto env = r.environments.create(name, {});
  const auto* world = dynamic_cast<const RobotWorld*>(env->geometry.get());
  return {std::move(env), world};
}

bool isObstacle(const RobotWorld& w, const std::string& name) {
  for (const auto& o : w.scene().obstacles) {
    if (o.name == name) return true;
  }
  return false;
}

enum class Hit { kFree, kScene, kSelf };
Hit classify(BulletCollisionChecker& c, const RobotWorld& w, const State& q) {
  const auto contact = c.findContact(q);
  if (!contact) return Hit::kFree;
  return isObstacle(w, contact->first) || isObstacle(w, contact->second) ? Hit::kScene : Hit::kSelf;
}

TEST(PandaShelf, EnvironmentAsPublished) {
  auto [env, world] = load("panda-shelf");
  ASSERT_NE(world, nullptr);
  EXPECT_EQ(env->name, "panda-shelf");
  EXPECT_DOUBLE_EQ(env->defaultEta, 1.2);
  EXPECT_EQ(env->defaultCollision, "bullet");
  EXPECT_EQ(env->problem.space.dimension(), 7);
  EXPECT_EQ(env->problem.space.lower(), world->robot().lower());
  EXPECT_EQ(env->problem.objective->name(), "path-length");
  EXPECT_DOUBLE_EQ(world->padding(), 0.004);
  EXPECT_EQ(world->scene().obstacles.size(), 6u);
  EXPECT_TRUE(world->hasStoredAllowedCollisions());
}

TEST(PandaShelf, StartAndGoalValidPublishedPairInCollision) {
  auto [env, world] = load("panda-shelf");
  BulletCollisionChecker c(*world, world->resolution());
  EXPECT_TRUE(c.isValid(env->problem.start));
  EXPECT_TRUE(c.isValid(env->problem.goal->representative()));
  EXPECT_FALSE(c.isValidMotion(env->problem.start, env->problem.goal->representative()));
  // The published pair (replaced, see panda-shelf.yaml): the arm in the padded bottom shelf.
  const State publishedStart = vec({1.9, -1.7, -2, -1.7, -0.8, 3.0, 0.95});
  const State publishedGoal = vec({1.83, 1.76, -1.33, -1.65, 1.67, 1.86, 0.93});
  EXPECT_TRUE(env->problem.space.contains(publishedStart));
  EXPECT_TRUE(env->problem.space.contains(publishedGoal));
  EXPECT_FALSE(c.isValid(publishedStart));  // a start in collision: the planner rejects it
  EXPECT_FALSE(c.isValid(publishedGoal));
  EXPECT_TRUE(c.findContact(publishedStart).has_value());
}

TEST(PandaShelf, KnownFreeSceneAndSelfCollisions) {
  auto [env, world] = load("panda-shelf");
  BulletCollisionChecker c(*world, world->resolution());
  EXPECT_EQ(classify(c, *world, vec({1.57, -0.3, 0, -2, 0, 1.8, 0.785})), Hit::kFree);
  // "ready" pose: the hand is in the shelf at z = 0.6.
  EXPECT_EQ(classify(c, *world, vec({0, -0.785, 0, -2.356, 0, 1.571, 0.785})), Hit::kScene);
  // Leaning forward into the bottom shelf.
  EXPECT_EQ(classify(c, *world, vec({0, 1.5, 0, -1.2, 0, 1.5, 0})), Hit::kScene);
  // Wrist folded back onto the forearm (link 7 into link 5).
  EXPECT_EQ(classify(c, *world, vec({0, -0.3, 0, -3, 0, 3.6, 0})), Hit::kSelf);
  const auto contact = c.findContact(vec({0, -0.3, 0, -3, 0, 3.6, 0}));
  ASSERT_TRUE(contact);
  EXPECT_EQ(std::set<std::string>({contact->first, contact->second}),
            std::set<std::string>({"panda_link5", "panda_link7"}));
}

TEST(PandaShelf, CountersCountStateChecksOfMotions) {
  auto [env, world] = load("panda-shelf");
  BulletCollisionChecker c(*world, 0.05);
  const State a = vec({1.57, -0.3, 0, -2, 0, 1.8, 0.785});
  const State b = vec({1.57, -0.3, 0, -2, 0, 1.3, 0.785});  // 0.5 rad: 10 segments
  ASSERT_TRUE(c.isValidMotion(a, b));
  EXPECT_EQ(c.counters().motionChecks, 1u);
  EXPECT_EQ(c.counters().stateChecks, 10u);
}

// A plate 1 cm thick, radial in the plane at angle 0.3 about the base z axis. Turning joint 1
// from -0.6 to 0.6 sweeps the arm through it: only the intermediate states collide.
TEST(BulletRobot, ThinObstacleFoundAtStatedResolution) {
  auto [env, shelfWorld] = load("panda-shelf");
  const double angle = 0.3;
  const std::string plate =
      "obstacles:\n  - {name: plate, type: box, size: [0.5, 0.01, 1.2], centre: [" +
      std::to_string(0.5 * std::cos(angle)) + ", " + std::to_string(0.5 * std::sin(angle)) +
      ", 0.6], rpy: [0, 0, " + std::to_string(angle) + "]}\n";
  const RobotWorld world(shelfWorld->robot(), Scene::fromYamlString(plate), 0.0, 0.05,
                         adjacentLinkPairs(shelfWorld->robot()));
  const State a = vec({-0.6, -0.3, 0, -2, 0, 1.8, 0.785});
  const State b = vec({0.6, -0.3, 0, -2, 0, 1.8, 0.785});
  BulletCollisionChecker fine(world, world.resolution());
  ASSERT_TRUE(fine.isValid(a));
  ASSERT_TRUE(fine.isValid(b));
  EXPECT_FALSE(fine.isValid(vec({angle, -0.3, 0, -2, 0, 1.8, 0.785})));
  EXPECT_FALSE(fine.isValidMotion(a, b));
  EXPECT_FALSE(fine.isValidMotion(b, a));
  BulletCollisionChecker coarse(world, 2.0);  // one segment: only b is checked
  EXPECT_TRUE(coarse.isValidMotion(a, b));
}

TEST(BaxterPillar, EnvironmentAsPublished) {
  auto [env, world] = load("baxter-pillar");
  ASSERT_NE(world, nullptr);
  EXPECT_DOUBLE_EQ(env->defaultEta, 2.0);
  EXPECT_EQ(env->problem.space.dimension(), 14);
  EXPECT_DOUBLE_EQ(world->padding(), 0.04);
  EXPECT_DOUBLE_EQ(world->resolution(), 0.05);
  EXPECT_EQ(world->robot().jointNames().front(), "left_s0");
  EXPECT_EQ(world->robot().jointNames()[7], "right_s0");
  BulletCollisionChecker c(*world, world->resolution());
  EXPECT_TRUE(c.isValid(env->problem.start));
  EXPECT_TRUE(c.isValid(env->problem.goal->representative()));
}

TEST(BaxterPillar, KnownFreeSceneAndSelfCollisions) {
  auto [env, world] = load("baxter-pillar");
  BulletCollisionChecker c(*world, world->resolution());
  const double q0[] = {0, 0, 0, 0, 0, 0, 0};
  auto both = [&](std::initializer_list<double> left, std::initializer_list<double> right) {
    State q(14);
    int i = 0;
    for (double x : left) q[i++] = x;
    for (double x : right) q[i++] = x;
    (void)q0;
    return q;
  };
  EXPECT_EQ(classify(c, *world, both({-0.785, -0.6, 0, 0, 0, 0, 0}, {0.785, -0.2, 0, 0, 0, 0, 0})),
            Hit::kFree);
  // Left arm raised straight ahead into the pillar.
  EXPECT_EQ(classify(c, *world, both({-0.785, -1.0, 0, 0, 0, 0, 0}, {0.785, -0.2, 0, 0, 0, 0, 0})),
            Hit::kScene);
  // Elbow folded back: forearm into the upper shoulder.
  EXPECT_EQ(classify(c, *world, both({0, 0, 0, 2.6, 0, 0, 0}, {0, 0, 0, 0, 0, 0, 0})), Hit::kSelf);
  // The left arm swung inwards: the torso is an obstacle for the arms.
  const auto contact = c.findContact(both({-1.7, 0, 0, 0, 0, 0, 0}, {0, 0, 0, 0, 0, 0, 0}));
  ASSERT_TRUE(contact);
  EXPECT_TRUE(contact->first == "torso" || contact->second == "torso");
}

// The matrices shipped beside the URDFs are what the sampler computes (regenerate with
// lesplan_robot_acm after editing a URDF).
TEST(AllowedCollisions, StoredMatricesAreUpToDate) {
  for (const char* name : {"panda-shelf", "baxter-pillar"}) {
    auto [env, world] = load(name);
    const auto computed =
        computeAllowedCollisions(world->robot(), kAllowedCollisionSamples, kAllowedCollisionSeed);
    const auto& stored = world->allowedCollisions(
        [](const RobotModel&) -> AllowedCollisionMatrix { throw Error("not stored"); });
    for (int i = 0; i < world->robot().numLinks(); ++i) {
      for (int j = 0; j < world->robot().numLinks(); ++j) {
        EXPECT_EQ(stored.allowed(i, j), computed.allowed(i, j))
            << name << ": " << world->robot().links()[i].name << " / "
            << world->robot().links()[j].name;
      }
    }
  }
}

TEST(AllowedCollisions, AdjacentAndRigidPairs) {
  auto [env, world] = load("panda-shelf");
  const RobotModel& panda = world->robot();
  const auto acm = adjacentLinkPairs(panda);
  EXPECT_TRUE(acm.allowed(panda.linkIndex("panda_link3"), panda.linkIndex("panda_link4")));
  EXPECT_TRUE(acm.allowed(panda.linkIndex("panda_link7"), panda.linkIndex("panda_hand")));
  EXPECT_TRUE(acm.allowed(panda.linkIndex("panda_link7"), panda.linkIndex("panda_leftfinger")));
  EXPECT_FALSE(acm.allowed(panda.linkIndex("panda_link5"), panda.linkIndex("panda_link7")));
}

TEST(Registry, BulletAndCgalFactories) {
  Registries r;
  registerRobotEnvironments(r);
  registerCollisionBackends(r);
  auto panda = r.environments.create("panda-shelf", {});
  auto c = r.collision.create("bullet", {}, *panda);
  EXPECT_DOUBLE_EQ(c->resolution(), 0.01);
  auto fine = r.collision.create("bullet", Params{{"resolution", 0.002}}, *panda);
  EXPECT_DOUBLE_EQ(fine->resolution(), 0.002);
  try {
    (void)r.collision.create("cgal", {}, *panda);
    FAIL() << "cgal accepted a robot world";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("point worlds only"), std::string::npos) << e.what();
  }
  auto boxes = r.environments.create("boxes-2d", {});
  EXPECT_EQ(boxes->defaultCollision, "cgal");
  EXPECT_DOUBLE_EQ(boxes->defaultEta, 0.5);
  for (const char* backend : {"cgal", "bullet"}) {
    auto k = r.collision.create(backend, {}, *boxes);
    EXPECT_TRUE(k->isValid(boxes->problem.start)) << backend;
    EXPECT_TRUE(k->isValid(boxes->problem.goal->representative())) << backend;
    EXPECT_FALSE(k->isValidMotion(boxes->problem.start, boxes->problem.goal->representative()))
        << backend;
    // The S-shaped route: right of wall A, then left of wall B.
    const State route[] = {boxes->problem.start, vec({1.2, 0.9}),
                           vec({1.2, 2.0}),      vec({-1.2, 2.0}),
                           vec({-1.2, 3.2}),     boxes->problem.goal->representative()};
    for (int i = 0; i + 1 < 6; ++i) {
      EXPECT_TRUE(k->isValidMotion(route[i], route[i + 1])) << backend << " leg " << i;
    }
    EXPECT_FALSE(k->isValidMotion(route[2], route[5])) << backend;  // through wall B
  }
}

TEST(EnvironmentFile, ErrorsNameTheProblem) {
  const auto dir = std::filesystem::temp_directory_path() / "lesplan_env_file_test";
  std::filesystem::create_directories(dir);
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  };
  auto errorOf = [](const std::string& path) {
    try {
      (void)loadRobotEnvironmentFile(path);
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string urdf = robotDataDirectory() + "/panda.urdf";
  const std::string unknownJoint =
      write("unknown.yaml", "type: robot\nrobot: {urdf: " + urdf +
                                ", joints: [panda_joint1, panda_joint9]}\nresolution: 0.05\n"
                                "start: [0, 0]\ngoal: [0, 0]\neta: 1\n");
  EXPECT_NE(errorOf(unknownJoint).find("unknown joint 'panda_joint9'"), std::string::npos)
      << errorOf(unknownJoint);
  const std::string outside =
      write("outside.yaml", "type: robot\nrobot: {urdf: " + urdf +
                                ", joints: [panda_joint4]}\nresolution: 0.05\nstart: [0]\n"
                                "goal: [-1]\neta: 1\n");
  EXPECT_NE(errorOf(outside).find("outside.yaml"), std::string::npos) << errorOf(outside);
  const std::string badUrdf = write("bad.urdf", "<robot name='x'><link name='a'></robot>");
  const std::string malformed = write("malformed.yaml",
                                      "type: robot\nrobot: {urdf: bad.urdf, joints: [j]}\n"
                                      "resolution: 0.05\nstart: [0]\ngoal: [0]\neta: 1\n");
  EXPECT_NE(errorOf(malformed).find("malformed URDF"), std::string::npos) << errorOf(malformed);
  (void)badUrdf;
  // A user scene: a custom file with an inline obstacle list, loaded without recompiling.
  const std::string custom = write(
      "custom.yaml", "type: robot\nname: my-scene\nrobot: {urdf: " + urdf +
                         ", joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, "
                         "panda_joint5, panda_joint6, panda_joint7]}\nscene:\n  obstacles:\n"
                         "    - {type: sphere, radius: 0.1, centre: [-0.6, -0.6, 0.3]}\n"
                         "resolution: 0.05\nstart: [0, 0, 0, -1.5, 0, 1.5, 0]\n"
                         "goal: {state: [1, 0, 0, -1.5, 0, 1.5, 0], tolerance: 0.01}\neta: 1\n");
  Registries r;
  registerRobotEnvironments(r);
  auto env = r.environments.create("scene-file", Params{{"path", custom}});
  EXPECT_EQ(env->name, "my-scene");
  const auto& w = dynamic_cast<const RobotWorld&>(*env->geometry);
  EXPECT_EQ(w.scene().obstacles.size(), 1u);
  EXPECT_FALSE(w.hasStoredAllowedCollisions());  // computed (and cached) by the first checker
  BulletCollisionChecker c(w, 0.05);
  EXPECT_FALSE(c.findContact(env->problem.start).has_value())
      << c.findContact(env->problem.start)->first << " x "
      << c.findContact(env->problem.start)->second;
}

}  // namespace
}  // namespace lesplan
