// sphere_kernel_impl.h: the `spheres` kernel, written once for any lane type. Not a normal
// header: sphere_kernel_avx2.cpp and sphere_kernel_scalar.cpp include it inside an anonymous
// namespace of their own, after defining
//   V (float lanes), kW (lane count), splat(float), loadLanes(const float*), vmin, vmax, vabs,
//   vsqrt, anyLane(mask), laneBits(mask) (bit k set when lane k is), gatherLanes(const float*,
//   const int* indices), roundNearest(V),
//   quadrant(V) -> int lanes, storeLanes(float*, V), laneMin(V), laneMax(V) (over the lanes),
// so that each instruction set gets its own copy and no inline function compiled for AVX2 can be
// picked by the linker for the scalar path. It includes only sphere_kernel_geometry.h (poses,
// kinematics and the obstacle tests) and sphere_kernel_one.h (the one-configuration layout), under
// the same rules.
//
// Method (VAMP: Thomason, Kingston & Kavraki, "Motions in Microseconds via Vectorized
// Sampling-Based Planning", ICRA 2024): the lanes hold kW configurations; forward kinematics
// poses every body in every lane at once (joint axes normalised to z, so a joint is a rotation of
// two columns or a translation along the third), sphere centres are posed lazily, link by link,
// and each test is a broadcast obstacle against kW sphere centres. A link's bounding sphere is
// tested before its spheres, against obstacles and against other links.

#include "sphere_kernel_geometry.h"

/// Scratch: body poses, then posed sphere centres (3 V each) and per-link flags.
struct Scratch {
  Pose* poses;
  V* centres;    ///< 3 per sphere
  V* bounds;     ///< 3 per link
  float* ready;  ///< per link: 1 once its spheres are posed
};

inline Scratch scratchOf(const RobotView& robot, float* raw) {
  Scratch s;
  s.poses = reinterpret_cast<Pose*>(raw);
  s.centres = reinterpret_cast<V*>(s.poses + robot.numBodies);
  s.bounds = s.centres + 3 * robot.linkBegin[robot.numLinks];
  s.ready = reinterpret_cast<float*>(s.bounds + 3 * robot.numLinks);
  return s;
}

inline void poseSpheres(const RobotView& robot, Scratch& s, int link) {
  if (s.ready[link] != 0.0f) return;
  const Pose& p = s.poses[robot.linkBody[link]];
  for (int i = robot.linkBegin[link]; i < robot.linkBegin[link + 1]; ++i) {
    transformLanes(p, robot.sphereLanes + 3 * kLanes * i, s.centres + 3 * i);
  }
  s.ready[link] = 1.0f;
}

/// The radii of a batch check: the robot's own (Exact, Kernel::collides), or, per lane, grown
/// as Growth says (Grown, Kernel::screen). linkGrowth(l) and pairGrowth(p) give the growth of a
/// link's radii against the world and of a pair's sums of radii; grown(r, growth) the radius.
struct Exact {
  struct None {};
  None linkGrowth(int) const { return {}; }
  None pairGrowth(int) const { return {}; }
  static V grown(float r, None) { return splat(r); }
};
struct Grown {
  const float* linkSpeed;
  const float* pairSpeed;
  V half, margin;
  V linkGrowth(int l) const { return splat(linkSpeed[l]) * half + margin; }
  V pairGrowth(int p) const { return splat(pairSpeed[p]) * half + margin; }
  static V grown(float r, V growth) { return splat(r) + growth; }
};

/// What a batch check looks for: FirstHit stops at the first hit in any lane (the answer of
/// Kernel::collides); EveryLane finds which lanes hit, and stops once all of them have or one of
/// its stop lanes has (Kernel::screen, Growth::stopLanes). add() records a test's lane bits and
/// says whether to stop; open() is the lanes whose answer is still unknown.
struct FirstHit {
  static constexpr bool kFirst = true;
  unsigned hits = 0;
  static constexpr unsigned open() { return ~0u; }
  bool add(unsigned bits) {
    hits |= bits;
    return bits != 0;
  }
};
struct EveryLane {
  static constexpr bool kFirst = false;
  unsigned hits = 0;
  unsigned stop = 0;
  static constexpr unsigned kAll = (1u << kW) - 1u;
  unsigned open() const { return kAll & ~hits; }
  bool add(unsigned bits) {
    hits |= bits;
    return (hits & kAll) == kAll || (bits & stop) != 0;
  }
};

/// Whether `link` meets the obstacle whose lane-wise test hit(centres, radii) gives lane bits:
/// its bounding sphere first, then (posing them on first use) its spheres, in the lanes whose
/// bounding sphere meets it. Returns whether the check is over (see FirstHit, EveryLane).
template <class G, class A, class Hit>
inline bool linkHits(const RobotView& robot, Scratch& s, int link, const G& g, A& acc, Hit&& hit) {
  const auto growth = g.linkGrowth(link);
  const unsigned near =
      hit(s.bounds + 3 * link, G::grown(robot.bound[4 * link + 3], growth)) & acc.open();
  if (near == 0) return false;
  poseSpheres(robot, s, link);
  for (int i = robot.linkBegin[link]; i < robot.linkBegin[link + 1]; ++i) {
    if (acc.add(hit(s.centres + 3 * i, G::grown(robot.sphere[4 * i + 3], growth)) & near)) {
      return true;
    }
  }
  return false;
}

