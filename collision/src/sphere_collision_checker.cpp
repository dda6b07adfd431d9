#include "lesplan/collision/sphere_collision_checker.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>

#include "convex_hull_planes.h"
#include "lesplan/collision/bullet_collision_checker.h"
#include "lesplan/collision/point_cloud_index.h"
#include "lesplan/core/rng.h"
#include "sphere_kernel.h"
#include "sphere_motion_rates.h"

namespace lesplan {
namespace {

using spheres::kLanes;

/// 12 floats: row-major rotation, then translation.
void putTransform(const Eigen::Isometry3d& t, std::vector<float>& out) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out.push_back(static_cast<float>(t.linear()(i, j)));
  }
  for (int i = 0; i < 3; ++i) out.push_back(static_cast<float>(t.translation()[i]));
}

void putSphere(const Eigen::Vector3d& c, double r, std::vector<float>& out) {
  out.insert(out.end(), {static_cast<float>(c.x()), static_cast<float>(c.y()),
                         static_cast<float>(c.z()), static_cast<float>(r)});
}

/// A rotation M with M e_z = axis (unit).
Eigen::Matrix3d alignZ(const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
}

/// For a rotation within 1e-12 of a signed permutation: the row of each column's nonzero entry,
/// with `snapped` set to the exact permutation; otherwise {-1, -1, -1}.
std::array<int, 3> signedPermutation(const Eigen::Matrix3d& r, Eigen::Matrix3d& snapped) {
  std::array<int, 3> perm{-1, -1, -1};
  Eigen::Matrix3d exact = Eigen::Matrix3d::Zero();
  for (int j = 0; j < 3; ++j) {
    for (int k = 0; k < 3; ++k) {
      if (std::abs(std::abs(r(k, j)) - 1.0) < 1e-12) {
        perm[static_cast<std::size_t>(j)] = k;
        exact(k, j) = r(k, j) > 0 ? 1.0 : -1.0;
      }
    }
  }
  if ((r - exact).cwiseAbs().maxCoeff() > 1e-12 || perm[0] < 0 || perm[1] < 0 || perm[2] < 0) {
    return {-1, -1, -1};
  }
  snapped = exact;
  return perm;
}

/// The arrays behind a RobotView (see sphere_kernel.h).
struct RobotData {
  std::vector<int> bodyParent, bodyVariable, bodyPrismatic, bodyPerm;
  std::vector<int> bodyVariableLanes;  ///< built from bodyVariable by view()
  std::vector<float> bodyOrigin;
  std::vector<int> linkBody, linkBegin{0}, linkBlock{0};
  std::vector<float> bound, sphere, sphereBlocks;
  std::vector<float> boundLanes, sphereLanes;  ///< built from bound and sphere by view()
  std::vector<int> envLinks, pairs;
  std::vector<int> pairBoundIndex;  ///< built from pairs by view()
  std::vector<float> pairReach;
  std::vector<int> robotLink;  ///< view link -> link of the robot model (-1: point robot)
  bool pairsFirst = false;     ///< RobotView::pairsFirst
  int numLeadPairs = 0;        ///< RobotView::numLeadPairs (at most the pairs there are)

