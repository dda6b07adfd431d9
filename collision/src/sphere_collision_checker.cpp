#include "lesplan/collision/sphere_collision_checker.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <functional>
#include <optional>

#include "lesplan/collision/bullet_collision_checker.h"
#include "lesplan/core/rng.h"
#include "sphere_kernel.h"
#include "sphere_motion_screen.h"
#include "sphere_robot_data.h"
#include "sphere_world_data.h"

namespace lesplan {
namespace {

using spheres::kLanes;
using spheres::LinkFrame;
using spheres::ObstacleWorlds;
using spheres::RobotData;
using spheres::WorldData;

}  // namespace

const ParamSet<SphereCheckerOptions>& SphereCheckerOptions::paramSet() {
  static const ParamSet<SphereCheckerOptions> set =
      ParamSet<SphereCheckerOptions>("collision 'spheres'")
          .add("resolution", &SphereCheckerOptions::resolution, ParamRange::atLeast(0.0),
               "edge-check spacing; 0 = the environment's stated resolution", "state units")
          .add("isa", &SphereCheckerOptions::isa,
               {{"auto", SphereIsa::kAuto},
                {"avx2", SphereIsa::kAvx2},
                {"scalar", SphereIsa::kScalar}},
               "kernel: auto = avx2 (8 lanes) on CPUs with AVX2 and FMA, else scalar")
          .add("point_radius", &SphereCheckerOptions::pointRadius, ParamRange::atLeast(0.0),
               "point worlds: radius of the robot sphere", "state units")
          .include(&SphereCheckerOptions::spheres, SphereGenerationOptions::paramSet(), "sphere_");
  return set;
}

class SphereCollisionChecker::Impl {
 public:
  Impl(const SphereCheckerOptions& o) : kernel_(&selectKernel(o.isa)) {}

  static const spheres::Kernel& selectKernel(SphereIsa isa) {
    const bool avx2 = spheres::hasAvx2Fma();
    if (isa == SphereIsa::kAvx2 && !avx2) {
      throw Error("collision 'spheres': isa 'avx2' requested, but this CPU lacks AVX2 or FMA");
    }
    return (isa == SphereIsa::kScalar || !avx2) ? spheres::scalarKernel() : spheres::avx2Kernel();
  }

  /// Views and scratch; then the answer that never changes: `fixed` holds the links fixed to
  /// the root (envLinks) and the rigid pairs (pairs), checked once at q = 0 on robot_'s bodies.
  void finish(RobotData fixed) {
    world_.buildBlocks();
    robotView_ = robot_.view();
    worldView_ = world_.view();
    scratch_.assign(
        static_cast<std::size_t>((spheres::scratchFloats(robotView_) + kLanes - 1) / kLanes),
        Block{});
    q_.assign(static_cast<std::size_t>(std::max(1, dof_)), Block{});
    fixedEnvLinks_ = fixed.envLinks;
    fixedPairs_ = fixed.pairs;
    if (fixed.envLinks.empty() && fixed.pairs.empty()) return;
    std::swap(fixed.envLinks, robot_.envLinks);
    std::swap(fixed.pairs, robot_.pairs);
    alwaysCollides_ = kernel_->collides(robot_.view(), worldView_, q_.front().f, 1, scratch());
    std::swap(fixed.envLinks, robot_.envLinks);
    std::swap(fixed.pairs, robot_.pairs);
    robotView_ = robot_.view();
  }