/// Polytopes and point clouds, one obstacle at a time, against `link`'s spheres (batch layout).
template <class G, class A>
inline bool linkHitsPolytopesAndClouds(const RobotView& robot, const WorldView& w, Scratch& s,
                                       int link, int lanes, const G& g, A& acc) {
  const float* p = w.polytopes;
  for (int i = 0; i < w.numPolytopes; ++i, p += 5 + 4 * static_cast<int>(p[0])) {
    if (linkHits(robot, s, link, g, acc, [p](const V* c, V r) { return polytopeBits(c, r, p); })) {
      return true;
    }
  }
  return w.numClouds > 0 && linkHits(robot, s, link, g, acc, [&w, lanes](const V* c, V r) {
           return cloudsBits(w, c, r, lanes, A::kFirst);
         });
}

/// The box around a link's bounding spheres over the lanes: min and max of the centres, each
/// lane's grown by its radius.
struct LaneBox {
  float lo[3], hi[3];
};

inline LaneBox laneBox(const V* c, V r) {
  LaneBox b;
  for (int d = 0; d < 3; ++d) {
    b.lo[d] = laneMin(c[d] - r);
    b.hi[d] = laneMax(c[d] + r);
  }
  return b;
}

/// Bit k set when the box overlaps slot k of an AABB block (WorldView::aabbBlocks).
inline unsigned overlapBits(const LaneBox& box, const float* block) {
  unsigned bits = (1u << kLanes) - 1u;
  for (int slot = 0; slot < kLanes; slot += kW) {
    const float* p = block + slot;
    const auto hit = (splat(box.hi[0]) >= loadLanes(p)) &
                     (splat(box.hi[1]) >= loadLanes(p + kLanes)) &
                     (splat(box.hi[2]) >= loadLanes(p + 2 * kLanes)) &
                     (splat(box.lo[0]) <= loadLanes(p + 3 * kLanes)) &
                     (splat(box.lo[1]) <= loadLanes(p + 4 * kLanes)) &
                     (splat(box.lo[2]) <= loadLanes(p + 5 * kLanes));
    bits &= ~(((1u << kW) - 1u) << slot) | (laneBits(hit) << slot);
  }
  return bits;
}

/// Whether `link` meets obstacle o of the world (numbered as WorldView::aabbs), its record
/// broadcast to the lanes (the lanes hold configurations); the check's answer as linkHits.
template <class G, class A>
inline bool linkHitsObstacle(const RobotView& robot, const WorldView& w, Scratch& s, int link,
                             int o, const G& g, A& acc) {
  auto test = [&](auto hit) {
    return linkHits(robot, s, link, g, acc, [hit](const V* c, V r) { return laneBits(hit(c, r)); });
  };
  if (o < w.numAxisBoxes) {
    const Bcast b{w.axisBoxes + 6 * o};
    return test([b](const V* c, V r) { return axisBoxHit(c, r, b); });
  }
  o -= w.numAxisBoxes;
  if (o < w.numBoxes) {
    const Bcast b{w.boxes + 15 * o};
    return test([b](const V* c, V r) { return boxHit(c, r, b); });
  }
  o -= w.numBoxes;
  if (o < w.numSpheres) {
    const Bcast b{w.spheres + 4 * o};
    return test([b](const V* c, V r) { return sphereHit(c, r, b); });
  }
  o -= w.numSpheres;
  if (o < w.numCapsules) {
    const Bcast b{w.capsules + 8 * o};
    return test([b](const V* c, V r) { return capsuleHit(c, r, b); });
  }
  o -= w.numCapsules;
  const Bcast b{w.cylinders + 8 * o};
  return test([b](const V* c, V r) { return cylinderHit(c, r, b); });
}

/// Whether `link` meets an obstacle of the world (touching counts, so a point, radius 0, on a
/// box's boundary collides). The primitive obstacles whose boxes the lanes' link box misses are
/// skipped, kLanes boxes per test. `lanes` bounds the lanes the point-cloud queries look at.
template <class G, class A>
inline bool linkHitsWorld(const RobotView& robot, const WorldView& w, Scratch& s, int link,
                          int lanes, const G& g, A& acc) {
  const LaneBox box =
      laneBox(s.bounds + 3 * link, G::grown(robot.bound[4 * link + 3], g.linkGrowth(link)));
  for (int b = 0; b < w.numAabbBlocks; ++b) {
    for (unsigned bits = overlapBits(box, w.aabbBlocks + 6 * kLanes * b); bits != 0;
         bits &= bits - 1) {
      if (linkHitsObstacle(robot, w, s, link, kLanes * b + __builtin_ctz(bits), g, acc)) {
        return true;
      }
    }
  }
  return (w.numPolytopes > 0 || w.numClouds > 0) &&
         linkHitsPolytopesAndClouds(robot, w, s, link, lanes, g, acc);
}

