// sphere_kernel_one.h: the `spheres` kernel for one configuration, included by
// sphere_kernel_impl.h (and so compiled once per instruction set, inside its anonymous
// namespace; see there). It includes nothing.
//
// Layout: the lanes hold spheres, not configurations. Forward kinematics poses each body once,
// with its rotation's columns and its translation in four-float vectors (SSE on x86-64, also in
// the scalar build), and the sines and cosines of every joint in one lane-wise call. A link's
// spheres sit in blocks of kLanes (RobotView::sphereBlocks), so posing a block is nine
// multiply-adds per kW spheres; each obstacle is then broadcast against kW spheres. A link's
// bounding sphere goes against kLanes obstacles at once (WorldView::blocks) first, and only the
// obstacles it meets are tested against its spheres. The self pairs' bounding spheres go kW
// pairs to a test; for a pair whose bounding spheres meet, each sphere of the smaller link that
// meets the other's bounding sphere goes against the other's spheres, kW at a time.

/// Four floats: one column of a pose.
using F4 = float __attribute__((vector_size(16), aligned(16)));

/// A body's pose for one configuration: the rotation's columns, then the translation (the
/// fourth float of each is 0).
struct Pose1 {
  F4 col[4];
};

/// Scratch of the one-configuration layout (see oneScratchFloats).
struct Scratch1 {
  float* centres;  ///< per block of kLanes spheres: x[kLanes], y[kLanes], z[kLanes]
  Pose1* poses;    ///< per body
  float* bounds;   ///< per link: posed bounding-sphere centre x y z, then a spare float
  float* sines;    ///< per body (padded to kLanes): sin, then (at +paddedBodies) cos
  float* ready;    ///< per link: 1 once its spheres are posed
};

inline int paddedBodies(const RobotView& robot) {
  return (robot.numBodies + kLanes - 1) / kLanes * kLanes;
}

inline Scratch1 scratchOfOne(const RobotView& robot, float* raw) {
  Scratch1 s;
  s.centres = raw;
  s.poses = reinterpret_cast<Pose1*>(raw + 3 * kLanes * robot.linkBlock[robot.numLinks]);
  s.bounds = reinterpret_cast<float*>(s.poses + robot.numBodies);
  s.sines = s.bounds + 4 * robot.numLinks;
  s.ready = s.sines + 2 * paddedBodies(robot);
  return s;
}

/// sin and cos of every body's joint variable, kW bodies per call (bodies without a revolute
/// joint get those of another variable, unused). The joint values go from x to the lanes without
/// passing through memory (variableLanes), so no store has to be forwarded to a wider load.
inline void jointSinCos(const RobotView& robot, const double* x, Scratch1& s) {
  const int n = paddedBodies(robot);
  for (int b = 0; b < n; b += kW) {
    V sn, cs;
    sinCos(variableLanes(x, robot.numVariables, robot.bodyVariableLanes + b), sn, cs);
    storeLanes(s.sines + b, sn);
    storeLanes(s.sines + n + b, cs);
  }
}

/// The rotation of a revolute body whose origin's rotation O is a signed permutation
/// (RobotView::bodyPerm): column j of R_p O is sign_j times column perm[j] of R_p, and the signs
/// of columns 0 and 1 fold into the joint's cosine and sine, so that a body costs the chain one
/// multiply and one multiply-add instead of the full product and the turn. The entries of O are
/// exactly 0 or +-1, so the columns are those of the full product.
inline void revolutePermuted(const Pose1& p, const float* o, const int* perm, float sn, float cs,
                             Pose1& t) {
  const float s0 = o[3 * perm[0]], s1 = o[3 * perm[1] + 1], s2 = o[3 * perm[2] + 2];
  const F4 c0 = p.col[perm[0]], c1 = p.col[perm[1]];
  t.col[0] = c0 * (s0 * cs) + c1 * (s1 * sn);
  t.col[1] = c1 * (s1 * cs) - c0 * (s0 * sn);
  t.col[2] = p.col[perm[2]] * s2;
}