  int addBody(int parent, int variable, bool prismatic, const Eigen::Isometry3d& origin) {
    bodyParent.push_back(parent);
    bodyVariable.push_back(variable);
    bodyPrismatic.push_back(prismatic ? 1 : 0);
    Eigen::Isometry3d snapped = origin;
    Eigen::Matrix3d rotation = origin.linear();
    const auto perm = signedPermutation(origin.linear(), rotation);
    snapped.linear() = rotation;
    bodyPerm.insert(bodyPerm.end(), perm.begin(), perm.end());
    putTransform(snapped, bodyOrigin);
    return static_cast<int>(bodyParent.size()) - 1;
  }
  /// A link of `body` with `spheres` and bounding sphere `b`, all in the body frame.
  void addLink(int body, const std::vector<Sphere>& spheres, const Sphere& b, int modelLink) {
    linkBody.push_back(body);
    for (const Sphere& s : spheres) putSphere(s.centre, s.radius, sphere);
    linkBegin.push_back(linkBegin.back() + static_cast<int>(spheres.size()));
    const int blocks = (static_cast<int>(spheres.size()) + kLanes - 1) / kLanes;
    for (int b = 0; b < blocks; ++b) {
      float block[4][kLanes] = {};
      for (int k = 0; k < kLanes; ++k) {
        const std::size_t i = static_cast<std::size_t>(b * kLanes + k);
        const bool real = i < spheres.size();
        block[0][k] = real ? static_cast<float>(spheres[i].centre.x()) : 1e18f;
        block[1][k] = real ? static_cast<float>(spheres[i].centre.y()) : 0.0f;
        block[2][k] = real ? static_cast<float>(spheres[i].centre.z()) : 0.0f;
        block[3][k] = real ? static_cast<float>(spheres[i].radius) : 0.0f;
      }
      for (const auto& row : block) sphereBlocks.insert(sphereBlocks.end(), row, row + kLanes);
    }
    linkBlock.push_back(linkBlock.back() + blocks);
    putSphere(b.centre, b.radius, bound);
    robotLink.push_back(modelLink);
  }
  /// x, y and z of each sphere (x y z r records), each repeated kLanes times.
  static std::vector<float> centreLanes(const std::vector<float>& records) {
    std::vector<float> lanes;
    for (std::size_t i = 0; i + 3 < records.size(); i += 4) {
      for (std::size_t d = 0; d < 3; ++d) lanes.insert(lanes.end(), kLanes, records[i + d]);
    }
    return lanes;
  }
  /// The view of the arrays (the pairs' blocks rebuilt from `pairs`).
  [[nodiscard]] spheres::RobotView view() {
    const std::size_t numPairs = pairs.size() / 2;
    const std::size_t lead = std::min(numPairs, static_cast<std::size_t>(numLeadPairs));
    const std::size_t blocks = (numPairs - lead + kLanes - 1) / kLanes;
    pairBoundIndex.assign(2 * kLanes * blocks, 0);
    pairReach.assign(kLanes * blocks, 0.0f);
    for (std::size_t p = lead; p < numPairs; ++p) {
      const std::size_t blk = (p - lead) / kLanes, slot = (p - lead) % kLanes;
      const int a = pairs[2 * p], b = pairs[2 * p + 1];
      pairBoundIndex[2 * kLanes * blk + slot] = 4 * a;
      pairBoundIndex[2 * kLanes * blk + kLanes + slot] = 4 * b;
      pairReach[kLanes * blk + slot] =
          bound[4 * static_cast<std::size_t>(a) + 3] + bound[4 * static_cast<std::size_t>(b) + 3];
    }
    boundLanes = centreLanes(bound);
    sphereLanes = centreLanes(sphere);
    spheres::RobotView v;
    v.numBodies = static_cast<int>(bodyParent.size());
    v.bodyParent = bodyParent.data();
    v.bodyVariable = bodyVariable.data();
    bodyVariableLanes = bodyVariable;
    bodyVariableLanes.resize((bodyVariable.size() + kLanes - 1) / kLanes * kLanes, 0);
    v.bodyVariableLanes = bodyVariableLanes.data();
    v.numVariables =
        bodyVariable.empty() ? 0 : *std::max_element(bodyVariable.begin(), bodyVariable.end()) + 1;
    v.bodyPrismatic = bodyPrismatic.data();
    v.bodyOrigin = bodyOrigin.data();
    v.bodyPerm = bodyPerm.data();
    v.pairsFirst = pairsFirst;
    v.numLeadPairs = static_cast<int>(lead);
    v.numLinks = static_cast<int>(linkBody.size());
    v.linkBody = linkBody.data();
    v.linkBegin = linkBegin.data();
    v.bound = bound.data();
    v.sphere = sphere.data();
    v.boundLanes = boundLanes.data();
    v.sphereLanes = sphereLanes.data();
    v.linkBlock = linkBlock.data();
    v.sphereBlocks = sphereBlocks.data();
    v.numEnvLinks = static_cast<int>(envLinks.size());
    v.envLinks = envLinks.data();
    v.numPairs = static_cast<int>(pairs.size() / 2);
    v.pairs = pairs.data();
    v.pairBoundIndex = pairBoundIndex.data();
    v.pairReach = pairReach.data();
    return v;
  }
};

/// The arrays behind a WorldView.
struct WorldData {
  std::vector<float> spheres, capsules, axisBoxes, boxes, cylinders, polytopes;
  int numPolytopes = 0;
  std::vector<std::unique_ptr<PointCloudIndex>> clouds;
  std::vector<const void*> cloudPointers;
  std::vector<float> cloudBounds;
  /// Blocks of kLanes obstacles (spheres::WorldBlocks), built by buildBlocks().
  std::vector<float> axisBoxBlocks, boxBlocks, sphereBlocks, capsuleBlocks, cylinderBlocks;

  /// Records of `size` floats, regrouped parameter-major in blocks of kLanes; empty slots get
  /// `far`, a record of an obstacle no robot reaches.
  static std::vector<float> blocksOf(const std::vector<float>& records, int size,
                                     const std::vector<float>& far) {
    const std::size_t n = records.size() / static_cast<std::size_t>(size);
    const std::size_t blocks = (n + kLanes - 1) / kLanes;
    std::vector<float> out(blocks * static_cast<std::size_t>(size * kLanes));
    for (std::size_t b = 0; b < blocks; ++b) {
      for (int slot = 0; slot < kLanes; ++slot) {
        const std::size_t k = b * kLanes + static_cast<std::size_t>(slot);
        for (int i = 0; i < size; ++i) {
          const float v =
              k < n ? records[k * static_cast<std::size_t>(size) + static_cast<std::size_t>(i)]
                    : far[static_cast<std::size_t>(i)];
          out[(b * static_cast<std::size_t>(size) + static_cast<std::size_t>(i)) * kLanes +
              static_cast<std::size_t>(slot)] = v;
        }
      }
    }
    return out;
  }
  std::vector<float> aabbs;
  /// An empty AABB slot: min above max, so nothing overlaps it.
  static constexpr float kFarBox = 1e30f;

