// The spheres backend against the double-precision kinematics, the exact clearance of sphere
// robots, and Bullet on the robots' original geometry; paths planned with it re-validated by
// Bullet at a tenth of the resolution.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <optional>
#include <set>
#include <string>

#include "lesplan/collision/bullet_collision_checker.h"
#include "lesplan/collision/sphere_collision_checker.h"
#include "lesplan/core/rng.h"
#include "lesplan/lesplan.h"
#include "lesplan/robot/point_world.h"
#include "lesplan/robot/register_robot_environments.h"
#include "lesplan/testing/sphere_arm.h"
#include "test_budget.h"

namespace lesplan {
namespace {

std::unique_ptr<Environment> loadEnvironment(const std::string& name) {
  return loadRobotEnvironmentFile(robotDataDirectory() + "/" + name + ".yaml");
}

const RobotWorld& robotWorld(const Environment& env) {
  return dynamic_cast<const RobotWorld&>(*env.geometry);
}

std::vector<SphereIsa> isas() {
  std::vector<SphereIsa> out{SphereIsa::kScalar};
  SphereCheckerOptions o;
  o.isa = SphereIsa::kAuto;
  if (SphereCollisionChecker(robotWorld(*loadEnvironment("panda-shelf")), o).isa() == "avx2") {
    out.push_back(SphereIsa::kAvx2);
  }
  return out;
}

// The float32 kinematics place every sphere centre within 1e-5 m of the double-precision
// kinematics, on 10,000 uniform states of each arm, with either kernel.
TEST(SphereBackend, FloatKinematicsWithinStatedTolerance) {
  for (const char* name : {"panda-shelf", "baxter-pillar"}) {
    const auto env = loadEnvironment(name);
    const RobotWorld& world = robotWorld(*env);
    const RobotModel& robot = world.robot();
    const SphereModel model = SphereModel::fromRobot(robot);
    for (SphereIsa isa : isas()) {
      SphereCheckerOptions o;
      o.isa = isa;
      SphereCollisionChecker c(world, o);
      Rng rng(3);
      State q(robot.dof());
      std::vector<Eigen::Isometry3d> poses(static_cast<std::size_t>(robot.numLinks()));
      double worst = 0;
      for (int s = 0; s < 10000; ++s) {
        env->problem.space.sampleUniform(rng, q);
        robot.forwardKinematics(q, poses);
        for (int l = 0; l < robot.numLinks(); ++l) {
          const auto posed = c.posedSpheres(q, l);
          ASSERT_EQ(posed.size(), model.spheres(l).size());
          for (std::size_t i = 0; i < posed.size(); ++i) {
            const Eigen::Vector3d exact =
                poses[static_cast<std::size_t>(l)] * model.spheres(l)[i].centre;
            worst = std::max(worst, (posed[i] - exact).norm());
          }
        }
      }
      EXPECT_LT(worst, 1e-5) << name << " " << c.isa();
      std::printf("%s, %s kernel: largest sphere-centre error %.2e m\n", name, c.isa().c_str(),
                  worst);
    }
  }
}

// On the shipped spherized Panda and Baxter among their primitive scenes, the spheres backend
// agrees with the exact clearance on every one of 100,000 uniform states outside a 1e-5 m shell,
// and with Bullet outside Bullet's 2 mm tolerance (10,000 in a sanitizer build).
TEST(SphereBackend, SphereRobotsAgreeWithExactClearanceAndBullet) {
  const int states = static_cast<int>(testing::testBudget(100000));
  for (const char* name : {"panda-shelf-spheres", "baxter-pillar-spheres"}) {
    const auto env = loadEnvironment(name);
    const RobotWorld& world = robotWorld(*env);
    SphereCollisionChecker spheres(world);
    BulletCollisionChecker bullet(world, world.resolution());
    Rng rng(5);
    State q(world.robot().dof());
    int outsideShell = 0, wrong = 0, bulletDisagrees = 0, bulletOutside = 0, colliding = 0;
    for (int s = 0; s < states; ++s) {
      env->problem.space.sampleUniform(rng, q);
      const double clearance = testing::sphereRobotClearance(world, q);
      const bool valid = spheres.isValid(q);
      if (std::abs(clearance) > 1e-5) {
        ++outsideShell;
        colliding += clearance < 0;
        if (valid != (clearance > 0) && ++wrong <= 5) {
          ADD_FAILURE() << name << ": " << q.transpose() << " clearance " << clearance;
        }
      }
      if (std::abs(clearance) > 2e-3) {
        ++bulletOutside;
        bulletDisagrees += bullet.isValid(q) != valid;
      }
    }
    EXPECT_EQ(wrong, 0) << name;
    EXPECT_EQ(bulletDisagrees, 0) << name;
    EXPECT_GT(colliding, outsideShell / 20) << name;
    std::printf(
        "%s: %d of %d states outside the 1e-5 m shell (%d colliding), %d compared "
        "with Bullet, %d disagreements\n",
        name, outsideShell, states, colliding, bulletOutside, bulletDisagrees);
  }
}

/// Counts of spheres against Bullet on the same states.
struct Comparison {
  int states = 0, bulletFree = 0, missed = 0, falseCollisions = 0;
};

Comparison compareWithBullet(const Environment& env, int states, std::uint64_t seed) {
  const RobotWorld& world = robotWorld(env);
  SphereCollisionChecker spheres(world);
  BulletCollisionChecker bullet(world, world.resolution());
  Rng rng(seed);
  State q(world.robot().dof());
  Comparison c;
  for (; c.states < states; ++c.states) {
    env.problem.space.sampleUniform(rng, q);
    const bool b = bullet.isValid(q), s = spheres.isValid(q);
    c.bulletFree += b;
    c.missed += s && !b;
    c.falseCollisions += !s && b;
  }
  return c;
}

// Generated spheres are conservative: over 100,000 uniform states of each arm with its original
// link volumes (capsules, boxes, cylinders; the test arm's meshes), no state is free for the
// spheres where Bullet finds a collision. The false-collision rate is printed per robot.
TEST(SphereBackend, GeneratedSpheresNeverMissACollision) {
  for (const char* name : {"panda-shelf", "baxter-pillar"}) {
    const auto env = loadEnvironment(name);
    const Comparison c = compareWithBullet(*env, static_cast<int>(testing::testBudget(100000)), 9);
    EXPECT_EQ(c.missed, 0) << name;
    std::printf("%s: Bullet free in %d of %d states; spheres collide in %d of those (%.2f %%)\n",
                name, c.bulletFree, c.states, c.falseCollisions,
                100.0 * c.falseCollisions / std::max(1, c.bulletFree));
  }
}

// Paths planned with the spheres backend on the spherized Panda re-validate with Bullet on the
// Panda's original link volumes (panda-shelf) at a tenth of the resolution.
TEST(SphereBackend, PathsRevalidateWithBulletAtTenTimesTheResolution) {
  const Registries& r = builtinRegistries();
  const auto env = loadEnvironment("panda-shelf-spheres");
  const auto original = loadEnvironment("panda-shelf");
  const RobotWorld& world = robotWorld(*original);
  BulletCollisionChecker fine(world, world.resolution() / 10);
  for (std::uint64_t seed : {1, 2, 3}) {
    PipelineSpec s;
    s.sampler = {"informed", {}};
    s.processing = {"rrt-sharp", {}};
    s.seed = seed;
    auto planner = buildPlanner(r, *env, s);
    planner->run(Termination{20.0, 40000, -kInfinity});
    const auto path = planner->solutionPath();
    ASSERT_GE(path.size(), 2u) << "seed " << seed << ": no solution";
    EXPECT_TRUE(fine.isValid(path.front()));
    for (std::size_t i = 0; i + 1 < path.size(); ++i) {
      EXPECT_TRUE(fine.isValidMotion(path[i], path[i + 1])) << "seed " << seed << " edge " << i;
    }
  }
}

// Cones, convex meshes and point clouds: the spheres backend's polytopes are conservative and its
// point-cloud index exact, so on the spherized Panda (the same spheres for both backends) it is
// never free where Bullet finds a collision, over 20,000 uniform states. Bullet grows hulls and
// cones by its 1 mm margin, so the spheres backend's world gets 1 mm more padding.
/// The spherized Panda's world with a cone, a convex mesh and a point cloud of 500 balls, padded
/// by `padding`.
RobotWorld conesMeshesAndCloud(const RobotWorld& base, double padding) {
  Scene scene;
  CollisionPrimitive cone;
  cone.type = CollisionPrimitive::Type::kCone;
  cone.size = Eigen::Vector3d(0.15, 0.4, 0);
  cone.origin.translation() = Eigen::Vector3d(0.5, 0.3, 0.5);
  CollisionPrimitive mesh;
  mesh.type = CollisionPrimitive::Type::kConvexMesh;
  Rng rng(13);
  for (int i = 0; i < 40; ++i) {
    mesh.vertices.emplace_back(rng.uniform(-0.15, 0.15), rng.uniform(-0.1, 0.1),
                               rng.uniform(-0.2, 0.2));
  }
  mesh.origin = Eigen::Translation3d(0.4, -0.4, 0.6) *
                Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized());
  scene.obstacles = {{"cone", cone}, {"mesh", mesh}};
  PointCloud cloud{"cloud", {}, {}};
  for (int i = 0; i < 500; ++i) {
    cloud.points.emplace_back(rng.uniform(-0.6, -0.2), rng.uniform(-0.3, 0.3),
                              rng.uniform(0.2, 0.9));
    cloud.radii.push_back(rng.uniform(0.005, 0.02));
  }
  scene.pointClouds = {cloud};
  return RobotWorld(
      base.robot(), scene, padding, base.resolution(),
      base.allowedCollisions([](const RobotModel& r) { return computeAllowedCollisions(r); }));
}

TEST(SphereBackend, ConesMeshesAndCloudsAreConservative) {
  const auto env = loadEnvironment("panda-shelf-spheres");
  const RobotWorld& base = robotWorld(*env);
  const RobotWorld world = conesMeshesAndCloud(base, 0.004);
  const RobotWorld padded = conesMeshesAndCloud(base, 0.005);
  Rng rng(17);
  SphereCollisionChecker spheres(padded);
  BulletCollisionChecker bullet(world, world.resolution());
  State q(world.robot().dof());
  int missed = 0, bulletFree = 0, extra = 0, bulletHits = 0;
  for (int s = 0; s < 20000; ++s) {
    env->problem.space.sampleUniform(rng, q);
    const bool b = bullet.isValid(q), v = spheres.isValid(q);
    bulletFree += b;
    bulletHits += !b;
    missed += v && !b;
    if (v && !b && missed <= 5) {
      const auto c = bullet.findContact(q);
      ADD_FAILURE() << "missed: " << c->first << " / " << c->second;
    }
    extra += !v && b;
  }
  EXPECT_EQ(missed, 0);
  EXPECT_GT(bulletHits, 1000);
  std::printf(
      "cones, meshes, clouds: Bullet collides in %d of 20000 states, spheres miss %d; "
      "spheres collide in %d of Bullet's %d free states\n",
      bulletHits, missed, extra, bulletFree);
}

/// Motions with `checker` from states sampled in `env`'s space: how many answers differ from
/// checking each state a + (i/n)(b - a), i = 1..n, alone (n at the checker's resolution).
/// Lengths 0.05 to 3 eta, in random directions; counts the valid motions in `valid`.
int motionsUnlikeTheirStates(const Environment& env, CollisionChecker& checker, int motions,
                             int& valid) {
  Rng rng(29);
  const int dof = static_cast<int>(env.problem.space.dimension());
  State a(dof), dir(dof), x(dof);
  int wrong = 0;
  for (int m = 0; m < motions; ++m) {
    env.problem.space.sampleUniform(rng, a);
    rng.unitDirection(dir);
    State b = a + rng.uniform(0.05, 3.0) * env.defaultEta * dir;
    env.problem.space.clamp(b);
    const long n = static_cast<long>(checker.statesFor((b - a).norm()));
    bool statesFree = true;
    for (long i = 1; i <= n && statesFree; ++i) {
      x = a + (static_cast<double>(i) / static_cast<double>(n)) * (b - a);
      statesFree = checker.isValid(x);
    }
    const bool motion = checker.isValidMotion(a, b);
    valid += motion;
    if (motion != statesFree && ++wrong <= 3) {
      ADD_FAILURE() << env.name << ": motion " << (motion ? "valid" : "invalid") << ", states "
                    << (statesFree ? "free" : "not") << ": " << a.transpose() << " -> "
                    << b.transpose();
    }
  }
  return wrong;
}

// The motion check's speed bounds (Schwarzer, Saha & Latombe 2005) hold: along random motions
// of the spherized arms, no sphere centre (posed by the double-precision kinematics) moves
// faster than its link's bound, and no distance between the centres of a checked self pair
// changes faster than the pair's, measured by differences over 1/2000 of the motion.
TEST(SphereBackend, MotionSpeedBoundsHold) {
  const int motions = static_cast<int>(testing::testBudget(200, 10));
  for (const char* name : {"panda-shelf-spheres", "baxter-pillar-spheres"}) {
    const auto env = loadEnvironment(name);
    const RobotModel& robot = robotWorld(*env).robot();
    const SphereModel model = SphereModel::fromRobot(robot);
    SphereCollisionChecker c(robotWorld(*env));
    Rng rng(11);
    State a(robot.dof()), b(robot.dof());
    std::vector<Eigen::Isometry3d> p0(static_cast<std::size_t>(robot.numLinks())), p1 = p0;
    auto centre = [&](const std::vector<Eigen::Isometry3d>& poses, int l, std::size_t i) {
      return Eigen::Vector3d(poses[static_cast<std::size_t>(l)] * model.spheres(l)[i].centre);
    };
    double worst = 0.0;  // largest measured speed / bound
    int pairs = 0;
    for (int m = 0; m < motions; ++m) {
      env->problem.space.sampleUniform(rng, a);
      env->problem.space.sampleUniform(rng, b);
      const double dt = 1.0 / 2000.0;
      for (int k = 0; k < 2000; k += 37) {
        robot.forwardKinematics(a + (k * dt) * (b - a), p0);
        robot.forwardKinematics(a + ((k + 1) * dt) * (b - a), p1);
        for (int l = 0; l < robot.numLinks(); ++l) {
          const double bound = c.motionSpeedBound(a, b, l);
          for (std::size_t i = 0; bound >= 0 && i < model.spheres(l).size(); ++i) {
            const double speed = (centre(p1, l, i) - centre(p0, l, i)).norm() / dt;
            worst = std::max(worst, speed / bound);
          }
          for (int o = 0; o < l; ++o) {
            const double pair = c.motionSpeedBound(a, b, l, o);
            if (pair < 0) continue;
            pairs += (m == 0 && k == 0);
            for (std::size_t i = 0; i < model.spheres(l).size(); ++i) {
              for (std::size_t j = 0; j < model.spheres(o).size(); ++j) {
                const double d0 = (centre(p0, l, i) - centre(p0, o, j)).norm();
                const double d1 = (centre(p1, l, i) - centre(p1, o, j)).norm();
                worst = std::max(worst, std::abs(d1 - d0) / dt / pair);
              }
            }
          }
        }
      }
    }
    EXPECT_EQ(pairs, c.numSelfPairs()) << name;
    EXPECT_LT(worst, 1.0 + 1e-6) << name;
    std::printf("%s: fastest measured speed %.3f of its bound\n", name, worst);
  }
}

// A motion's answer is that of its states, each checked alone, although the backend skips the
// states of every stretch of the motion it certifies free (SphereMotionRates): on random motions
// of the spherized and generated arms and of a scene with a cone, a convex mesh and a point
// cloud, with either kernel.
TEST(SphereBackend, MotionsAnswerAsTheirStates) {
  const int motions = static_cast<int>(testing::testBudget(1500, 5));
  for (const char* name : {"panda-shelf-spheres", "panda-shelf", "baxter-pillar-spheres"}) {
    const auto env = loadEnvironment(name);
    for (SphereIsa isa : isas()) {
      SphereCheckerOptions o;
      o.isa = isa;
      SphereCollisionChecker c(robotWorld(*env), o);
      int valid = 0;
      EXPECT_EQ(motionsUnlikeTheirStates(*env, c, motions, valid), 0) << name;
      EXPECT_GT(valid, motions / 20) << name;
      EXPECT_LT(valid, motions * 19 / 20) << name;
    }
  }
  const auto env = loadEnvironment("panda-shelf-spheres");
  SphereCollisionChecker c(conesMeshesAndCloud(robotWorld(*env), 0.005));
  int valid = 0;
  EXPECT_EQ(motionsUnlikeTheirStates(*env, c, motions, valid), 0) << "cones, meshes, cloud";
  EXPECT_GT(valid, motions / 50);  // a cluttered scene: about 4 % of the motions are free
}

// A motion that grazes an obstacle along its whole length has no stretch to certify, so each of
// its states is checked, and an expired deadline stops it after at most kDeadlinePollStates of
// them plus one batch: a point 5e-5 from a box's face (below the screening margin of 1e-4),
// moving 1 along it at resolution 1e-5.
TEST(SphereBackend, AnExpiredDeadlineStopsAMotionAlongAFace) {
  const PointWorld world(2, {{State::Constant(2, 0.0), State::Constant(2, 1.0)}}, {}, 1e-5);
  SphereCollisionChecker c(world);
  const State a = (State(2) << 0.0, 1.0 + 5e-5).finished();
  const State b = (State(2) << 1.0, 1.0 + 5e-5).finished();
  std::uint64_t before = c.counters().stateChecks;
  EXPECT_TRUE(c.isValidMotion(a, b));
  EXPECT_GE(c.counters().stateChecks - before, 100000u);
  c.setDeadline(Deadline::after(0.0));
  before = c.counters().stateChecks;
  EXPECT_FALSE(c.isValidMotion(a, b));
  EXPECT_LE(c.counters().stateChecks - before, CollisionChecker::kDeadlinePollStates + 8);
}

/// The names a contact of `world` may hold: its links, obstacles and point clouds.
std::set<std::string> bodyNames(const RobotWorld& world) {
  std::set<std::string> names;
  for (const RobotLink& l : world.robot().links()) names.insert(l.name);
  for (const auto& o : world.scene().obstacles) names.insert(o.name);
  for (const auto& c : world.scene().pointClouds) names.insert(c.name);
  return names;
}

/// Checks contact() against isValid() on `samples` uniform states: a pair exactly when the
/// state is invalid, both bodies named (a link, then a link or an obstacle of the world), no
/// check counted. Returns how many states collided.
int expectContactsNamed(CollisionChecker& c, const Environment& env, const RobotWorld& world,
                        int samples, const std::string& what) {
  const std::set<std::string> names = bodyNames(world);
  Rng rng(5);
  State q(env.problem.space.dimension());
  int invalid = 0;
  for (int s = 0; s < samples; ++s) {
    env.problem.space.sampleUniform(rng, q);
    const bool valid = c.isValid(q);
    const CollisionCounters before = c.counters();
    const std::optional<ContactPair> contact = c.contact(q);
    EXPECT_EQ(c.counters().stateChecks, before.stateChecks) << what;
    EXPECT_EQ(contact.has_value(), !valid) << what << " sample " << s;
    if (!contact) continue;
    ++invalid;
    EXPECT_NO_THROW((void)world.robot().linkIndex(contact->first))
        << what << ": " << contact->first;
    EXPECT_EQ(names.count(contact->second), 1u) << what << ": " << contact->second;
  }
  return invalid;
}

// contact() names a colliding pair exactly when the state is invalid, for both backends, on
// the arms, and among cones, meshes and a point cloud.
TEST(SphereBackend, ContactNamesACollidingPairExactlyWhenInvalid) {
  const int samples = static_cast<int>(testing::testBudget(2000, 50));
  for (const char* name : {"panda-shelf", "baxter-pillar", "panda-shelf-spheres"}) {
    const auto env = loadEnvironment(name);
    const RobotWorld& world = robotWorld(*env);
    SphereCollisionChecker spheres(world);
    BulletCollisionChecker bullet(world, world.resolution());
    EXPECT_GT(expectContactsNamed(spheres, *env, world, samples, name), samples / 20) << name;
    EXPECT_GT(expectContactsNamed(bullet, *env, world, samples, name), samples / 20) << name;
  }
  const auto env = loadEnvironment("panda-shelf-spheres");
  const RobotWorld cluttered = conesMeshesAndCloud(robotWorld(*env), 0.005);
  SphereCollisionChecker spheres(cluttered);
  EXPECT_GT(expectContactsNamed(spheres, *env, cluttered, samples, "cluttered"), samples / 20);
}

// A point robot's contact names the robot and the box or polygon, as `bullet` names them.
TEST(SphereBackend, PointRobotContactNamesTheObstacle) {
  const PointWorld world(2, {AxisBox{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)}},
                         {std::vector<Eigen::Vector2d>{{2, 0}, {3, 0}, {3, 1}}}, 0.01);
  SphereCheckerOptions o;
  o.pointRadius = 0.1;
  SphereCollisionChecker spheres(world, o);
  BulletCollisionChecker bullet(world, 0.01, 0.1);
  for (CollisionChecker* c :
       {static_cast<CollisionChecker*>(&spheres), static_cast<CollisionChecker*>(&bullet)}) {
    EXPECT_EQ(c->contact(Eigen::Vector2d(0.5, 0.5)), ContactPair("robot", "box 0"));
    EXPECT_EQ(c->contact(Eigen::Vector2d(2.9, 0.5)), ContactPair("robot", "polygon 0"));
    EXPECT_FALSE(c->contact(Eigen::Vector2d(1.5, 0.5)).has_value());
  }
  NoCollisionChecker none;
  EXPECT_FALSE(none.contact(Eigen::Vector2d(0.5, 0.5)).has_value());
}