/// Poses of every body for the configuration x (the same frames as
/// forwardKinematics, composed in another order, so equal up to float rounding): a body's
/// columns are its parent's rotation times its origin's columns.
inline void forwardKinematicsOne(const RobotView& robot, const double* x, Scratch1& s) {
  jointSinCos(robot, x, s);
  const int n = paddedBodies(robot);
  const float* o = robot.bodyOrigin;
  Pose1& root = s.poses[0];
  for (int j = 0; j < 3; ++j) root.col[j] = F4{o[j], o[3 + j], o[6 + j], 0.0f};
  root.col[3] = F4{o[9], o[10], o[11], 0.0f};
  for (int b = 1; b < robot.numBodies; ++b) {
    const Pose1& p = s.poses[robot.bodyParent[b]];
    o = robot.bodyOrigin + 12 * b;
    Pose1& t = s.poses[b];
    t.col[3] = p.col[0] * o[9] + p.col[1] * o[10] + p.col[2] * o[11] + p.col[3];
    const int* perm = robot.bodyPerm + 3 * b;
    if (perm[0] >= 0 && !robot.bodyPrismatic[b]) {
      revolutePermuted(p, o, perm, s.sines[b], s.sines[n + b], t);
      continue;
    }
    for (int j = 0; j < 3; ++j) {
      t.col[j] = p.col[0] * o[j] + p.col[1] * o[3 + j] + p.col[2] * o[6 + j];
    }
    if (robot.bodyPrismatic[b]) {  // t <- t + v * (column 2 of R)
      t.col[3] = t.col[3] + t.col[2] * static_cast<float>(x[robot.bodyVariable[b]]);
      continue;
    }
    const float sn = s.sines[b], cs = s.sines[n + b];
    const F4 c0 = t.col[0], c1 = t.col[1];  // R <- R Rz
    t.col[0] = c0 * cs + c1 * sn;
    t.col[1] = c1 * cs - c0 * sn;
  }
}

/// The point `local` (x y z) of a body, posed: out (x y z, then 0) = R local + t.
inline void posePointOne(const Pose1& p, const float* local, float* out) {
  const F4 x = p.col[0] * local[0] + p.col[1] * local[1] + p.col[2] * local[2] + p.col[3];
  __builtin_memcpy(out, &x, sizeof x);
}

/// Poses `link`'s sphere blocks, on first use.
inline void poseSpheresOne(const RobotView& robot, Scratch1& s, int link) {
  if (s.ready[link] != 0.0f) return;
  const float* m = reinterpret_cast<const float*>(&s.poses[robot.linkBody[link]]);
  for (int blk = robot.linkBlock[link]; blk < robot.linkBlock[link + 1]; ++blk) {
    const float* local = robot.sphereBlocks + 4 * kLanes * blk;
    float* out = s.centres + 3 * kLanes * blk;
    for (int slot = 0; slot < kLanes; slot += kW) {
      const V x = loadLanes(local + slot), y = loadLanes(local + kLanes + slot),
              z = loadLanes(local + 2 * kLanes + slot);
      for (int i = 0; i < 3; ++i) {  // R_ij is m[4 j + i], t_i is m[12 + i]
        storeLanes(out + i * kLanes + slot,
                   splat(m[i]) * x + splat(m[4 + i]) * y + splat(m[8 + i]) * z + splat(m[12 + i]));
      }
    }
  }
  s.ready[link] = 1.0f;
}

/// Whether a test's answer holds in some lane (tests answer with a lane mask, or with a bool
/// already reduced over the lanes).
template <class M>
inline bool inSomeLane(M m) {
  if constexpr (__is_same(M, bool)) {
    return m;
  } else {
    return anyLane(m);
  }
}

/// Whether some sphere of `link` meets the obstacle whose lane-wise test is hit(centres, radii).
template <class Hit>
inline bool spheresHitOne(const RobotView& robot, Scratch1& s, int link, Hit&& hit) {
  poseSpheresOne(robot, s, link);
  for (int blk = robot.linkBlock[link]; blk < robot.linkBlock[link + 1]; ++blk) {
    const float* c = s.centres + 3 * kLanes * blk;
    const float* r = robot.sphereBlocks + 4 * kLanes * blk + 3 * kLanes;
    for (int slot = 0; slot < kLanes; slot += kW) {
      const V centre[3] = {loadLanes(c + slot), loadLanes(c + kLanes + slot),
                           loadLanes(c + 2 * kLanes + slot)};
      if (inSomeLane(hit(centre, loadLanes(r + slot)))) return true;
    }
  }
  return false;
}