  /// The boxes of every record, in the order of WorldView::aabbs, grown by 1e-4 relative to
  /// their size and 1e-6 absolute against float rounding.
  void buildAabbs() {
    aabbs.clear();
    auto put = [this](Eigen::Vector3d lo, Eigen::Vector3d hi) {
      const Eigen::Vector3d grow = Eigen::Vector3d::Constant(1e-6) + 1e-4 * (hi - lo).cwiseAbs() +
                                   1e-6 * lo.cwiseAbs().cwiseMax(hi.cwiseAbs());
      lo -= grow;
      hi += grow;
      for (int i = 0; i < 3; ++i) aabbs.push_back(static_cast<float>(lo[i]));
      for (int i = 0; i < 3; ++i) aabbs.push_back(static_cast<float>(hi[i]));
    };
    auto vec = [](const float* p) { return Eigen::Vector3d(p[0], p[1], p[2]); };
    for (std::size_t i = 0; i < axisBoxes.size(); i += 6) {
      put(vec(&axisBoxes[i]) - vec(&axisBoxes[i + 3]), vec(&axisBoxes[i]) + vec(&axisBoxes[i + 3]));
    }
    for (std::size_t i = 0; i < boxes.size(); i += 15) {
      Eigen::Matrix3d rt;  // rows of the world-to-box rotation
      for (int r = 0; r < 3; ++r) rt.row(r) = vec(&boxes[i + 3 + 3 * static_cast<std::size_t>(r)]);
      const Eigen::Vector3d extent = rt.transpose().cwiseAbs() * vec(&boxes[i + 12]);
      put(vec(&boxes[i]) - extent, vec(&boxes[i]) + extent);
    }
    for (std::size_t i = 0; i < spheres.size(); i += 4) {
      const Eigen::Vector3d r = Eigen::Vector3d::Constant(spheres[i + 3]);
      put(vec(&spheres[i]) - r, vec(&spheres[i]) + r);
    }
    for (std::size_t i = 0; i < capsules.size(); i += 8) {
      const Eigen::Vector3d p0 = vec(&capsules[i]), p1 = p0 + vec(&capsules[i + 3]);
      const Eigen::Vector3d r = Eigen::Vector3d::Constant(capsules[i + 7]);
      put(p0.cwiseMin(p1) - r, p0.cwiseMax(p1) + r);
    }
    for (std::size_t i = 0; i < cylinders.size(); i += 8) {
      const Eigen::Vector3d extent = vec(&cylinders[i + 3]).cwiseAbs() * cylinders[i + 7] +
                                     Eigen::Vector3d::Constant(cylinders[i + 6]);
      put(vec(&cylinders[i]) - extent, vec(&cylinders[i]) + extent);
    }
  }

  std::vector<float> aabbBlocks;

  void buildBlocks() {
    buildAabbs();
    aabbBlocks = blocksOf(aabbs, 6, {kFarBox, kFarBox, kFarBox, -kFarBox, -kFarBox, -kFarBox});
    constexpr float kFar = 1e18f;
    axisBoxBlocks = blocksOf(axisBoxes, 6, {kFar, kFar, kFar, 0, 0, 0});
    boxBlocks = blocksOf(boxes, 15, {kFar, kFar, kFar, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0});
    sphereBlocks = blocksOf(spheres, 4, {kFar, kFar, kFar, 0});
    capsuleBlocks = blocksOf(capsules, 8, {kFar, kFar, kFar, 0, 0, 0, 0, 0});
    cylinderBlocks = blocksOf(cylinders, 8, {kFar, kFar, kFar, 0, 0, 1, 0, 0});
  }

  [[nodiscard]] int count() const {
    return static_cast<int>(spheres.size() / 4 + capsules.size() / 8 + axisBoxes.size() / 6 +
                            boxes.size() / 15 + cylinders.size() / 8 + clouds.size()) +
           numPolytopes;
  }
  [[nodiscard]] spheres::WorldView view() const {
    spheres::WorldView v;
    v.numSpheres = static_cast<int>(spheres.size() / 4);
    v.spheres = spheres.data();
    v.numCapsules = static_cast<int>(capsules.size() / 8);
    v.capsules = capsules.data();
    v.aabbs = aabbs.data();
    v.numAabbBlocks = static_cast<int>(aabbBlocks.size() / (6 * kLanes));
    v.aabbBlocks = aabbBlocks.data();
    v.numAxisBoxes = static_cast<int>(axisBoxes.size() / 6);
    v.axisBoxes = axisBoxes.data();
    v.numBoxes = static_cast<int>(boxes.size() / 15);
    v.boxes = boxes.data();
    v.numCylinders = static_cast<int>(cylinders.size() / 8);
    v.cylinders = cylinders.data();
    v.numPolytopes = numPolytopes;
    v.polytopes = polytopes.data();
    v.numClouds = static_cast<int>(clouds.size());
    v.clouds = cloudPointers.data();
    v.cloudBounds = cloudBounds.data();
    auto blocks = [](const std::vector<float>& b, int size) {
      return static_cast<int>(b.size() / static_cast<std::size_t>(size * kLanes));
    };
    v.blocks.numAxisBoxes = blocks(axisBoxBlocks, 6);
    v.blocks.axisBoxes = axisBoxBlocks.data();
    v.blocks.numBoxes = blocks(boxBlocks, 15);
    v.blocks.boxes = boxBlocks.data();
    v.blocks.numSpheres = blocks(sphereBlocks, 4);
    v.blocks.spheres = sphereBlocks.data();
    v.blocks.numCapsules = blocks(capsuleBlocks, 8);
    v.blocks.capsules = capsuleBlocks.data();
    v.blocks.numCylinders = blocks(cylinderBlocks, 8);
    v.blocks.cylinders = cylinderBlocks.data();
    v.cloudQuery = [](const void* cloud, float x, float y, float z, float r) {
      return static_cast<const PointCloudIndex*>(cloud)->intersectsSphere(x, y, z, r);
    };
    return v;
  }

