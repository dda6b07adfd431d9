#pragma once
/// @file sphere_world_data.h
/// The world side of the `spheres` backend: the arrays behind a WorldView (sphere_kernel.h) and
/// how a scene's obstacles and point clouds, or a point world's boxes and polygons, become them
/// (private to lesplan::collision).

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "lesplan/collision/point_cloud_index.h"
#include "lesplan/robot/point_world.h"
#include "lesplan/robot/robot_world.h"
#include "lesplan/robot/sphere_model.h"
#include "sphere_kernel.h"
#include "sphere_records.h"

namespace lesplan::spheres {

/// Throws Error naming the first invariant of `v` that does not hold: counts >= 0, the arrays
/// present where their counts are positive, the kLanes blocks of each obstacle kind holding its
/// records in order (empty slots far away), one AABB per primitive obstacle in the stated order
/// and in blocks, each AABB holding its obstacle's record centre, polytope records of positive
/// plane counts, and clouds with a query. Called on every view a debug build makes, and by tests
/// (SphereCollisionChecker::validateViews).
void validateView(const WorldView& v);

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
  /// The view of the arrays; validated (validateView) in debug builds.
  [[nodiscard]] WorldView view() const;
  [[nodiscard]] WorldView viewUnchecked() const {
    WorldView v;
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

/// An obstacle of a scene (its shape inflated by `pad`); a cone or convex mesh becomes a
/// polytope, or, when flat, the spheres covering it (`cover`).
void addObstacle(const CollisionPrimitive& s, double pad, const SphereGenerationOptions& cover,
                 WorldData& w);
/// A point cloud, its points inflated by `pad`.
void addCloud(const PointCloud& cloud, double pad, WorldData& w);

/// Obstacles one by one, each a world of its own with its name, for contact().
using ObstacleWorlds = std::vector<std::pair<std::string, std::unique_ptr<WorldData>>>;

/// The obstacles and point clouds of a robot world, one world each, named as `bullet` names
/// them (a cloud by its name: which point meets the robot is not resolved).
ObstacleWorlds robotObstacleWorlds(const RobotWorld& world, const SphereGenerationOptions& cover);

/// An axis-aligned box of a point world (2-D: a prism over |z| <= 1, as `bullet` builds it).
void addAxisBox(const AxisBox& b, WorldData& w);

/// A convex polygon of a 2-D point world as a prism over |z| <= 1: its edges' outward planes
/// and the two caps. Throws Error for a non-convex polygon.
void addPrism(const std::vector<Eigen::Vector2d>& poly, std::size_t index, WorldData& w);

/// The boxes and polygons of a point world, one world each, named as `bullet` names them.
ObstacleWorlds pointObstacleWorlds(const PointWorld& world);

}  // namespace lesplan::spheres