/// Whether `link` meets one of `blocks` blocks of kLanes obstacles (records of `size` floats at
/// `records`, the same parameter-major at `slots`): its bounding sphere against kW slots per
/// test, then its spheres against each obstacle the bounding sphere meets.
template <class Test>
inline bool linkHitsBlocksOne(const RobotView& robot, Scratch1& s, int link, const float* slots,
                              const float* records, int blocks, int size, Test test) {
  const float* b = s.bounds + 4 * link;
  const V bound[3] = {splat(b[0]), splat(b[1]), splat(b[2])};
  const V radius = splat(robot.bound[4 * link + 3]);
  for (int blk = 0; blk < blocks; ++blk, slots += size * kLanes) {
    unsigned bits = 0;
    for (int slot = 0; slot < kLanes; slot += kW) {
      bits |= laneBits(test(bound, radius, Slots{slots + slot})) << slot;
    }
    for (; bits != 0; bits &= bits - 1) {
      const Bcast o{records + size * (kLanes * blk + __builtin_ctz(bits))};
      if (spheresHitOne(robot, s, link, [o, test](const V* c, V r) { return test(c, r, o); })) {
        return true;
      }
    }
  }
  return false;
}

/// Whether `link` of the configuration meets an obstacle of the world (touching counts).
inline bool linkHitsWorldOne(const RobotView& robot, const WorldView& w, Scratch1& s, int link) {
  auto axisBox = [](const V* c, V r, auto o) { return axisBoxHit(c, r, o); };
  auto box = [](const V* c, V r, auto o) { return boxHit(c, r, o); };
  auto sphere = [](const V* c, V r, auto o) { return sphereHit(c, r, o); };
  auto capsule = [](const V* c, V r, auto o) { return capsuleHit(c, r, o); };
  auto cylinder = [](const V* c, V r, auto o) { return cylinderHit(c, r, o); };
  const WorldBlocks& b = w.blocks;
  if (linkHitsBlocksOne(robot, s, link, b.axisBoxes, w.axisBoxes, b.numAxisBoxes, 6, axisBox) ||
      linkHitsBlocksOne(robot, s, link, b.boxes, w.boxes, b.numBoxes, 15, box) ||
      linkHitsBlocksOne(robot, s, link, b.spheres, w.spheres, b.numSpheres, 4, sphere) ||
      linkHitsBlocksOne(robot, s, link, b.capsules, w.capsules, b.numCapsules, 8, capsule) ||
      linkHitsBlocksOne(robot, s, link, b.cylinders, w.cylinders, b.numCylinders, 8, cylinder)) {
    return true;
  }
  if (w.numPolytopes == 0 && w.numClouds == 0) return false;
  const float* p = w.polytopes;
  for (int i = 0; i < w.numPolytopes; ++i, p += 5 + 4 * static_cast<int>(p[0])) {
    if (spheresHitOne(robot, s, link,
                      [p](const V* c, V r) { return polytopeBits(c, r, p) != 0u; })) {
      return true;
    }
  }
  return w.numClouds > 0 &&
         spheresHitOne(robot, s, link, [&w](const V* c, V r) { return cloudsHit(w, c, r, kW); });
}

/// Whether a sphere of b meets a sphere of a (a's spheres fill the lanes): b's spheres against
/// a's bounding sphere kW at a time, then each that meets it against a's spheres, kW at a time.
inline bool spheresOfHitOne(const RobotView& robot, Scratch1& s, int a, int b) {
  const float* boundA = s.bounds + 4 * a;
  const V centreA[3] = {splat(boundA[0]), splat(boundA[1]), splat(boundA[2])};
  const V ra = splat(robot.bound[4 * a + 3]);
  for (int blk = robot.linkBlock[b]; blk < robot.linkBlock[b + 1]; ++blk) {
    const float* c = s.centres + 3 * kLanes * blk;
    const float* r = robot.sphereBlocks + 4 * kLanes * blk + 3 * kLanes;
    for (int slot = 0; slot < kLanes; slot += kW) {
      const V centre[3] = {loadLanes(c + slot), loadLanes(c + kLanes + slot),
                           loadLanes(c + 2 * kLanes + slot)};
      const V reach = loadLanes(r + slot) + ra;
      // Padding slots sit 1e18 away and never meet the bound.
      unsigned near = laneBits(sphereDistance2(centre, [&centreA](int i) { return centreA[i]; }) <=
                               reach * reach);
      for (; near != 0; near &= near - 1) {
        const int k = slot + __builtin_ctz(near);
        const V other[3] = {splat(c[k]), splat(c[kLanes + k]), splat(c[2 * kLanes + k])};
        const V radius = splat(r[k]);
        if (spheresHitOne(robot, s, a, [&other, radius](const V* x, V rx) {
              return sphereDistance2(x, [&other](int i) { return other[i]; }) <=
                     (rx + radius) * (rx + radius);
            })) {
          return true;
        }
      }
    }
  }
  return false;
}