  /// A box; one whose rotation is the identity (to 1e-12) takes the cheaper axis-aligned test.
  void addBox(const Eigen::Isometry3d& pose, const Eigen::Vector3d& half) {
    const Eigen::Matrix3d& r = pose.linear();
    if ((r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-12) {
      for (int i = 0; i < 3; ++i) axisBoxes.push_back(static_cast<float>(pose.translation()[i]));
      for (int i = 0; i < 3; ++i) axisBoxes.push_back(static_cast<float>(half[i]));
      return;
    }
    for (int i = 0; i < 3; ++i) boxes.push_back(static_cast<float>(pose.translation()[i]));
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) boxes.push_back(static_cast<float>(r(j, i)));  // rows of R^T
    }
    for (int i = 0; i < 3; ++i) boxes.push_back(static_cast<float>(half[i]));
  }
  void addCylinder(const Eigen::Isometry3d& pose, double radius, double halfLength) {
    const Eigen::Vector3d axis = pose.linear().col(2);
    for (int i = 0; i < 3; ++i) cylinders.push_back(static_cast<float>(pose.translation()[i]));
    for (int i = 0; i < 3; ++i) cylinders.push_back(static_cast<float>(axis[i]));
    cylinders.push_back(static_cast<float>(radius));
    cylinders.push_back(static_cast<float>(halfLength));
  }
  void addCapsule(const Eigen::Isometry3d& pose, double radius, double length) {
    const Eigen::Vector3d d = pose.linear().col(2) * length;
    const Eigen::Vector3d p0 = pose.translation() - d / 2;
    for (int i = 0; i < 3; ++i) capsules.push_back(static_cast<float>(p0[i]));
    for (int i = 0; i < 3; ++i) capsules.push_back(static_cast<float>(d[i]));
    capsules.push_back(length > 0 ? static_cast<float>(1.0 / (length * length)) : 0.0f);
    capsules.push_back(static_cast<float>(radius));
  }
  /// A convex polytope: planes (n, d) moved out by `pad`, bounded by a sphere around `points`.
  void addPolytope(const std::vector<Eigen::Vector4d>& planes,
                   const std::vector<Eigen::Vector3d>& points, double pad) {
    Eigen::Vector3d lo = points.front(), hi = points.front();
    for (const auto& p : points) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const Eigen::Vector3d centre = (lo + hi) / 2;
    double radius = 0;
    for (const auto& p : points) radius = std::max(radius, (p - centre).norm());
    polytopes.push_back(static_cast<float>(planes.size()));
    putSphere(centre, radius + pad + 1e-6, polytopes);
    for (const auto& p : planes) {
      polytopes.insert(polytopes.end(), {static_cast<float>(p[0]), static_cast<float>(p[1]),
                                         static_cast<float>(p[2]), static_cast<float>(p[3] + pad)});
    }
    ++numPolytopes;
  }
};

/// The vertices of a cone's circumscribed pyramid (32-gon base), in the cone's frame.
std::vector<Eigen::Vector3d> conePyramid(const CollisionPrimitive& cone) {
  constexpr int kSides = 32;
  const double r = cone.size.x() / std::cos(std::numbers::pi / kSides);
  const double h = cone.size.y();
  std::vector<Eigen::Vector3d> v{Eigen::Vector3d(0, 0, h / 2)};
  for (int i = 0; i < kSides; ++i) {
    const double a = 2 * std::numbers::pi * i / kSides;
    v.emplace_back(r * std::cos(a), r * std::sin(a), -h / 2);
  }
  return v;
}

/// A cone or convex mesh as a polytope, or, for a flat one, as the spheres covering it.
void addHull(const CollisionPrimitive& shape, double pad, const SphereGenerationOptions& cover,
             WorldData& w) {
  std::vector<Eigen::Vector3d> points =
      shape.type == CollisionPrimitive::Type::kCone ? conePyramid(shape) : shape.vertices;
  for (auto& p : points) p = shape.origin * p;
  if (const auto planes = convexHullPlanes(points)) {
    w.addPolytope(*planes, points, pad);
    return;
  }
  for (const Sphere& s : coverPrimitive(shape, cover))
    putSphere(s.centre, s.radius + pad, w.spheres);
}

