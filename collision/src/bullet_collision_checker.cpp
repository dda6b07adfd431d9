#include "lesplan/collision/bullet_collision_checker.h"

#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <btBulletCollisionCommon.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <vector>

#include "bullet_shapes.h"
#include "lesplan/core/rng.h"

namespace lesplan {
namespace {

using bullet::makeShape;
using bullet::toBullet;

/// Records whether the narrowphase reported a penetration (negative distance). Nothing is added
/// to the persistent manifold, so no contact survives from one check to the next.
class PenetrationResult final : public btManifoldResult {
 public:
  PenetrationResult(const btCollisionObjectWrapper* a, const btCollisionObjectWrapper* b)
      : btManifoldResult(a, b) {}
  void addContactPoint(const btVector3&, const btVector3&, btScalar depth) override {
    if (depth < 0) hit = true;
  }
  bool hit = false;
};

/// The Bullet world of a moving body (robot link volumes or a point's sphere) and its static
/// obstacles; queries it at the body's current pose. Subclasses build the world and pose the body.
///
/// Obstacles live in a btCollisionWorld whose btDbvtBroadphase (dynamic AABB tree) culls them:
/// each body volume's AABB is queried against the tree (aabbTest). Body volumes are
/// btCollisionObjects posed at each check; they are not inserted in the broadphase, so
/// teleporting between unrelated states never churns Bullet's pair cache. Volume pairs to check
/// for self-collision are listed once (addSelfPair) and culled by their AABBs. Narrowphase
/// algorithms (GJK/EPA, sphere-box, ...) are created once per volume pair and reused.
class BulletScene {
 public:
  BulletScene()
      : dispatcher_(&configuration_), world_(&dispatcher_, &broadphase_, &configuration_) {}
  BulletScene(const BulletScene&) = delete;
  BulletScene& operator=(const BulletScene&) = delete;

  virtual ~BulletScene() {
    auto release = [&](btCollisionAlgorithm* a) {
      if (a) {
        a->~btCollisionAlgorithm();
        dispatcher_.freeCollisionAlgorithm(a);
      }
    };
    for (auto& p : selfPairs_) release(p.algorithm);
    for (auto* a : sceneAlgorithms_) release(a);
    for (auto& o : obstacles_) world_.removeCollisionObject(o.get());
  }

  /// Poses the body volumes at q (world transforms and AABBs).
  virtual void pose(ConstStateRef q) = 0;

  /// Broadphase then narrowphase at the current pose: calls onHit(nameA, nameB, linkA, linkB)
  /// for each penetrating pair (linkB = -1 for an obstacle) until it returns true (stop).
  /// Returns the number of pairs that passed the broadphase.
  template <class OnHit>
  int narrowphase(OnHit&& onHit) {
    int candidates = 0;
    bool stop = false;
    // Robot against the scene: query the obstacles' AABB tree with each volume's AABB.
    if (!obstacles_.empty()) {
      for (std::size_t e = 0; e < elements_.size() && !stop; ++e) {
        const Element& el = elements_[e];
        if (!TestAabbAgainstAabb2(el.aabbMin, el.aabbMax, sceneMin_, sceneMax_)) continue;
        queryScene(el.aabbMin, el.aabbMax);
        for (int k : hits_) {
          ++candidates;
          btCollisionAlgorithm*& algorithm =
              sceneAlgorithms_[e * obstacles_.size() + static_cast<std::size_t>(k)];
          if (penetrates(*el.object, *obstacles_[static_cast<std::size_t>(k)], algorithm) &&
              onHit(el.name, obstacleNames_[static_cast<std::size_t>(k)], el.link, -1)) {
            stop = true;
            break;
          }
        }
      }
    }
    // Self-collision: the listed volume pairs whose AABBs overlap.
    for (SelfPair& p : selfPairs_) {
      if (stop) break;
      const Element& a = elements_[static_cast<std::size_t>(p.a)];
      const Element& b = elements_[static_cast<std::size_t>(p.b)];
      if (!TestAabbAgainstAabb2(a.aabbMin, a.aabbMax, b.aabbMin, b.aabbMax)) continue;
      ++candidates;
      if (penetrates(*a.object, *b.object, p.algorithm) && onHit(a.name, b.name, a.link, b.link)) {
        stop = true;
      }
    }
    return candidates;
  }