  /// Orders the world checks (links) and the self pairs by how often each collides on `samples`
  /// uniform configurations within [lower, upper] (a fixed seed), most frequent first, and puts
  /// the group holding the most frequent check first: collisions are then found sooner. The
  /// answers do not change.
  void orderChecks(const State& lower, const State& upper, int samples) {
    std::vector<State> qs;
    Rng rng(kOrderSeed);
    for (int i = 0; i < samples; ++i) {
      State q(lower.size());
      for (Eigen::Index v = 0; v < q.size(); ++v) q[v] = rng.uniform(lower[v], upper[v]);
      qs.push_back(std::move(q));
    }
    const std::vector<int> envLinks = robot_.envLinks, pairs = robot_.pairs;
    std::vector<std::pair<int, int>> envHits, pairHits;  // (hits, index)
    for (std::size_t e = 0; e < envLinks.size(); ++e) {
      robot_.envLinks = {envLinks[e]};
      robot_.pairs.clear();
      envHits.emplace_back(-countHits(qs), static_cast<int>(e));
    }
    for (std::size_t p = 0; p < pairs.size() / 2; ++p) {
      robot_.envLinks.clear();
      robot_.pairs = {pairs[2 * p], pairs[2 * p + 1]};
      pairHits.emplace_back(-countHits(qs), static_cast<int>(p));
    }
    std::sort(envHits.begin(), envHits.end());
    std::sort(pairHits.begin(), pairHits.end());
    robot_.envLinks.clear();
    robot_.pairs.clear();
    for (const auto& [h, e] : envHits)
      robot_.envLinks.push_back(envLinks[static_cast<std::size_t>(e)]);
    for (const auto& [h, p] : pairHits) {
      robot_.pairs.push_back(pairs[2 * static_cast<std::size_t>(p)]);
      robot_.pairs.push_back(pairs[2 * static_cast<std::size_t>(p) + 1]);
    }
    robot_.pairsFirst =
        !pairHits.empty() && (envHits.empty() || pairHits.front().first < envHits.front().first);
    robot_.numLeadPairs = 0;
    while (robot_.pairsFirst && 2 * robot_.numLeadPairs < static_cast<int>(robot_.pairs.size()) &&
           boundsAlwaysMeet(qs, robot_.numLeadPairs)) {
      ++robot_.numLeadPairs;
    }
    robotView_ = robot_.view();
  }

  /// Whether the bounding spheres of checked pair p meet at every configuration of qs.
  bool boundsAlwaysMeet(const std::vector<State>& qs, int p) {
    const spheres::RobotView v = robot_.view();
    std::vector<float> poses(static_cast<std::size_t>(12 * v.numBodies));
    auto centre = [&](int l) {
      const float* t = poses.data() + 12 * v.linkBody[l];
      const float* c = v.bound + 4 * l;
      Eigen::Vector3d out;
      for (int i = 0; i < 3; ++i) {
        out[i] = double(t[3 * i]) * c[0] + double(t[3 * i + 1]) * c[1] +
                 double(t[3 * i + 2]) * c[2] + t[9 + i];
      }
      return out;
    };
    const int a = v.pairs[2 * p], b = v.pairs[2 * p + 1];
    const double reach = double(v.bound[4 * a + 3]) + v.bound[4 * b + 3];
    for (const State& q : qs) {
      for (int k = 0; k < dof_; ++k) std::fill_n(q_[k].f, kLanes, static_cast<float>(q[k]));
      kernel_->bodyPoses(v, q_.front().f, 0, scratch(), poses.data());
      if ((centre(a) - centre(b)).norm() > reach) return false;
    }
    return true;
  }

  /// How many of qs collide under the current checks, kLanes configurations a kernel call: a
  /// screen with zero growth answers each lane for its configuration alone (Kernel::screen).
  int countHits(const std::vector<State>& qs) {
    const spheres::RobotView v = robot_.view();
    const std::vector<float> still(static_cast<std::size_t>(v.numLinks + numPairs_ + 1), 0.0f);
    const Block none{};
    const spheres::Growth growth{still.data(), still.data(), none.f, none.f};
    int hits = 0;
    for (std::size_t first = 0; first < qs.size(); first += kLanes) {
      const std::size_t n = std::min<std::size_t>(kLanes, qs.size() - first);
      for (std::size_t k = 0; k < static_cast<std::size_t>(kLanes); ++k) {
        const State& q = qs[first + std::min(k, n - 1)];  // spare lanes copy the last one
        for (int j = 0; j < dof_; ++j) q_[j].f[k] = static_cast<float>(q[j]);
      }
      const unsigned bits = kernel_->screen(v, worldView_, q_.front().f, growth, scratch());
      hits += std::popcount(bits & ((1u << n) - 1u));
    }
    return hits;
  }

  static constexpr std::uint64_t kOrderSeed = 1;