void addObstacle(const CollisionPrimitive& s, double pad, const SphereGenerationOptions& cover,
                 WorldData& w) {
  using T = CollisionPrimitive::Type;
  switch (s.type) {
    case T::kBox:
      w.addBox(s.origin, s.size / 2 + Eigen::Vector3d::Constant(pad));
      break;
    case T::kSphere:
      putSphere(s.origin.translation(), s.size.x() + pad, w.spheres);
      break;
    case T::kCylinder:
      w.addCylinder(s.origin, s.size.x() + pad, s.size.y() / 2 + pad);
      break;
    case T::kCapsule:
      w.addCapsule(s.origin, s.size.x() + pad, s.size.y());
      break;
    case T::kCone:
    case T::kConvexMesh:
      addHull(s, pad, cover, w);
      break;
  }
}

void addCloud(const PointCloud& cloud, double pad, WorldData& w) {
  if (cloud.points.empty()) return;
  auto index = std::make_unique<PointCloudIndex>(cloud.points, cloud.radii, pad);
  const Eigen::Vector3f lo = index->lower(), hi = index->upper();
  for (int i = 0; i < 3; ++i) w.cloudBounds.push_back(lo[i]);
  for (int i = 0; i < 3; ++i) w.cloudBounds.push_back(hi[i]);
  w.cloudPointers.push_back(index.get());
  w.clouds.push_back(std::move(index));
}

/// Obstacles one by one, each a world of its own with its name, for contact().
using ObstacleWorlds = std::vector<std::pair<std::string, std::unique_ptr<WorldData>>>;

/// The obstacles and point clouds of a robot world, one world each, named as `bullet` names
/// them (a cloud by its name: which point meets the robot is not resolved).
ObstacleWorlds robotObstacleWorlds(const RobotWorld& world, const SphereGenerationOptions& cover) {
  ObstacleWorlds out;
  auto add = [&out](const std::string& name) {
    out.emplace_back(name, std::make_unique<WorldData>());
    return out.back().second.get();
  };
  for (const auto& o : world.scene().obstacles)
    addObstacle(o.shape, world.padding(), cover, *add(o.name));
  for (const auto& c : world.scene().pointClouds) addCloud(c, world.padding(), *add(c.name));
  for (auto& [name, w] : out) w->buildBlocks();
  return out;
}

/// Where a link frame sits: in which body, and its pose in that body's frame.
struct LinkFrame {
  int body = 0;
  Eigen::Isometry3d inBody = Eigen::Isometry3d::Identity();
};

/// A fixed or inactive joint: the child frame in its parent's body (held positions applied).
Eigen::Isometry3d heldJoint(const RobotLink& l, const Eigen::Isometry3d& parentInBody) {
  Eigen::Isometry3d t = parentInBody * l.jointOrigin;
  if (l.jointType == JointType::kRevolute && l.heldPosition != 0.0) {
    t.linear() *= Eigen::AngleAxisd(l.heldPosition, l.axis).toRotationMatrix();
  } else if (l.jointType == JointType::kPrismatic && l.heldPosition != 0.0) {
    t.translation() += t.linear() * (l.axis * l.heldPosition);
  }
  return t;
}

/// One body per active joint, its axis turned onto z; every link's frame in its body.
std::vector<LinkFrame> buildBodies(const RobotModel& robot, RobotData& data) {
  data.addBody(-1, 0, false, Eigen::Isometry3d::Identity());
  std::vector<LinkFrame> frames(static_cast<std::size_t>(robot.numLinks()));
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const RobotLink& l = robot.links()[i];
    if (l.parent < 0) {
      frames[i].inBody = l.jointOrigin;
      continue;
    }
    const LinkFrame& p = frames[static_cast<std::size_t>(l.parent)];
    if (l.variable < 0) {
      frames[i] = {p.body, heldJoint(l, p.inBody)};
      continue;
    }
    const Eigen::Matrix3d m = alignZ(l.axis);
    Eigen::Isometry3d origin = p.inBody * l.jointOrigin;
    origin.linear() = origin.linear() * m;
    frames[i].body = data.addBody(p.body, l.variable, l.jointType == JointType::kPrismatic, origin);
    frames[i].inBody = Eigen::Isometry3d(m.transpose());
  }
  return frames;
}

Sphere transformed(const Eigen::Isometry3d& t, const Sphere& s) { return {t * s.centre, s.radius}; }

/// The links with spheres, in their bodies' frames; moving ones go to data.envLinks, those fixed
/// to the root to `fixedLinks`. Returns the view index of each model link (-1: no spheres).
std::vector<int> addLinks(const RobotModel& robot, const SphereModel& model,
                          const std::vector<LinkFrame>& frames, RobotData& data,
                          std::vector<int>& fixedLinks) {
  std::vector<int> viewOf(static_cast<std::size_t>(robot.numLinks()), -1);
  for (int i = 0; i < robot.numLinks(); ++i) {
    if (model.spheres(i).empty()) continue;
    const LinkFrame& f = frames[static_cast<std::size_t>(i)];
    std::vector<Sphere> inBody;
    for (const Sphere& s : model.spheres(i)) inBody.push_back(transformed(f.inBody, s));
    const int v = static_cast<int>(data.linkBody.size());
    viewOf[static_cast<std::size_t>(i)] = v;
    data.addLink(f.body, inBody, transformed(f.inBody, model.bound(i)), i);
    (f.body != 0 ? data.envLinks : fixedLinks).push_back(v);
  }
  return viewOf;
}