  bool valid(ConstStateRef q) {
    pose(q);
    bool hit = false;
    narrowphase([&](const std::string&, const std::string&, int, int) { return hit = true; });
    return !hit;
  }

  int numObjects() const { return static_cast<int>(elements_.size() + obstacles_.size()); }
  /// Broadphase only (for profiling): the number of candidate pairs at the current pose.
  int countCandidates() {
    int n = 0;
    for (const Element& el : elements_) {
      if (obstacles_.empty() ||
          !TestAabbAgainstAabb2(el.aabbMin, el.aabbMax, sceneMin_, sceneMax_)) {
        continue;
      }
      queryScene(el.aabbMin, el.aabbMax);
      n += static_cast<int>(hits_.size());
    }
    for (const SelfPair& p : selfPairs_) {
      const Element& a = elements_[static_cast<std::size_t>(p.a)];
      const Element& b = elements_[static_cast<std::size_t>(p.b)];
      n += TestAabbAgainstAabb2(a.aabbMin, a.aabbMax, b.aabbMin, b.aabbMax) ? 1 : 0;
    }
    return n;
  }

 protected:
  struct Element {
    std::unique_ptr<btCollisionObject> object;
    int link;
    Eigen::Isometry3d local;
    bool moving;
    std::string name;
    btVector3 aabbMin, aabbMax;
  };
  struct SelfPair {
    int a, b;
    btCollisionAlgorithm* algorithm;
  };
  /// Collects the obstacles whose tree leaves overlap a volume (the broadphase's dynamic AABB
  /// trees, queried with a persistent stack: no allocation per query).
  struct TreeQuery final : btDbvt::ICollide {
    void Process(const btDbvtNode* leaf) override {
      const auto* proxy = static_cast<const btBroadphaseProxy*>(leaf->data);
      hits->push_back(static_cast<const btCollisionObject*>(proxy->m_clientObject)->getUserIndex());
    }
    std::vector<int>* hits = nullptr;
  };

  /// Fills hits_ with the obstacles whose AABBs overlap [lo, hi].
  void queryScene(const btVector3& lo, const btVector3& hi) {
    hits_.clear();
    TreeQuery policy;
    policy.hits = &hits_;
    const btDbvtVolume volume = btDbvtVolume::FromMM(lo, hi);
    for (btDbvt& tree : broadphase_.m_sets) {
      if (tree.m_root) tree.collideTVNoStackAlloc(tree.m_root, volume, stack_, policy);
    }
  }

  bool penetrates(const btCollisionObject& a, const btCollisionObject& b,
                  btCollisionAlgorithm*& algorithm) {
    btCollisionObjectWrapper wa(nullptr, a.getCollisionShape(), &a, a.getWorldTransform(), -1, -1);
    btCollisionObjectWrapper wb(nullptr, b.getCollisionShape(), &b, b.getWorldTransform(), -1, -1);
    if (!algorithm) {
      algorithm = dispatcher_.findAlgorithm(&wa, &wb, nullptr, BT_CONTACT_POINT_ALGORITHMS);
    }
    PenetrationResult result(&wa, &wb);
    algorithm->processCollision(&wa, &wb, world_.getDispatchInfo(), &result);
    return result.hit;
  }

  void addElement(std::unique_ptr<btCollisionShape> shape, int link, const Eigen::Isometry3d& local,
                  bool moving, const std::string& name) {
    auto o = std::make_unique<btCollisionObject>();
    o->setCollisionShape(shape.get());
    o->setUserIndex(link);
    shapes_.push_back(std::move(shape));
    elements_.push_back({std::move(o), link, local, moving, name, btVector3(), btVector3()});
  }

  /// Keeps `shape` alive as long as the scene; returns it (to share between obstacles).
  btCollisionShape* ownShape(std::unique_ptr<btCollisionShape> shape) {
    shapes_.push_back(std::move(shape));
    return shapes_.back().get();
  }

  void addObstacle(std::unique_ptr<btCollisionShape> shape, const Eigen::Isometry3d& pose,
                   const std::string& name) {
    addObstacle(ownShape(std::move(shape)), pose, name);
  }