  bool validState(ConstStateRef x) {
    if (alwaysCollides_) return false;
    return !kernel_->collidesOne(robotView_, worldView_, x.data(), scratch());
  }

  /// A colliding pair at x (robot link names; an obstacle's name), or nullopt when x is valid:
  /// each world check (link) and self pair is tried alone, as orderChecks() does, then the
  /// colliding link against each obstacle alone (obstacleWorlds_). The checks are restored.
  std::optional<ContactPair> contact(ConstStateRef x) {
    if (validState(x)) return std::nullopt;
    const std::vector<int> envLinks = robot_.envLinks, pairs = robot_.pairs;
    const bool pairsFirst = robot_.pairsFirst;
    const int numLeadPairs = robot_.numLeadPairs;
    robot_.pairsFirst = false;
    robot_.numLeadPairs = 0;
    std::optional<ContactPair> found = worldContact(x, envLinks);
    if (!found) found = worldContact(x, fixedEnvLinks_);
    if (!found) found = selfContact(x, pairs);
    if (!found) found = selfContact(x, fixedPairs_);
    robot_.envLinks = envLinks;
    robot_.pairs = pairs;
    robot_.pairsFirst = pairsFirst;
    robot_.numLeadPairs = numLeadPairs;
    robotView_ = robot_.view();
    return found ? found : ContactPair{};
  }

  /// The first of `links` that meets the world at x, with the obstacle it meets.
  std::optional<ContactPair> worldContact(ConstStateRef x, const std::vector<int>& links) {
    robot_.pairs.clear();
    for (const int l : links) {
      robot_.envLinks = {l};
      const spheres::RobotView v = robot_.view();
      if (!kernel_->collidesOne(v, worldView_, x.data(), scratch())) continue;
      for (const auto& [name, world] : obstacleWorlds_()) {
        if (kernel_->collidesOne(v, world->view(), x.data(), scratch()))
          return {{linkName(l), name}};
      }
      return ContactPair{linkName(l), ""};
    }
    return std::nullopt;
  }

  /// The first of the self pairs `pairs` (view links, two by two) that collides at x.
  std::optional<ContactPair> selfContact(ConstStateRef x, const std::vector<int>& pairs) {
    robot_.envLinks.clear();
    for (std::size_t p = 0; p + 1 < pairs.size(); p += 2) {
      robot_.pairs = {pairs[p], pairs[p + 1]};
      if (kernel_->collidesOne(robot_.view(), worldView_, x.data(), scratch())) {
        return ContactPair{linkName(pairs[p]), linkName(pairs[p + 1])};
      }
    }
    return std::nullopt;
  }

  std::string linkName(int viewLink) const {
    const int model = robot_.robotLink[static_cast<std::size_t>(viewLink)];
    return model < 0 ? "robot" : linkNames_[static_cast<std::size_t>(model)];
  }

  /// Whether the motion's states a + (i/n)(b - a), i = 1..n, are all free (MotionScreen::valid).
  bool validMotion(ConstStateRef a, ConstStateRef b, long n, const Deadline& deadline,
                   std::uint64_t& checked) {
    if (alwaysCollides_) {
      checked = 1;
      return false;
    }
    return motions_.valid(a, b, n, deadline, checked, scratch());
  }

  /// The motion bounds and buffers of validMotion, once the checks are ordered (travel: as
  /// MotionScreen::prepare).
  void prepareMotions(const std::vector<double>& travel) {
    motions_.prepare(*kernel_, robotView_, worldView_, dof_, travel, world_.aabbs);
  }

  double motionSpeedBound(ConstStateRef a, ConstStateRef b, int modelLink, int other) {
    const float* speed = motions_.speeds(a, b);
    const std::vector<int>& link = robot_.robotLink;
    for (int p = 0; other >= 0 && p < motions_.numPairs(); ++p) {
      const int x = link[static_cast<std::size_t>(robot_.pairs[2 * p])];
      const int y = link[static_cast<std::size_t>(robot_.pairs[2 * p + 1])];
      if ((x == modelLink && y == other) || (x == other && y == modelLink)) {
        return speed[motions_.numLinks() + p];
      }
    }
    for (int l = 0; other < 0 && l < motions_.numLinks(); ++l) {
      if (link[static_cast<std::size_t>(l)] == modelLink) return speed[l];
    }
    return -1.0;
  }