// The kernel's data keeps its stated invariants (SphereCollisionChecker::validateViews) on the
// arms with their spheres, a world of cones, meshes and a cloud, and a point world, with each
// kernel; and after contact(), which rebuilds the views, and motions.
TEST(SphereBackend, KernelDataKeepsItsInvariants) {
  const auto shelf = loadEnvironment("panda-shelf");
  const auto spheresShelf = loadEnvironment("panda-shelf-spheres");
  const RobotWorld mixed = conesMeshesAndCloud(robotWorld(*spheresShelf), 0.005);
  const PointWorld point(2, {AxisBox{Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1)}},
                         {std::vector<Eigen::Vector2d>{{2, 0}, {3, 0}, {3, 1}}}, 0.01);
  for (const SphereIsa isa : isas()) {
    SphereCheckerOptions o;
    o.isa = isa;
    for (const RobotWorld* world : {&robotWorld(*shelf), &robotWorld(*spheresShelf), &mixed}) {
      SphereCollisionChecker checker(*world, o);
      EXPECT_NO_THROW(checker.validateViews());
      Rng rng(3);
      State a(world->robot().dof()), b(world->robot().dof());
      for (int i = 0; i < 20; ++i) {
        shelf->problem.space.sampleUniform(rng, a);
        shelf->problem.space.sampleUniform(rng, b);
        (void)checker.contact(a);
        (void)checker.isValidMotion(a, b);
      }
      EXPECT_NO_THROW(checker.validateViews());
    }
    o.pointRadius = 0.1;
    SphereCollisionChecker checker(point, o);
    EXPECT_NO_THROW(checker.validateViews());
    (void)checker.contact(Eigen::Vector2d(0.5, 0.5));
    EXPECT_NO_THROW(checker.validateViews());
  }
}

}  // namespace
}  // namespace lesplan