  /// An obstacle of a shape owned by the scene (ownShape), possibly shared with others.
  void addObstacle(btCollisionShape* shape, const Eigen::Isometry3d& pose,
                   const std::string& name) {
    auto o = std::make_unique<btCollisionObject>();
    o->setCollisionShape(shape);
    o->setWorldTransform(toBullet(pose));
    o->setUserIndex(static_cast<int>(obstacles_.size()));
    world_.addCollisionObject(o.get(), btBroadphaseProxy::StaticFilter,
                              btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
    btVector3 lo, hi;
    shape->getAabb(o->getWorldTransform(), lo, hi);
    broadphase_.setAabb(o->getBroadphaseHandle(), lo, hi, &dispatcher_);  // tight AABB
    if (obstacles_.empty()) {
      sceneMin_ = lo;
      sceneMax_ = hi;
    } else {
      sceneMin_.setMin(lo);
      sceneMax_.setMax(hi);
    }
    obstacles_.push_back(std::move(o));
    obstacleNames_.push_back(name);
  }

  void finish() {
    sceneAlgorithms_.assign(elements_.size() * obstacles_.size(), nullptr);
    broadphase_.optimize();
    stack_.reserve(128);
    hits_.reserve(obstacles_.size());
  }

  /// Checks the volumes a and b (indices of addElement calls) against each other.
  void addSelfPair(std::size_t a, std::size_t b) {
    selfPairs_.push_back({static_cast<int>(a), static_cast<int>(b), nullptr});
  }

  static void setPose(Element& e, const Eigen::Isometry3d& pose) {
    e.object->setWorldTransform(toBullet(pose));
    e.object->getCollisionShape()->getAabb(e.object->getWorldTransform(), e.aabbMin, e.aabbMax);
  }

  std::vector<Element> elements_;

 private:
  btDefaultCollisionConfiguration configuration_;
  btCollisionDispatcher dispatcher_;
  btDbvtBroadphase broadphase_;
  btCollisionWorld world_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<SelfPair> selfPairs_;
  std::vector<std::unique_ptr<btCollisionObject>> obstacles_;
  std::vector<std::string> obstacleNames_;
  std::vector<btCollisionAlgorithm*> sceneAlgorithms_;
  btVector3 sceneMin_, sceneMax_;
  btNodeStack stack_;
  std::vector<int> hits_;
};

/// A robot's link volumes (posed by forward kinematics) against a scene's obstacles inflated by
/// the padding, and self-collision between the link pairs outside the allowed-collision matrix.
/// The robot must outlive the scene; `allowed` and `scene` are read in the constructor only.
class RobotBulletScene final : public BulletScene {
 public:
  RobotBulletScene(const RobotModel& robot, const AllowedCollisionMatrix& allowed,
                   const Scene* scene, double padding)
      : robot_(robot),
        poses_(static_cast<std::size_t>(robot.numLinks()), Eigen::Isometry3d::Identity()) {
    addLinkVolumes();
    addSelfPairs(allowed);
    if (scene) {
      for (const auto& obstacle : scene->obstacles) {
        addObstacle(makeShape(obstacle.shape, padding), obstacle.shape.origin, obstacle.name);
      }
      for (const auto& cloud : scene->pointClouds) addPointCloud(cloud, padding);
    }
    finish();
  }

  void pose(ConstStateRef q) override {
    robot_.forwardKinematics(q, poses_);
    for (Element& e : elements_) {
      if (e.moving) setPose(e, poses_[static_cast<std::size_t>(e.link)] * e.local);
    }
  }

 private:
  /// One volume per collision primitive of each link, posed at the zero configuration. Links
  /// rigidly attached to the root never move: posed once, never updated.
  void addLinkVolumes() {
    const int n = robot_.numLinks();
    std::vector<char> moves(static_cast<std::size_t>(n), 0);
    for (int i = 0; i < n; ++i) {
      const auto& l = robot_.links()[static_cast<std::size_t>(i)];
      moves[static_cast<std::size_t>(i)] =
          l.parent >= 0 && (l.variable >= 0 || moves[static_cast<std::size_t>(l.parent)]);
    }
    robot_.forwardKinematics(State::Zero(robot_.dof()), poses_);
    for (int i = 0; i < n; ++i) {
      const auto& link = robot_.links()[static_cast<std::size_t>(i)];
      for (const auto& c : link.collisions) {
        addElement(makeShape(c, 0.0), i, c.origin, moves[static_cast<std::size_t>(i)] != 0,
                   link.name);
        setPose(elements_.back(), poses_[static_cast<std::size_t>(i)] * c.origin);
      }
    }
  }

