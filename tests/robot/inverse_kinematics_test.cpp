// Kinematics of one link of the Panda: the chain's pose against RobotModel::forwardKinematics, the
// analytic Jacobian against central finite differences of the pose, and inverse kinematics
// against forward kinematics (FK(IK(FK(q))) = FK(q)) on random configurations.
#include "lesplan/robot/inverse_kinematics.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "lesplan/robot/register_robot_environments.h"

// Heap allocations of this binary, counted while `countAllocations` is set.
namespace {
std::atomic<bool> countAllocations{false};
std::atomic<long> allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  if (countAllocations) ++allocations;
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace lesplan {
namespace {

const std::vector<std::string> kPandaJoints = {"panda_joint1", "panda_joint2", "panda_joint3",
                                               "panda_joint4", "panda_joint5", "panda_joint6",
                                               "panda_joint7"};

RobotModel panda() {
  return RobotModel::fromUrdfFile(robotDataDirectory() + "/panda.urdf", kPandaJoints);
}

State randomState(const RobotModel& m, Rng& rng) {
  State q(m.dof());
  for (int j = 0; j < q.size(); ++j) q[j] = rng.uniform(m.lower()[j], m.upper()[j]);
  return q;
}

Eigen::Isometry3d offsetPose() {
  Eigen::Isometry3d t(Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()));
  t.translation() = Eigen::Vector3d(0.01, -0.02, 0.1);
  return t;
}

TEST(KinematicChain, PoseIsForwardKinematics) {
  const RobotModel m = panda();
  Rng rng(1);
  std::vector<Eigen::Isometry3d> poses(static_cast<std::size_t>(m.numLinks()));
  for (const std::string link : {"panda_link0", "panda_link4", "panda_hand", "panda_leftfinger"}) {
    const KinematicChain chain(m, link, offsetPose());
    for (int k = 0; k < 20; ++k) {
      const State q = randomState(m, rng);
      m.forwardKinematics(q, poses);
      const Eigen::Isometry3d expected =
          poses[static_cast<std::size_t>(m.linkIndex(link))] * offsetPose();
      EXPECT_LT((chain.pose(q).matrix() - expected.matrix()).cwiseAbs().maxCoeff(), 1e-14) << link;
    }
  }
  EXPECT_THROW(KinematicChain(m, "no_such_link"), Error);
}

TEST(KinematicChain, JacobianMatchesCentralDifferences) {
  const RobotModel m = panda();
  Rng rng(2);
  for (const std::string link : {"panda_link3", "panda_hand"}) {
    const KinematicChain chain(m, link, offsetPose());
    Jacobian j(6, chain.dof());
    for (int k = 0; k < 20; ++k) {
      const State q = randomState(m, rng);
      const Eigen::Isometry3d p = chain.jacobian(q, j);
      EXPECT_LT((p.matrix() - chain.pose(q).matrix()).cwiseAbs().maxCoeff(), 1e-15);
      const double h = 1e-6;
      for (int c = 0; c < chain.dof(); ++c) {
        State qp = q, qm = q;
        qp[c] += h;
        qm[c] -= h;
        const Eigen::Isometry3d a = chain.pose(qp), b = chain.pose(qm);
        const Eigen::Vector3d v = (a.translation() - b.translation()) / (2 * h);
        const Eigen::AngleAxisd w(a.linear() * b.linear().transpose());
        const Eigen::Vector3d omega = w.angle() * w.axis() / (2 * h);
        EXPECT_LT((j.col(c).head<3>() - v).norm(), 1e-8) << link << " column " << c;
        EXPECT_LT((j.col(c).tail<3>() - omega).norm(), 1e-8) << link << " column " << c;
      }
    }
  }
}

TEST(KinematicChain, PositionLipschitzBoundsTheJacobian) {
  const RobotModel m = panda();
  const KinematicChain chain(m, "panda_hand", offsetPose());
  Rng rng(3);
  Jacobian j(6, chain.dof());
  for (int k = 0; k < 200; ++k) {
    (void)chain.jacobian(randomState(m, rng), j);
    EXPECT_LE(j.topRows<3>().norm(), chain.positionLipschitz());
  }
  EXPECT_EQ(chain.chainJoints(), 7);
  EXPECT_EQ(chain.revoluteJoints(), 7);
}

/// FK(IK(x)) = x for the poses of random configurations, from random seeds.
TEST(InverseKinematics, RecoversPosesOfRandomConfigurations) {
  const RobotModel m = panda();
  InverseKinematics ik(KinematicChain(m, "panda_hand", offsetPose()));
  Rng rng(4);
  const int n = 500;
  int solved = 0;
  State q(m.dof());
  for (int k = 0; k < n; ++k) {
    const Eigen::Isometry3d target = ik.chain().pose(randomState(m, rng));
    const IkResult r = ik.solve(target, randomState(m, rng), rng, q);
    if (!r.success) continue;
    ++solved;
    const Eigen::Isometry3d reached = ik.chain().pose(q);
    EXPECT_LE((reached.translation() - target.translation()).norm(), 1e-5);
    EXPECT_LE(Eigen::AngleAxisd(target.linear().transpose() * reached.linear()).angle(), 1e-4);
    EXPECT_NEAR(r.positionError, (reached.translation() - target.translation()).norm(), 1e-12);
    EXPECT_TRUE((q.array() >= m.lower().array()).all() && (q.array() <= m.upper().array()).all());
  }
  EXPECT_GE(solved, n * 99 / 100);
}

TEST(InverseKinematics, SolveDoesNotAllocate) {
  const RobotModel m = panda();
  InverseKinematics ik(KinematicChain(m, "panda_hand", offsetPose()));
  Rng rng(8);
  State q(m.dof());
  std::vector<Eigen::Isometry3d> targets;
  std::vector<State> seeds;
  for (int k = 0; k < 50; ++k) {
    targets.push_back(ik.chain().pose(randomState(m, rng)));
    seeds.push_back(randomState(m, rng));
  }
  int iterations = 0;
  countAllocations = true;
  for (int k = 0; k < 50; ++k) iterations += ik.solve(targets[k], seeds[k], rng, q).iterations;
  countAllocations = false;
  EXPECT_EQ(allocations.load(), 0);
  EXPECT_GT(iterations, 50);
}

TEST(InverseKinematics, PositionAndOrientationModes) {
  const RobotModel m = panda();
  InverseKinematics ik(KinematicChain(m, "panda_hand"));
  Rng rng(5);
  State q(m.dof());
  for (int k = 0; k < 50; ++k) {
    Eigen::Isometry3d target = ik.chain().pose(randomState(m, rng));
    const Eigen::Isometry3d other = ik.chain().pose(randomState(m, rng));
    target.linear() = other.linear();  // a rotation the position need not reach
    ASSERT_TRUE(ik.solve(target, randomState(m, rng), rng, q, IkMode::kPosition).success);
    EXPECT_LE((ik.chain().pose(q).translation() - target.translation()).norm(), 1e-5);
    ASSERT_TRUE(ik.solve(target, randomState(m, rng), rng, q, IkMode::kOrientation).success);
    EXPECT_LE(Eigen::AngleAxisd(target.linear().transpose() * ik.chain().pose(q).linear()).angle(),
              1e-4);
  }
}

TEST(InverseKinematics, DeterministicPerSeed) {
  const RobotModel m = panda();
  InverseKinematics a(KinematicChain(m, "panda_hand")), b(KinematicChain(m, "panda_hand"));
  Rng targets(6);
  for (int k = 0; k < 20; ++k) {
    const Eigen::Isometry3d target = a.chain().pose(randomState(m, targets));
    Rng ra(100 + k), rb(100 + k);
    State qa(m.dof()), qb(m.dof());
    const State seed = randomState(m, targets);
    const IkResult x = a.solve(target, seed, ra, qa), y = b.solve(target, seed, rb, qb);
    EXPECT_EQ(qa, qb);
    EXPECT_EQ(x.iterations, y.iterations);
    EXPECT_EQ(x.attempts, y.attempts);
  }
}

TEST(InverseKinematics, UnreachablePoseFailsWithBestEffort) {
  const RobotModel m = panda();
  IkSettings s;
  s.maxAttempts = 3;
  InverseKinematics ik(KinematicChain(m, "panda_hand"), s);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(5, 0, 0);
  Rng rng(7);
  State q(m.dof());
  const IkResult r = ik.solve(far, State::Zero(m.dof()), rng, q);
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.attempts, 3);
  EXPECT_GT(r.positionError, 3.0);
  EXPECT_TRUE((q.array() >= m.lower().array()).all() && (q.array() <= m.upper().array()).all());
  EXPECT_THROW(ik.solve(far, State::Zero(3), rng, q), Error);
  s.positionTolerance = 0;
  EXPECT_THROW(InverseKinematics(KinematicChain(m, "panda_hand"), s), Error);
}

}  // namespace
}  // namespace lesplan
