#pragma once
/// @file sphere_model.h
/// A robot as spheres per link: the model the `spheres` collision backend poses and checks.
/// Either the URDF's own collision spheres (a "spherized" URDF, as VAMP, cuRobo and MoveIt's
/// tools write them) or spheres generated to cover the link's other collision primitives.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <string>
#include <vector>

#include "lesplan/core/params.h"
#include "lesplan/robot/robot_model.h"

namespace lesplan {

/// A ball: centre and radius (> 0), in the frame of its owner (link or world).
struct Sphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius = 0.0;
};

/// The cap of SphereGenerationOptions::budget (its declared range): a robot needs tens of
/// spheres per primitive; at 1000 and a fine tolerance, spherize runs seconds per primitive.
inline constexpr int kMaxSphereBudget = 1000;
/// The cap of VolumeEstimateOptions::samples: 10^7 points per link take about 10 s on the Panda
/// (the standard error falls as 1 / sqrt(samples); the default gives 0.1 % of the box).
inline constexpr std::int64_t kMaxVolumeSamples = 10000000;

/// How spheres are generated for a collision primitive that is not a sphere.
struct SphereGenerationOptions {
  /// At most this many spheres per primitive (1 to kMaxSphereBudget).
  int budget = 16;
  /// Splitting stops once no sphere reaches more than this far outside its primitive (metres).
  double tolerance = 0.01;

  static const ParamSet<SphereGenerationOptions>& paramSet();
};

/// Spheres whose union contains every point of the primitive's surface (conservative), in the
/// frame the primitive's `origin` maps to (the link frame for link volumes, the world frame for
/// obstacles). A sphere primitive gives itself. Throws Error for a degenerate primitive.
///
/// Method, per type (every guarantee holds by construction, for all points, not on samples):
/// - sphere: itself.
/// - box: an nx x ny x nz grid of equal cells, each covered by its circumscribed ball (the union
///   covers the solid). Among all grids with nx ny nz <= budget, the one with the fewest cells
///   whose protrusion is within tolerance, else the one with the least protrusion.
/// - capsule: the better (fewer spheres within tolerance, else less protrusion) of (a) balls of
///   radius r at both segment ends plus k slices of the segment of length s = L / k, each covered
///   by the ball of radius sqrt(r^2 + (s/2)^2) at its centre: a surface point is within r of an
///   end (in an end ball) or on the lateral surface of a slice (within sqrt(r^2 + (s/2)^2) of the
///   slice centre); and (b) n sub-capsules of segment length L / n, each in the ball of radius
///   r + L / (2n) at its segment's midpoint.
/// - cylinder: k slices of length s = L / k along the axis, each in the ball of radius
///   sqrt(r^2 + (s/2)^2) on the axis at its centre (covers the solid). When no slice count is
///   within tolerance (always for flat discs, r >> L, whose single slice ball reaches about r
///   beyond the faces), the surface-patch method below is also run on the inscribed N-gon prism
///   and kept when it is within tolerance or halves the protrusion (the same for boxes, against
///   the grid: flat boxes).
/// - cone, convex mesh (and flat cylinders and boxes): surface patches. The convex hull of the
///   vertices (the mesh's; for a cone the inscribed pyramid over an N-gon base, for a cylinder
///   the inscribed N-gon prism, N >= 8 such that the sagitta below is at most tolerance / 10;
///   inscribed, not circumscribed: a circumscribed pyramid's surface does not pass through the
///   cone's) is computed (a flat mesh is first thickened by 1e-6 of its size, which delta
///   accounts for); its triangles, bisected at their longest edges until they are small against
///   the patches (half the side of a square of area / budget), form one patch; the patch with the
///   largest protrusion is split in two at the median of its triangles' centroids along the
///   longest extent of its vertices (a single triangle is bisected at its longest edge). Each
///   patch is covered by a ball containing all its triangles' vertices (a ball containing a
///   triangle's vertices contains the triangle), grown by the margin delta, its centre moved
///   inwards along the patch's mean inward normal to the point (golden-section search) that
///   minimises the protrusion. delta bounds how far the primitive's surface lies from the
///   polytope's: 0 for a mesh (plus a rounding slack), r (1 - cos(pi / N)) for the inscribed
///   polygons of cones and cylinders (every point of an arc is within the sagitta of its chord).
/// Splitting stops once `budget` spheres are reached or every sphere's protrusion is at most
/// `tolerance`. Protrusion is bounded by the radius minus the depth of the centre in the
/// primitive (its distance to the primitive's boundary, here to the boundary of a convex body
/// inside the primitive: a cell's outer faces, the capsule's segment, the polytope's faces):
/// every point of the ball is at most that far from the primitive. A centre outside the body
/// is bounded by radius + distance to the nearest vertex.
[[nodiscard]] std::vector<Sphere> coverPrimitive(const CollisionPrimitive& primitive,
                                                 const SphereGenerationOptions& options);