  /// One sphere obstacle "<cloud>[i]" of radius r_i + padding per point (the broadphase's AABB
  /// tree culls them); points of equal radius share one btSphereShape.
  void addPointCloud(const PointCloud& cloud, double padding) {
    std::map<double, btCollisionShape*> spheres;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    for (std::size_t i = 0; i < cloud.points.size(); ++i) {
      const double r = cloud.radii[i] + padding;
      btCollisionShape*& sphere = spheres[r];
      if (!sphere) sphere = ownShape(std::make_unique<btSphereShape>(static_cast<btScalar>(r)));
      pose.translation() = cloud.points[i];
      addObstacle(sphere, pose, cloud.name + "[" + std::to_string(i) + "]");
    }
  }

  /// Every volume pair with a moving volume whose links are not allowed to collide.
  void addSelfPairs(const AllowedCollisionMatrix& allowed) {
    for (std::size_t a = 0; a < elements_.size(); ++a) {
      for (std::size_t b = a + 1; b < elements_.size(); ++b) {
        const Element& ea = elements_[a];
        const Element& eb = elements_[b];
        if ((ea.moving || eb.moving) && !allowed.allowed(ea.link, eb.link)) addSelfPair(a, b);
      }
    }
  }

  const RobotModel& robot_;
  std::vector<Eigen::Isometry3d> poses_;
};

/// Throws unless the polygon `index` of a point world is convex (collinear edges allowed).
void requireConvex(const std::vector<Eigen::Vector2d>& poly, std::size_t index) {
  double sign = 0;
  for (std::size_t k = 0; k < poly.size(); ++k) {
    const Eigen::Vector2d e1 = poly[(k + 1) % poly.size()] - poly[k];
    const Eigen::Vector2d e2 = poly[(k + 2) % poly.size()] - poly[(k + 1) % poly.size()];
    const double cross = e1.x() * e2.y() - e1.y() * e2.x();
    if (cross == 0) continue;
    if (sign == 0) sign = cross;
    if (cross * sign < 0) {
      throw Error("collision 'bullet': polygon " + std::to_string(index) +
                  " is not convex (only the cgal backend handles non-convex polygons)");
    }
  }
}

/// A point world: one sphere at the state (z = 0 in 2-D) against its boxes and convex polygons
/// (2-D obstacles are prisms with z in [-1, 1]).
class PointBulletScene final : public BulletScene {
 public:
  PointBulletScene(const PointWorld& world, double radius) : dimension_(world.dimension()) {
    addElement(std::make_unique<btSphereShape>(static_cast<btScalar>(radius)), 0,
               Eigen::Isometry3d::Identity(), true, "robot");
    for (std::size_t i = 0; i < world.boxes().size(); ++i) addBox(world.boxes()[i], i);
    for (std::size_t i = 0; i < world.polygons().size(); ++i) {
      addPolygon(world.polygons()[i], i);
    }
    finish();
  }

  void pose(ConstStateRef q) override {
    if (q.size() != dimension_) {
      throw Error("collision 'bullet': state has " + std::to_string(q.size()) +
                  " values, the point world has dimension " + std::to_string(dimension_));
    }
    Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
    t.translation() = Eigen::Vector3d(q[0], q[1], dimension_ == 3 ? q[2] : 0.0);
    setPose(elements_.front(), t);
  }

 private:
  void addBox(const AxisBox& b, std::size_t index) {
    CollisionPrimitive p;
    p.type = CollisionPrimitive::Type::kBox;
    Eigen::Vector3d lo(b.lower[0], b.lower[1], dimension_ == 3 ? b.lower[2] : -1.0);
    Eigen::Vector3d hi(b.upper[0], b.upper[1], dimension_ == 3 ? b.upper[2] : 1.0);
    p.size = hi - lo;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() = (lo + hi) / 2;
    addObstacle(makeShape(p, 0.0), pose, "box " + std::to_string(index));
  }