/// The link pairs outside the allowed-collision matrix: pairs on different bodies go to
/// data.pairs; rigid pairs (one body, not the root's) to `rigidPairs`; pairs fixed to the root
/// are not checked (as `bullet`).
void addSelfPairs(const RobotModel& robot, const AllowedCollisionMatrix& allowed,
                  const std::vector<int>& viewOf, RobotData& data, std::vector<int>& rigidPairs) {
  for (int i = 0; i < robot.numLinks(); ++i) {
    for (int k = i + 1; k < robot.numLinks(); ++k) {
      const int a = viewOf[static_cast<std::size_t>(i)], b = viewOf[static_cast<std::size_t>(k)];
      if (a < 0 || b < 0 || allowed.allowed(i, k)) continue;
      const int ba = data.linkBody[static_cast<std::size_t>(a)];
      const int bb = data.linkBody[static_cast<std::size_t>(b)];
      if (ba == 0 && bb == 0) continue;
      std::vector<int>& list = ba != bb ? data.pairs : rigidPairs;
      list.insert(list.end(), {a, b});
    }
  }
}

/// A point robot: one prismatic body per coordinate (x, y[, z]) and one sphere at the last.
void buildPointRobot(int dimension, double radius, RobotData& data) {
  data.addBody(-1, 0, false, Eigen::Isometry3d::Identity());
  Eigen::Matrix3d previous = Eigen::Matrix3d::Identity();
  for (int d = 0; d < dimension; ++d) {
    const Eigen::Matrix3d m = alignZ(Eigen::Vector3d::Unit(d));
    data.addBody(d, d, true, Eigen::Isometry3d(previous.transpose() * m));
    previous = m;
  }
  const Sphere s{Eigen::Vector3d::Zero(), radius};
  data.addLink(dimension, {s}, s, -1);
  data.envLinks.push_back(0);
}

/// An axis-aligned box of a point world (2-D: a prism over |z| <= 1, as `bullet` builds it).
void addAxisBox(const AxisBox& b, WorldData& w) {
  Eigen::Vector3d lo(0, 0, -1), hi(0, 0, 1);
  for (Eigen::Index i = 0; i < b.lower.size(); ++i) {
    lo[i] = b.lower[i];
    hi[i] = b.upper[i];
  }
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = (lo + hi) / 2;
  w.addBox(pose, (hi - lo) / 2);
}

/// A convex polygon of a 2-D point world as a prism over |z| <= 1: its edges' outward planes
/// and the two caps. Throws Error for a non-convex polygon.
void addPrism(const std::vector<Eigen::Vector2d>& poly, std::size_t index, WorldData& w) {
  double area = 0, sign = 0;
  const std::size_t n = poly.size();
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d e1 = poly[(k + 1) % n] - poly[k];
    const Eigen::Vector2d e2 = poly[(k + 2) % n] - poly[(k + 1) % n];
    const double cross = e1.x() * e2.y() - e1.y() * e2.x();
    area += poly[k].x() * poly[(k + 1) % n].y() - poly[(k + 1) % n].x() * poly[k].y();
    if (cross == 0) continue;
    if (sign == 0) sign = cross;
    if (cross * sign < 0) {
      throw Error("collision 'spheres': polygon " + std::to_string(index) + " is not convex");
    }
  }
  std::vector<Eigen::Vector4d> planes{{0, 0, 1, 1}, {0, 0, -1, 1}};
  std::vector<Eigen::Vector3d> corners;
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector2d e = poly[(k + 1) % n] - poly[k];
    if (!(e.norm() > 0)) continue;
    // Outward normal: right of the edge for counter-clockwise order (area > 0).
    Eigen::Vector2d normal =
        area > 0 ? Eigen::Vector2d(e.y(), -e.x()) : Eigen::Vector2d(-e.y(), e.x());
    normal.normalize();
    planes.emplace_back(normal.x(), normal.y(), 0.0, normal.dot(poly[k]));
    corners.emplace_back(poly[k].x(), poly[k].y(), -1.0);
    corners.emplace_back(poly[k].x(), poly[k].y(), 1.0);
  }
  w.addPolytope(planes, corners, 0.0);
}