  /// Throws Error naming the first broken invariant of the views (spheres::validateView) or of
  /// the scratch's alignment.
  void validateViews() {
    spheres::validateView(robotView_);
    spheres::validateView(worldView_);
    if (reinterpret_cast<std::uintptr_t>(scratch()) % 32 != 0) {
      throw Error("collision 'spheres': the kernel's scratch is not 32-byte aligned");
    }
  }

  std::vector<Eigen::Vector3d> posedSpheres(ConstStateRef x, int modelLink) {
    for (int v = 0; v < dof_; ++v) std::fill_n(q_[v].f, kLanes, static_cast<float>(x[v]));
    std::vector<float> poses(static_cast<std::size_t>(12 * robotView_.numBodies));
    kernel_->bodyPoses(robotView_, q_.front().f, 0, scratch(), poses.data());
    std::vector<Eigen::Vector3d> out;
    for (int l = 0; l < robotView_.numLinks; ++l) {
      if (robot_.robotLink[static_cast<std::size_t>(l)] != modelLink) continue;
      const float* p = poses.data() + 12 * robot_.linkBody[static_cast<std::size_t>(l)];
      for (int s = robot_.linkBegin[l]; s < robot_.linkBegin[l + 1]; ++s) {
        const float* c = robot_.sphere.data() + 4 * s;
        Eigen::Vector3d w;
        for (int i = 0; i < 3; ++i) {
          w[i] = double(p[3 * i]) * c[0] + double(p[3 * i + 1]) * c[1] +
                 double(p[3 * i + 2]) * c[2] + p[9 + i];
        }
        out.push_back(w);
      }
    }
    return out;
  }

  using Block = spheres::LaneBlock;
  float* scratch() { return scratch_.front().f; }