  void addPolygon(const std::vector<Eigen::Vector2d>& poly, std::size_t index) {
    requireConvex(poly, index);
    CollisionPrimitive p;
    p.type = CollisionPrimitive::Type::kConvexMesh;
    for (const auto& v : poly) {
      p.vertices.emplace_back(v.x(), v.y(), -1.0);
      p.vertices.emplace_back(v.x(), v.y(), 1.0);
    }
    auto shape = makeShape(p, 0.0);
    shape->setMargin(1e-9);
    addObstacle(std::move(shape), Eigen::Isometry3d::Identity(),
                "polygon " + std::to_string(index));
  }

  int dimension_;
};

}  // namespace

/// The checker's scene: a RobotBulletScene or a PointBulletScene.
class BulletCollisionChecker::Impl final {
 public:
  std::unique_ptr<BulletScene> scene;
};

BulletCollisionChecker::BulletCollisionChecker(const RobotWorld& world, double resolution)
    : CollisionChecker(resolution) {
  const AllowedCollisionMatrix& allowed = world.allowedCollisions([](const RobotModel& robot) {
    return computeAllowedCollisions(robot, kAllowedCollisionSamples, kAllowedCollisionSeed);
  });
  impl_ = std::make_unique<Impl>(Impl{
      std::make_unique<RobotBulletScene>(world.robot(), allowed, &world.scene(), world.padding())});
}

BulletCollisionChecker::BulletCollisionChecker(const PointWorld& world, double resolution,
                                               double pointRadius)
    : CollisionChecker(resolution) {
  if (!(pointRadius >= 0) || !std::isfinite(pointRadius)) {
    throw Error("collision 'bullet': point_radius must be >= 0");
  }
  impl_ = std::make_unique<Impl>(Impl{std::make_unique<PointBulletScene>(world, pointRadius)});
}

BulletCollisionChecker::~BulletCollisionChecker() = default;

bool BulletCollisionChecker::doIsValid(ConstStateRef x) { return impl_->scene->valid(x); }

int BulletCollisionChecker::numObjects() const { return impl_->scene->numObjects(); }

int BulletCollisionChecker::updateBroadphase(ConstStateRef q) {
  impl_->scene->pose(q);
  return impl_->scene->countCandidates();
}

std::optional<ContactPair> BulletCollisionChecker::findContact(ConstStateRef q) {
  impl_->scene->pose(q);
  std::optional<ContactPair> out;
  impl_->scene->narrowphase([&](const std::string& a, const std::string& b, int, int) {
    out.emplace(a, b);
    return true;
  });
  return out;
}

AllowedCollisionMatrix computeAllowedCollisions(const RobotModel& robot, int samples,
                                                std::uint64_t seed) {
  if (samples < 1) throw Error("allowed-collision sampling needs samples >= 1");
  AllowedCollisionMatrix allowed = adjacentLinkPairs(robot);
  const int n = robot.numLinks();
  std::vector<int> hits(static_cast<std::size_t>(n * n), 0);
  {
    RobotBulletScene impl(robot, allowed, nullptr, 0.0);
    Rng rng(seed);
    State q(robot.dof());
    for (int s = 0; s < samples; ++s) {
      for (int j = 0; j < robot.dof(); ++j) q[j] = rng.uniform(robot.lower()[j], robot.upper()[j]);
      impl.pose(q);
      // A link pair may have several volume pairs in contact: count it once per sample.
      std::vector<std::pair<int, int>> seen;
      impl.narrowphase([&](const std::string&, const std::string&, int i, int k) {
        if (i > k) std::swap(i, k);
        if (std::find(seen.begin(), seen.end(), std::make_pair(i, k)) == seen.end()) {
          seen.emplace_back(i, k);
          ++hits[static_cast<std::size_t>(i * n + k)];
        }
        return false;
      });
    }
  }
  for (int i = 0; i < n; ++i) {
    if (robot.links()[static_cast<std::size_t>(i)].collisions.empty()) continue;
    for (int k = i + 1; k < n; ++k) {
      if (robot.links()[static_cast<std::size_t>(k)].collisions.empty() || allowed.allowed(i, k)) {
        continue;
      }
      const int h = hits[static_cast<std::size_t>(i * n + k)];
      if (h == 0) allowed.allow(i, k, "never");
      if (h == samples) allowed.allow(i, k, "always");
    }
  }
  return allowed;
}

}  // namespace lesplan