/// The boxes and polygons of a point world, one world each, named as `bullet` names them.
ObstacleWorlds pointObstacleWorlds(const PointWorld& world) {
  ObstacleWorlds out;
  for (std::size_t i = 0; i < world.boxes().size(); ++i) {
    out.emplace_back("box " + std::to_string(i), std::make_unique<WorldData>());
    addAxisBox(world.boxes()[i], *out.back().second);
  }
  for (std::size_t i = 0; i < world.polygons().size(); ++i) {
    out.emplace_back("polygon " + std::to_string(i), std::make_unique<WorldData>());
    addPrism(world.polygons()[i], i, *out.back().second);
  }
  for (auto& [name, w] : out) w->buildBlocks();
  return out;
}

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
    step_.assign(q_.size(), 0.0);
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

  int countHits(const std::vector<State>& qs) {
    const spheres::RobotView v = robot_.view();
    int hits = 0;
    for (const State& q : qs)
      hits += kernel_->collidesOne(v, worldView_, q.data(), scratch()) ? 1 : 0;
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

  /// Batches of kLanes states between two polls of the deadline: the default motion check's
  /// kDeadlinePollStates states.
  static constexpr int kDeadlinePollBatches =
      static_cast<int>(CollisionChecker::kDeadlinePollStates) / kLanes;

  /// The motion bounds (SphereMotionRates) and the buffers of validMotion, once the checks are
  /// ordered. travel[v]: the largest |q_v| a prismatic variable reaches.
  void prepareMotions(const std::vector<double>& travel) {
    rates_ = spheres::SphereMotionRates(robotView_, dof_, travel);
    double extent = 0.0;
    for (const float x : world_.aabbs) extent = std::max(extent, std::abs(double(x)));
    screenMargin_ = static_cast<float>(
        kScreenMargin + kScreenRelativeMargin * (extent + std::min(rates_.reach(), 1e4)));
    absDelta_.assign(q_.size(), 0.0);
    queue_.reserve(kQueueReserve);
    // Speeds of the links, then of the pairs (one slot even without pairs).
    speed_.assign(static_cast<std::size_t>(rates_.numLinks() + std::max(1, rates_.numPairs())),
                  0.0f);
  }

  /// Growth added to every screened radius (metres) on top of the motion bound: float32
  /// rounding of the poses and distances, bounded by 1e-4 m plus 1e-5 of the coordinates'
  /// magnitude (the robot's reach and the obstacles' extent), far above float32's 6e-8.
  static constexpr double kScreenMargin = 1e-4;
  static constexpr double kScreenRelativeMargin = 1e-5;

  /// Stretches validMotion's queue holds without allocating: the queue holds disjoint stretches
  /// and, until it is compacted, at most 256 checked ones before them, so every motion of up to
  /// 1,900 states fits; a longer one grows it once, for good.
  static constexpr std::size_t kQueueReserve = 4096;

  /// States lo..hi of a motion (state i is a + (i/n)(b - a)).
  struct Stretch {
    long lo, hi;
  };

  /// Whether states a + (i/n)(b - a), i = 1..n (n = `states`), are all free: the answer of
  /// checking each, found by checking stretches of the motion first. A kernel call screens
  /// kLanes stretches, each at its middle with the robot grown by how far it can move within
  /// the stretch (SphereMotionRates); a stretch that may collide is halved, down to single
  /// states, which are checked exactly; the rest are free. Stretches go breadth first, so the
  /// motion is searched coarse to fine. False once `deadline` has passed (polled every
  /// kDeadlinePollBatches calls; the motion is then not checked to the end, so not valid).
  /// `checked` returns the number of kernel lanes used (stretches and states).
  bool validMotion(ConstStateRef a, ConstStateRef b, long n, const Deadline& deadline,
                   std::uint64_t& checked) {
    checked = 0;
    if (alwaysCollides_) {
      checked = 1;
      return false;
    }
    for (int v = 0; v < dof_; ++v) {
      const double delta = b[v] - a[v];
      absDelta_[v] = std::abs(delta);
      step_[v] = delta / static_cast<double>(n);
    }
    rates_.speeds(absDelta_.data(), speed_.data());
    const spheres::Growth growth{speed_.data(), speed_.data() + rates_.numLinks(), half_.f,
                                 laneMargin_.f};
    if (n >= kLanes && probeCollides(a, n, growth, checked)) return false;
    queue_.clear();
    queue_.push_back({1, n});
    std::size_t head = 0;
    const bool polling = !deadline.isNever();
    int untilPoll = kDeadlinePollBatches;
    Stretch lane[kLanes];
    while (head < queue_.size()) {
      if (polling && --untilPoll == 0) {
        if (deadline.expired()) return false;
        untilPoll = kDeadlinePollBatches;
      }
      const int lanes = takeBatch(head, lane);
      fillBatch(a, n, lane, lanes);
      checked += static_cast<std::uint64_t>(lanes);
      unsigned bits = kernel_->screen(robotView_, worldView_, q_.front().f, growth, scratch());
      for (bits &= (1u << lanes) - 1u; bits != 0; bits &= bits - 1) {
        const Stretch& s = lane[__builtin_ctz(bits)];
        if (s.lo == s.hi) return false;  // a state collides
        const long mid = s.lo + (s.hi - s.lo) / 2;
        queue_.push_back({s.lo, mid});
        queue_.push_back({mid + 1, s.hi});
      }
      if (head > 256 && 2 * head > queue_.size()) {
        queue_.erase(queue_.begin(), queue_.begin() + static_cast<std::ptrdiff_t>(head));
        head = 0;
      }
    }
    return true;
  }

  /// Whether one of kLanes states spread evenly over the motion, the last b, collides (checked
  /// exactly, as single states): most motions that collide do so at one of them (VAMP's rake),
  /// and are then refused by one kernel call instead of a descent through stretches.
  bool probeCollides(ConstStateRef a, long n, const spheres::Growth& growth,
                     std::uint64_t& checked) {
    Stretch lane[kLanes];
    for (int k = 0; k < kLanes; ++k) {
      const long i = (static_cast<long>(k) + 1) * n / kLanes;
      lane[k] = {i, i};
    }
    fillBatch(a, n, lane, kLanes);
    checked += kLanes;
    const unsigned bits = kernel_->screen(robotView_, worldView_, q_.front().f, growth, scratch());
    return (bits & ((1u << kLanes) - 1u)) != 0;
  }

  /// Up to kLanes stretches from the queue's head; while lanes are left, the widest of them is
  /// halved. Returns how many.
  int takeBatch(std::size_t& head, Stretch* lane) {
    int count = 0;
    while (count < kLanes && head < queue_.size()) lane[count++] = queue_[head++];
    while (count < kLanes) {
      int widest = 0;
      for (int k = 1; k < count; ++k) {
        if (lane[k].hi - lane[k].lo > lane[widest].hi - lane[widest].lo) widest = k;
      }
      const Stretch s = lane[widest];
      if (s.hi == s.lo) break;
      const long mid = s.lo + (s.hi - s.lo) / 2;
      lane[widest] = {s.lo, mid};
      lane[count++] = {mid + 1, s.hi};
    }
    return count;
  }

  /// The lanes' configurations (each stretch's middle) and the half-widths (in t) and margins
  /// of their growths (0 for a single state). Lanes beyond `lanes` repeat the first.
  void fillBatch(ConstStateRef a, long n, const Stretch* lane, int lanes) {
    double middle[kLanes];
    for (int k = 0; k < kLanes; ++k) {
      const Stretch& s = lane[k < lanes ? k : 0];
      middle[k] = 0.5 * static_cast<double>(s.lo + s.hi);
      half_.f[k] =
          static_cast<float>(0.5 * static_cast<double>(s.hi - s.lo) / static_cast<double>(n));
      laneMargin_.f[k] = s.hi == s.lo ? 0.0f : screenMargin_;
    }
    for (int v = 0; v < dof_; ++v) {
      const double from = a[v], step = step_[v];
      float* out = q_[v].f;
      for (int k = 0; k < kLanes; ++k) out[k] = static_cast<float>(from + step * middle[k]);
    }
  }

  double motionSpeedBound(ConstStateRef a, ConstStateRef b, int modelLink, int other) {
    for (int v = 0; v < dof_; ++v) absDelta_[v] = std::abs(b[v] - a[v]);
    rates_.speeds(absDelta_.data(), speed_.data());
    const std::vector<int>& link = robot_.robotLink;
    for (int p = 0; other >= 0 && p < rates_.numPairs(); ++p) {
      const int x = link[static_cast<std::size_t>(robot_.pairs[2 * p])];
      const int y = link[static_cast<std::size_t>(robot_.pairs[2 * p + 1])];
      if ((x == modelLink && y == other) || (x == other && y == modelLink)) {
        return speed_[static_cast<std::size_t>(rates_.numLinks() + p)];
      }
    }
    for (int l = 0; other < 0 && l < rates_.numLinks(); ++l) {
      if (link[static_cast<std::size_t>(l)] == modelLink)
        return speed_[static_cast<std::size_t>(l)];
    }
    return -1.0;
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

  struct alignas(32) Block {
    float f[kLanes] = {};
  };
  float* scratch() { return scratch_.front().f; }

  const spheres::Kernel* kernel_;
  RobotData robot_;
  WorldData world_;
  spheres::RobotView robotView_;
  spheres::WorldView worldView_;
  std::vector<Block> scratch_;
  std::vector<Block> q_;          ///< q_[v].f[k]: variable v of lane k
  std::vector<double> step_;      ///< per variable: the motion's step between interpolated states
  std::vector<double> absDelta_;  ///< per variable: |b - a| of the motion
  spheres::SphereMotionRates rates_;
  float screenMargin_ = kScreenMargin;
  std::vector<float> speed_;    ///< of the motion's links and pairs (SphereMotionRates::speeds)
  Block half_, laneMargin_;     ///< of the batch's stretches (spheres::Growth)
  std::vector<Stretch> queue_;  ///< stretches still to check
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
  const std::vector<LinkFrame> frames = buildBodies(robot, impl.robot_);
  RobotData fixed;  // what never changes: links fixed to the root, rigidly attached pairs
  const std::vector<int> viewOf = addLinks(robot, model, frames, impl.robot_, fixed.envLinks);
  addSelfPairs(robot, allowed, viewOf, impl.robot_, fixed.pairs);
  impl.numPairs_ = static_cast<int>(impl.robot_.pairs.size() / 2);
  for (const auto& o : world.scene().obstacles) {
    addObstacle(o.shape, world.padding(), options.spheres, impl.world_);
  }
  for (const auto& c : world.scene().pointClouds) addCloud(c, world.padding(), impl.world_);
  for (const RobotLink& l : robot.links()) impl.linkNames_.push_back(l.name);
  impl.obstacleWorlds_ = [&world, cover = options.spheres] {
    return robotObstacleWorlds(world, cover);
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
  buildPointRobot(world.dimension(), options.pointRadius, impl.robot_);
  for (const AxisBox& b : world.boxes()) addAxisBox(b, impl.world_);
  for (std::size_t i = 0; i < world.polygons().size(); ++i) {
    addPrism(world.polygons()[i], i, impl.world_);
  }
  impl.obstacleWorlds_ = [&world] { return pointObstacleWorlds(world); };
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