/// A collision primitive's solid (closed) for point-membership tests. A convex mesh's solid is
/// the convex hull of its vertices, computed once (its half-spaces grown by the hull's rounding
/// slack; a flat mesh's solid is empty). Primitive sizes are not checked.
class PrimitiveSolid final {
 public:
  explicit PrimitiveSolid(const CollisionPrimitive& primitive);
  /// Whether p, in the frame the primitive's origin maps to, lies in the solid.
  [[nodiscard]] bool contains(const Eigen::Vector3d& p) const;

 private:
  CollisionPrimitive::Type type_;
  Eigen::Vector3d size_;
  Eigen::Isometry3d inverseOrigin_;
  /// Convex mesh: the hull's half-spaces n . x <= d + slack_, in the primitive frame.
  std::vector<Eigen::Vector3d> normals_;
  std::vector<double> offsets_;
  double slack_ = 0.0;
};

/// The spheres of a robot's links, in link frames, indexed like RobotModel::links().
/// Immutable after construction.
class SphereModel final {
 public:
  /// Sphere primitives are kept as they are; every other primitive is covered by coverPrimitive,
  /// except a capsule's body: a cylinder with a sphere primitive of the link of radius >= its
  /// own centred at the centre of each end disc (how URDF, which has no capsule, writes one).
  /// Its end discs lie in those spheres, so only its lateral surface is covered, by the axis
  /// slices of a capsule (protrusion measured against the capsule). Throws Error naming the link
  /// for a degenerate primitive, or for bad options.
  static SphereModel fromRobot(const RobotModel& robot,
                               const SphereGenerationOptions& options = {});

  /// spheres(i): the spheres of link i (empty for a link without collision volumes).
  [[nodiscard]] const std::vector<Sphere>& spheres(int link) const;
  /// The smallest-found sphere containing all of link i's spheres (radius 0 when it has none).
  [[nodiscard]] const Sphere& bound(int link) const;
  [[nodiscard]] int numLinks() const { return static_cast<int>(spheres_.size()); }
  [[nodiscard]] int numSpheres() const;
  /// Whether every collision primitive of the robot was a sphere (nothing generated).
  [[nodiscard]] bool exact() const { return exact_; }

 private:
  std::vector<std::vector<Sphere>> spheres_;
  std::vector<Sphere> bounds_;
  bool exact_ = true;
};

/// The volumes of one link, in cubic metres.
struct LinkVolumes {
  std::string link;
  int primitives = 0;
  int spheres = 0;
  /// The union of the link's collision primitives.
  double originalVolume = 0.0;
  /// The union of its spheres.
  double sphereVolume = 0.0;
  /// Inside some sphere and outside every primitive.
  double addedVolume = 0.0;
};

struct VolumeEstimateOptions {
  /// Monte Carlo points per link (1 to kMaxVolumeSamples).
  std::int64_t samples = 200000;
  std::uint64_t seed = 1;
};

/// Per link of `robot` (indexed like its links()), the volumes estimated by Monte Carlo: points
/// uniform in the axis-aligned box of the link's spheres (which contains the primitives when the
/// spheres cover their surfaces, as fromRobot's do), drawn from lesplan::Rng seeded with
/// options.seed + link index, each tested against every PrimitiveSolid and sphere. Each volume
/// has a standard error of at most box volume * 0.5 / sqrt(samples). A link whose spheres are
/// all its own sphere primitives gets added volume 0 (up to points on a sphere's boundary).
/// Throws Error when `model` has another number of links than `robot`, or for samples < 1.
[[nodiscard]] std::vector<LinkVolumes> estimateVolumes(const RobotModel& robot,
                                                       const SphereModel& model,
                                                       const VolumeEstimateOptions& options = {});

/// The URDF text `urdfXml` (of the robot `robot` was loaded from) with each link's <collision>
/// elements replaced, where the first of them was (at the end of the link when it had none), by
/// one <collision> per sphere of `model`: <origin xyz="x y z"/> and <geometry><sphere
/// radius="r"/></geometry>. Everything else (visuals, joints, comments) is kept. Numbers are
/// written as the shortest text that reads back to the same double (std::to_chars), so
/// RobotModel::loadUrdfString on the result gives exactly the model's spheres (no rounding can
/// shrink a sphere). A non-empty `comment` is written as an XML comment at the top (after the
/// XML declaration). Throws Error for malformed XML, a <link> that `robot` does not have, a model
/// with another number of links, or a comment containing "--".
[[nodiscard]] std::string spherizedUrdf(const std::string& urdfXml, const RobotModel& robot,
                                        const SphereModel& model, const std::string& comment = {});

}  // namespace lesplan
