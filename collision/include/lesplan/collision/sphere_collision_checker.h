#pragma once
/// @file sphere_collision_checker.h
/// The `spheres` backend: the robot as spheres per link, posed by float32 forward kinematics in
/// SIMD lanes, against primitive obstacles; an edge's states checked eight at a time.

#include <memory>
#include <string>
#include <vector>

#include "lesplan/core/collision_checker.h"
#include "lesplan/core/params.h"
#include "lesplan/robot/point_world.h"
#include "lesplan/robot/robot_world.h"
#include "lesplan/robot/sphere_model.h"

namespace lesplan {

/// Instruction set of the sphere kernel.
enum class SphereIsa { kAuto, kAvx2, kScalar };

/// Settings of the `spheres` backend.
struct SphereCheckerOptions {
  /// Motion-check spacing in joint space; 0: the world's stated resolution.
  double resolution = 0.0;
  /// kAuto: AVX2 (8 lanes) when the CPU has AVX2 and FMA, else the scalar kernel.
  SphereIsa isa = SphereIsa::kAuto;
  /// Point worlds: the robot's radius.
  double pointRadius = 0.0;
  /// How link volumes that are not spheres are covered by spheres.
  SphereGenerationOptions spheres = {};

  static const ParamSet<SphereCheckerOptions>& paramSet();
};

/// State validity of a robot made of spheres among obstacles, in float32.
///
/// Robot worlds:
/// - the robot is SphereModel::fromRobot(robot, options.spheres): the URDF's sphere primitives
///   as they are, every other link volume covered by generated spheres (conservative);
/// - obstacles: boxes, spheres, cylinders and capsules exactly (inflated by the padding as the
///   `bullet` backend inflates them: boxes and cylinders grow by it in every direction, spheres
///   and capsules in radius); cones and convex meshes as convex polytopes (the cone's
///   circumscribed 32-sided pyramid; the mesh's convex hull) whose faces move out by the padding,
///   tested conservatively near edges and vertices; point clouds through a PointCloudIndex;
/// - self-collision: link pairs outside the allowed-collision matrix (the world's), a pair's
///   bounding spheres tested before its spheres (in a single-state check, not for the leading
///   pairs whose bounding spheres overlapped in every one of the configurations the checks are
///   ordered by: their spheres are tested at once);
/// - a state collides when a robot sphere meets an obstacle or another link's sphere; touching
///   (distance 0) counts as collision, which differs from `bullet` only on a set of measure zero.
/// Point worlds: one sphere of radius pointRadius at the state (z = 0 in 2-D) among the world's
/// boxes and convex polygons (prisms over |z| <= 1, as `bullet` builds them).
///
/// Float32 tolerance: sphere centres are posed in float32 (forward kinematics, sin and cos by
/// polynomial); on the Panda and Baxter they agree with the double-precision kinematics to within
/// 1e-5 m (tested), so answers agree with an exact double computation except for states that
/// are within 1e-5 m of contact.
///
/// Motions: valid exactly when the states a + (i / n)(b - a), i = 1 .. n,
/// n = ceil(|b - a| / resolution), are all free, but most of them are never checked one by one.
/// Each kernel call screens eight stretches of the motion (VAMP's lanes: Thomason, Kingston &
/// Kavraki, ICRA 2024): a stretch's middle configuration with every radius grown by how far its
/// link can move within the stretch (a bound from the joints' travel and the kinematic chain;
/// for a self pair, from the joints below the two links' common ancestor), plus 1e-4 m and 1e-5
/// of the scene's extent for float32 rounding. A stretch that passes holds no colliding state;
/// one that does not is halved, breadth first (coarse to fine), down to single states, checked
/// without growth. The distance bound is Schwarzer, Saha & Latombe's (IEEE T-RO 2005). Counters
/// count the kernel's lanes (stretches and states) as state checks. A check allocates nothing
/// (motions of up to 1,900 states; a longer one grows a buffer once).
/// Thread safety: one checker per thread. The world must outlive the checker.
class SphereCollisionChecker final : public CollisionChecker {
 public:
  /// Throws Error for a resolution <= 0, a robot without spheres, or an unsupported isa.
  SphereCollisionChecker(const RobotWorld& world, const SphereCheckerOptions& options = {});
  /// Throws Error for a resolution <= 0, pointRadius < 0, or a non-convex polygon.
  SphereCollisionChecker(const PointWorld& world, const SphereCheckerOptions& options = {});
  ~SphereCollisionChecker() override;

  /// "avx2" or "scalar".
  [[nodiscard]] std::string isa() const;
  /// Robot spheres, obstacles (point clouds count once) and checked self pairs of links.
  [[nodiscard]] int numSpheres() const;
  [[nodiscard]] int numObstacles() const;
  [[nodiscard]] int numSelfPairs() const;
  /// Checks the invariants of the kernel's data (the robot's bodies, links, sphere blocks and
  /// their padding, bounds, pairs and lead pairs; the world's obstacle blocks, boxes, polytopes
  /// and clouds; the scratch's 32-byte alignment) and throws Error naming the first one broken.
  /// Debug builds check the views each time they are built; tests call this.
  void validateViews();
  /// Test aid: the world-frame centres of link `link`'s spheres at q, as the kernel poses them
  /// (float32). Not counted in counters().
  [[nodiscard]] std::vector<Eigen::Vector3d> posedSpheres(ConstStateRef q, int link);
  /// Test aid: along the motion q(t) = a + t (b - a), t in [0, 1], the bound the motion check
  /// uses on how fast (metres per unit of t) a point of link `link`'s spheres moves; with
  /// `other` >= 0, on how fast the distance between a point of each of the two links changes.
  /// -1 when the link has no spheres or the two links are not a checked self pair.
  [[nodiscard]] double motionSpeedBound(ConstStateRef a, ConstStateRef b, int link, int other = -1);

 protected:
  bool doIsValid(ConstStateRef x) override;
  bool doIsValidMotion(ConstStateRef a, ConstStateRef b) override;
  /// The link meeting an obstacle (named as `bullet` names it; a point cloud by its name) or the
  /// self pair, found by testing each check alone: the same answer as isValid.
  std::optional<ContactPair> doContact(ConstStateRef x) override;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lesplan