/// Whether the spheres of links a and b touch (their bounding spheres do): the spheres of the
/// link with fewer against those of the other.
inline bool linkSpheresHitOne(const RobotView& robot, Scratch1& s, int a, int b) {
  poseSpheresOne(robot, s, a);
  poseSpheresOne(robot, s, b);
  const int na = robot.linkBegin[a + 1] - robot.linkBegin[a];
  const int nb = robot.linkBegin[b + 1] - robot.linkBegin[b];
  return nb > na ? spheresOfHitOne(robot, s, b, a) : spheresOfHitOne(robot, s, a, b);
}

/// Whether a checked pair of links touches: the pairs' bounding spheres kW at a time, then in
/// order the spheres of each pair whose bounding spheres meet.
inline bool selfHitsOne(const RobotView& robot, Scratch1& s) {
  const int numBlocked = robot.numPairs - robot.numLeadPairs;
  for (int blk = 0; blk * kLanes < numBlocked; ++blk) {
    const int* ia = robot.pairBoundIndex + 2 * kLanes * blk;
    const int* ib = ia + kLanes;
    const float* reach = robot.pairReach + kLanes * blk;
    unsigned bits = 0;
    for (int slot = 0; slot < kLanes; slot += kW) {
      const V dx = gatherLanes(s.bounds, ia + slot) - gatherLanes(s.bounds, ib + slot);
      const V dy = gatherLanes(s.bounds + 1, ia + slot) - gatherLanes(s.bounds + 1, ib + slot);
      const V dz = gatherLanes(s.bounds + 2, ia + slot) - gatherLanes(s.bounds + 2, ib + slot);
      const V r = loadLanes(reach + slot);
      bits |= laneBits(dx * dx + dy * dy + dz * dz <= r * r) << slot;
    }
    const int remaining = numBlocked - blk * kLanes;
    if (remaining < kLanes) bits &= (1u << remaining) - 1u;
    for (; bits != 0; bits &= bits - 1) {
      const int p = robot.numLeadPairs + blk * kLanes + __builtin_ctz(bits);
      if (linkSpheresHitOne(robot, s, robot.pairs[2 * p], robot.pairs[2 * p + 1])) return true;
    }
  }
  return false;
}

/// The kernel for one configuration x: the same checks, in the same order, as
/// collidesLanes.
inline bool collidesOneConfiguration(const RobotView& robot, const WorldView& world,
                                     const double* x, float* raw) {
  Scratch1 s = scratchOfOne(robot, raw);
  forwardKinematicsOne(robot, x, s);
  for (int l = 0; l < robot.numLinks; ++l) s.ready[l] = 0.0f;
  auto poseBound = [&](int l) {
    posePointOne(s.poses[robot.linkBody[l]], robot.bound + 4 * l, s.bounds + 4 * l);
  };
  for (int p = 0; p < robot.numLeadPairs; ++p) {  // with pairsFirst only
    const int a = robot.pairs[2 * p], b = robot.pairs[2 * p + 1];
    poseBound(a);
    poseBound(b);
    if (linkSpheresHitOne(robot, s, a, b)) return true;
  }
  for (int l = 0; l < robot.numLinks; ++l) poseBound(l);
  return checksInOrder(
      robot, [&](int link) { return linkHitsWorldOne(robot, world, s, link); },
      [&] { return selfHitsOne(robot, s); });
}