/// Lane bits of the lanes whose balls at a and b, with radii summing to r, overlap.
inline unsigned ballsBits(const V* a, const V* b, V r) {
  const V dx = a[0] - b[0], dy = a[1] - b[1], dz = a[2] - b[2];
  return laneBits(dx * dx + dy * dy + dz * dz <= r * r);
}

/// Whether links a and b of checked pair p touch: their bounding spheres, then each sphere of a
/// against b's bounding sphere and spheres; the check's answer as linkHits.
template <class G, class A>
inline bool linksHit(const RobotView& robot, Scratch& s, int p, const G& g, A& acc) {
  const int a = robot.pairs[2 * p], b = robot.pairs[2 * p + 1];
  const float rb = robot.bound[4 * b + 3];
  const auto growth = g.pairGrowth(p);
  const unsigned near =
      ballsBits(s.bounds + 3 * a, s.bounds + 3 * b, G::grown(robot.bound[4 * a + 3] + rb, growth)) &
      acc.open();
  if (near == 0) return false;
  poseSpheres(robot, s, a);
  poseSpheres(robot, s, b);
  for (int i = robot.linkBegin[a]; i < robot.linkBegin[a + 1]; ++i) {
    // A sphere of a that misses b's bounding sphere misses all of b's spheres.
    const float ri = robot.sphere[4 * i + 3];
    const unsigned ni =
        ballsBits(s.centres + 3 * i, s.bounds + 3 * b, G::grown(ri + rb, growth)) & near;
    if (ni == 0) continue;
    for (int k = robot.linkBegin[b]; k < robot.linkBegin[b + 1]; ++k) {
      const V r = G::grown(ri + robot.sphere[4 * k + 3], growth);
      if (acc.add(ballsBits(s.centres + 3 * i, s.centres + 3 * k, r) & ni)) return true;
    }
  }
  return false;
}

/// The world tests worldHit(link) of every moving link and the self tests selfHit() of the
/// checked pairs, in the order the robot states; true at the first hit. Both layouts run their
/// checks through it: they differ in their kinematics and in those tests.
template <class WorldHit, class SelfHit>
inline bool checksInOrder(const RobotView& robot, WorldHit worldHit, SelfHit selfHit) {
  auto againstWorld = [&] {
    for (int e = 0; e < robot.numEnvLinks; ++e) {
      if (worldHit(robot.envLinks[e])) return true;
    }
    return false;
  };
  return robot.pairsFirst ? selfHit() || againstWorld() : againstWorld() || selfHit();
}

/// The checks on kW lanes, one configuration per lane: forward kinematics and link bounds, then
/// the world and self tests with the radii of g, recorded in acc.
template <class G, class A>
inline void checkLanes(const RobotView& robot, const WorldView& world, const float* q, int lanes,
                       float* raw, const G& g, A& acc) {
  Scratch s = scratchOf(robot, raw);
  forwardKinematics(robot, q, s.poses);
  for (int l = 0; l < robot.numLinks; ++l) {
    transformLanes(s.poses[robot.linkBody[l]], robot.boundLanes + 3 * kLanes * l, s.bounds + 3 * l);
    s.ready[l] = 0.0f;
  }
  checksInOrder(
      robot, [&](int link) { return linkHitsWorld(robot, world, s, link, lanes, g, acc); },
      [&] {
        for (int p = 0; p < robot.numPairs; ++p) {
          if (linksHit(robot, s, p, g, acc)) return true;
        }
        return false;
      });
}

/// Kernel::collides on kW lanes.
inline bool collidesLanes(const RobotView& robot, const WorldView& world, const float* q, int lanes,
                          float* raw) {
  FirstHit acc;
  checkLanes(robot, world, q, lanes, raw, Exact{}, acc);
  return acc.hits != 0;
}

/// Kernel::screen on kW lanes: the lane bits of the configurations that may collide.
inline unsigned screenLanes(const RobotView& robot, const WorldView& world, const float* q,
                            const Growth& growth, float* raw) {
  EveryLane acc;
  acc.stop = growth.stopLanes;
  const Grown g{growth.linkSpeed, growth.pairSpeed, loadLanes(growth.half),
                loadLanes(growth.margin)};
  checkLanes(robot, world, q, kW, raw, g, acc);
  return acc.hits;
}

#include "sphere_kernel_one.h"

inline void bodyPosesLane(const RobotView& robot, const float* q, int lane, float* raw,
                          float* out) {
  Scratch s = scratchOf(robot, raw);
  forwardKinematics(robot, q, s.poses);
  float buffer[kW];
  for (int b = 0; b < robot.numBodies; ++b) {
    for (int i = 0; i < 12; ++i) {
      storeLanes(buffer, i < 9 ? s.poses[b].r[i] : s.poses[b].t[i - 9]);
      out[12 * b + i] = buffer[lane % kW];
    }
  }
}