  const spheres::Kernel* kernel_;
  RobotData robot_;
  WorldData world_;
  spheres::RobotView robotView_;
  spheres::WorldView worldView_;
  std::vector<Block> scratch_;
  std::vector<Block> q_;  ///< q_[v].f[k]: variable v of lane k
  spheres::MotionScreen motions_;
  int dof_ = 0;
  int numPairs_ = 0;
  bool alwaysCollides_ = false;
  std::vector<int> fixedEnvLinks_, fixedPairs_;  ///< the checks finish() answered once
  std::vector<std::string> linkNames_;           ///< of the robot model's links
  /// Each obstacle as a world of its own, with its name (built when contact() needs them).
  std::function<ObstacleWorlds()> obstacleWorlds_;
};

namespace {

/// Configurations sampled to order the checks (SphereCollisionChecker::Impl::orderChecks).
constexpr int kOrderSamples = 256;

double resolutionOf(const SphereCheckerOptions& o, double worldResolution) {
  return o.resolution > 0 ? o.resolution : worldResolution;
}

}  // namespace

SphereCollisionChecker::SphereCollisionChecker(const RobotWorld& world,
                                               const SphereCheckerOptions& options)
    : CollisionChecker(resolutionOf(options, world.resolution())),
      impl_(std::make_unique<Impl>(options)) {
  const RobotModel& robot = world.robot();
  const SphereModel model = SphereModel::fromRobot(robot, options.spheres);
  if (model.numSpheres() == 0) {
    throw Error("collision 'spheres': robot '" + robot.name() + "' has no collision volumes");
  }
  const AllowedCollisionMatrix& allowed = world.allowedCollisions([](const RobotModel& r) {
    return computeAllowedCollisions(r, kAllowedCollisionSamples, kAllowedCollisionSeed);
  });
  Impl& impl = *impl_;
  impl.dof_ = robot.dof();
  const std::vector<LinkFrame> frames = spheres::buildBodies(robot, impl.robot_);
  RobotData fixed;  // what never changes: links fixed to the root, rigidly attached pairs
  const std::vector<int> viewOf =
      spheres::addLinks(robot, model, frames, impl.robot_, fixed.envLinks);
  spheres::addSelfPairs(robot, allowed, viewOf, impl.robot_, fixed.pairs);
  impl.numPairs_ = static_cast<int>(impl.robot_.pairs.size() / 2);
  for (const auto& o : world.scene().obstacles) {
    spheres::addObstacle(o.shape, world.padding(), options.spheres, impl.world_);
  }
  for (const auto& c : world.scene().pointClouds) {
    spheres::addCloud(c, world.padding(), impl.world_);
  }
  for (const RobotLink& l : robot.links()) impl.linkNames_.push_back(l.name);
  impl.obstacleWorlds_ = [&world, cover = options.spheres] {
    return spheres::robotObstacleWorlds(world, cover);
  };
  impl.finish(std::move(fixed));
  impl.orderChecks(robot.lower(), robot.upper(), kOrderSamples);
  std::vector<double> travel(static_cast<std::size_t>(robot.dof()));
  for (int v = 0; v < robot.dof(); ++v) {
    travel[static_cast<std::size_t>(v)] =
        std::max(std::abs(robot.lower()[v]), std::abs(robot.upper()[v]));
  }
  impl.prepareMotions(travel);
}

SphereCollisionChecker::SphereCollisionChecker(const PointWorld& world,
                                               const SphereCheckerOptions& options)
    : CollisionChecker(resolutionOf(options, world.resolution())),
      impl_(std::make_unique<Impl>(options)) {
  if (!(options.pointRadius >= 0) || !std::isfinite(options.pointRadius)) {
    throw Error("collision 'spheres': point_radius must be >= 0");
  }
  Impl& impl = *impl_;
  impl.dof_ = world.dimension();
  spheres::buildPointRobot(world.dimension(), options.pointRadius, impl.robot_);
  for (const AxisBox& b : world.boxes()) spheres::addAxisBox(b, impl.world_);
  for (std::size_t i = 0; i < world.polygons().size(); ++i) {
    spheres::addPrism(world.polygons()[i], i, impl.world_);
  }
  impl.obstacleWorlds_ = [&world] { return spheres::pointObstacleWorlds(world); };
  impl.finish(RobotData{});
  // The point robot has no revolute joint, so no joint's rate depends on a prismatic travel.
  impl.prepareMotions(std::vector<double>(static_cast<std::size_t>(impl.dof_), 0.0));
}

SphereCollisionChecker::~SphereCollisionChecker() = default;

std::string SphereCollisionChecker::isa() const { return impl_->kernel_->isa; }
int SphereCollisionChecker::numSpheres() const {
  return impl_->robotView_.linkBegin[impl_->robotView_.numLinks];
}
int SphereCollisionChecker::numObstacles() const { return impl_->world_.count(); }
int SphereCollisionChecker::numSelfPairs() const { return impl_->numPairs_; }
void SphereCollisionChecker::validateViews() { impl_->validateViews(); }

std::vector<Eigen::Vector3d> SphereCollisionChecker::posedSpheres(ConstStateRef q, int link) {
  requireFiniteState(q, impl_->dof_, "collision 'spheres': state");
  return impl_->posedSpheres(q, link);
}

double SphereCollisionChecker::motionSpeedBound(ConstStateRef a, ConstStateRef b, int link,
                                                int other) {
  requireFiniteState(a, impl_->dof_, "collision 'spheres': motion start");
  requireFiniteState(b, impl_->dof_, "collision 'spheres': motion end");
  return impl_->motionSpeedBound(a, b, link, other);
}

bool SphereCollisionChecker::doIsValid(ConstStateRef x) { return impl_->validState(x); }

std::optional<ContactPair> SphereCollisionChecker::doContact(ConstStateRef x) {
  requireFiniteState(x, impl_->dof_, "collision 'spheres': state");
  return impl_->contact(x);
}

bool SphereCollisionChecker::doIsValidMotion(ConstStateRef a, ConstStateRef b) {
  std::uint64_t checked = 0;
  const long n = static_cast<long>(statesFor((b - a).norm()));
  const bool valid = impl_->validMotion(a, b, n, deadline(), checked);
  addStateChecks(checked);
  return valid;
}

}  // namespace lesplan
