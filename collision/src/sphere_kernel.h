#pragma once
/// @file sphere_kernel.h
/// The data and entry points of the `spheres` backend's kernel (private to lesplan::collision).
/// Plain arrays only: the kernel is compiled twice, with and without AVX2, and must not share
/// inline code with the rest of the program (see sphere_kernel_impl.h).

#include <cstdint>

namespace lesplan::spheres {

/// Lanes of a batch: configurations checked together (AVX2: 8 floats).
inline constexpr int kLanes = 8;

/// The robot as rigid bodies with spheres, all in float32.
/// - Body 0 is the root frame (its pose is bodyOrigin[0..11]); body b > 0 is moved by one active
///   joint, a rotation about or a translation along the body frame's z axis (joint axes are
///   normalised to z when the data is built), after the fixed transform bodyOrigin[12b..12b+11]
///   from its parent body's frame. Transforms: row-major rotation r00 r01 r02 r10 ... r22, then
///   translation x y z.
/// - Spheres are grouped by link; link l owns spheres [linkBegin[l], linkBegin[l + 1]), given in
///   the frame of body linkBody[l], and a bounding sphere containing all of them.
/// - envLinks: the links checked against the world (those that move); pairs: the link pairs
///   checked against each other (outside the allowed-collision matrix, at least one moving).
struct RobotView {
  int numBodies = 0;
  const int* bodyParent = nullptr;
  const int* bodyVariable = nullptr;
  /// bodyVariable again, padded with 0 to a multiple of kLanes bodies, and the number of joint
  /// variables: what the one-configuration kernel reads its joint values by.
  const int* bodyVariableLanes = nullptr;
  int numVariables = 0;
  const int* bodyPrismatic = nullptr;
  const float* bodyOrigin = nullptr;
  /// 3 per body: when the origin's rotation is a signed permutation, perm[j] is the row of
  /// column j's nonzero entry (the entry is +-1); -1 otherwise.
  const int* bodyPerm = nullptr;
  int numLinks = 0;
  const int* linkBody = nullptr;
  const int* linkBegin = nullptr;  ///< numLinks + 1 entries
  const float* bound = nullptr;    ///< 4 per link: x y z r
  const float* sphere = nullptr;   ///< 4 per sphere: x y z r
  /// The centres of bound and sphere again, x, y and z each repeated in kLanes floats (3 *
  /// kLanes per sphere), so that posing them reads lanes instead of broadcasting.
  const float* boundLanes = nullptr;
  const float* sphereLanes = nullptr;
  /// The spheres again in blocks of kLanes per link, parameter-major (x of the kLanes slots,
  /// then y, z, r: 4 * kLanes floats a block); link l owns blocks [linkBlock[l],
  /// linkBlock[l + 1]), its spheres in order from slot 0, the slots after them far away
  /// (centre 1e18 along x, radius 0).
  const int* linkBlock = nullptr;  ///< numLinks + 1 entries
  const float* sphereBlocks = nullptr;
  int numEnvLinks = 0;
  const int* envLinks = nullptr;
  int numPairs = 0;
  const int* pairs = nullptr;  ///< 2 per pair
  /// The pairs from numLeadPairs on again in blocks of kLanes, for their bounding-sphere tests:
  /// per block, 4 a of each slot's pair (a, b), then 4 b (2 * kLanes ints), and ra + rb (kLanes
  /// floats); slots past numPairs hold link 0 twice and are never read.
  const int* pairBoundIndex = nullptr;
  const float* pairReach = nullptr;
  /// Whether self pairs are checked before the world (the order only changes how soon a
  /// collision is found, never the answer).
  bool pairsFirst = false;
  /// With pairsFirst: the first pairs, whose bounding spheres met in every ordering sample, so
  /// that their test decides nothing. The one-configuration kernel tests their spheres straight
  /// after the kinematics, before it poses the other links' bounds, and leaves them out of
  /// pairBoundIndex (whose blocks start at pair numLeadPairs).
  int numLeadPairs = 0;
};

/// A query of a point-cloud structure: is some ball of the cloud within r of (x, y, z)?
using CloudQuery = bool (*)(const void* cloud, float x, float y, float z, float r);

/// The primitive obstacles again, in blocks of kLanes obstacle slots stored parameter-major
/// (parameter i of slot k of block b at [(b * size + i) * kLanes + k]), for tests of one
/// configuration against kLanes obstacles at once. Unused slots hold obstacles far away.
struct WorldBlocks {
  int numAxisBoxes = 0;  ///< blocks
  const float* axisBoxes = nullptr;
  int numBoxes = 0;
  const float* boxes = nullptr;
  int numSpheres = 0;
  const float* spheres = nullptr;
  int numCapsules = 0;
  const float* capsules = nullptr;
  int numCylinders = 0;
  const float* cylinders = nullptr;
};

/// The obstacles, already inflated by the world's padding, as parameter records (one per
/// obstacle, broadcast to every lane):
/// - sphere: x y z r (4);
/// - capsule: p0 (3), d = p1 - p0 (3), 1 / |d|^2 (0 when d = 0), r (8);
/// - axis-aligned box: centre (3), half extents (3) (6);
/// - box: centre (3), rotation rows of the world-to-box transform (9), half extents (3) (15);
/// - cylinder: centre (3), unit axis (3), radius, half length (8);
/// - polytope (a convex hull as the intersection of half-spaces n.x <= d, each plane already
///   moved out by the padding): plane count m, bounding sphere x y z r, then m planes nx ny nz d
///   (5 + 4m). Its test, max_i(n_i.c - d_i) < r, is exact for a sphere whose nearest feature is
///   a face and conservative (reports contact a little early) near edges and vertices;
/// - clouds: opaque structures queried by cloudQuery, with their bounding boxes (6 each: min,
///   max, already inflated by the largest point radius).
struct WorldView {
  int numSpheres = 0;
  const float* spheres = nullptr;
  int numCapsules = 0;
  const float* capsules = nullptr;
  int numAxisBoxes = 0;
  const float* axisBoxes = nullptr;
  int numBoxes = 0;
  const float* boxes = nullptr;
  int numCylinders = 0;
  const float* cylinders = nullptr;
  int numPolytopes = 0;
  const float* polytopes = nullptr;  ///< records back to back
  int numClouds = 0;
  const void* const* clouds = nullptr;
  const float* cloudBounds = nullptr;
  CloudQuery cloudQuery = nullptr;
  /// Axis-aligned bounding boxes (min xyz, max xyz) of the records above, one per obstacle, in
  /// the order axis boxes, boxes, spheres, capsules, cylinders: a batch skips an obstacle its
  /// lanes' link bounds cannot reach.
  const float* aabbs = nullptr;
  /// The same boxes in blocks of kLanes obstacles, parameter-major (min x of the kLanes slots,
  /// then min y, ..., max z: 6 * kLanes floats a block); empty slots never overlap anything.
  int numAabbBlocks = 0;
  const float* aabbBlocks = nullptr;
  WorldBlocks blocks;
};

/// The growths of a screening call (Kernel::screen): in lane k, every radius of link l grows by
/// linkSpeed[l] half[k] + margin[k] in its tests against the world, and every sum of the radii
/// of checked pair p (RobotView::pairs) by pairSpeed[p] half[k] + margin[k]. stopLanes: lane
/// bits whose hit ends the call (the caller stops at it): once one of them is found to collide,
/// the call may return with the other lanes' bits incomplete.
struct Growth {
  const float* linkSpeed;  ///< per link
  const float* pairSpeed;  ///< per pair
  const float* half;       ///< kLanes
  const float* margin;     ///< kLanes
  unsigned stopLanes = 0;
};

/// One compiled kernel (an instruction set).
struct Kernel {
  const char* isa;
  /// Whether any of the first `lanes` configurations of the batch collides. q[v * kLanes + k] is
  /// joint variable v of configuration k; lanes >= 1, and lanes beyond `lanes` must hold copies
  /// of valid data (they may be computed, never reported alone). scratch: scratchFloats(robot)
  /// floats, 32-byte aligned.
  bool (*collides)(const RobotView& robot, const WorldView& world, const float* q, int lanes,
                   float* scratch);
  /// Lane bits (bit k: configuration k) of the configurations, all kLanes of them, that may
  /// collide with the radii grown as `growth` says. With zero growth a lane's answer is
  /// collides()'s for that configuration alone; a lane whose growths bound how far the robot
  /// moves over a stretch of a motion says whether the stretch may collide (SphereMotionRates).
  /// When a lane of growth.stopLanes collides, the bits hold it and may miss other lanes.
  unsigned (*screen)(const RobotView& robot, const WorldView& world, const float* q,
                     const Growth& growth, float* scratch);
  /// Whether the single configuration x (numVariables doubles, each rounded to float) collides:
  /// the same answer as collides(..., lanes = 1) up to float rounding, with spheres rather than
  /// configurations in the lanes (sphere_kernel_one.h).
  bool (*collidesOne)(const RobotView& robot, const WorldView& world, const double* x,
                      float* scratch);
  /// The bodies' poses of configuration `lane` (12 floats per body, as bodyOrigin), for tests.
  void (*bodyPoses)(const RobotView& robot, const float* q, int lane, float* scratch, float* poses);
};

/// Floats of scratch a kernel needs for `robot`.
[[nodiscard]] std::int64_t scratchFloats(const RobotView& robot);

[[nodiscard]] const Kernel& scalarKernel();
/// Only on a CPU with AVX2 and FMA (see hasAvx2Fma).
[[nodiscard]] const Kernel& avx2Kernel();
[[nodiscard]] bool hasAvx2Fma();

}  // namespace lesplan::spheres
