// sphere_kernel_geometry.h: the lane types' geometry of the `spheres` kernel (poses, forward
// kinematics, the distance and hit tests of each obstacle kind), written once for any lane type.
// Not a normal header: sphere_kernel_impl.h includes it, inside the anonymous namespace of
// sphere_kernel_avx2.cpp or sphere_kernel_scalar.cpp and under the same rules (V, kW, splat, ...
// defined before it; see there). It includes nothing.
struct Pose {
  V r[9];
  V t[3];
};

/// sin and cos of each lane, float32, |x| <= 1e4: Cody-Waite reduction by pi/2 and the Cephes
/// minimax polynomials on [-pi/4, pi/4] (Moshier 1992); error about 1 ulp of the result plus
/// 4e-11 |x| from the reduction.
inline void sinCos(V x, V& s, V& c) {
  const V j = roundNearest(x * splat(0.636619772367581343f));
  const V r = (x - j * splat(1.5703125f)) - j * splat(4.837512969970703125e-4f) -
              j * splat(7.549789948768648e-8f);
  const V z = r * r;
  const V sp = r + r * z *
                       (splat(-1.6666654611e-1f) +
                        z * (splat(8.3321608736e-3f) + z * splat(-1.9515295891e-4f)));
  const V cp = splat(1.0f) - splat(0.5f) * z +
               z * z *
                   (splat(4.166664568298827e-2f) +
                    z * (splat(-1.388731625493765e-3f) + z * splat(2.443315711809948e-5f)));
  // Quadrant k = j mod 4: (sin, cos) = (sp, cp), (cp, -sp), (-sp, -cp), (-cp, sp).
  const auto k = quadrant(j);
  const auto swap = (k & 1) != 0;
  const V s0 = swap ? cp : sp;
  const V c0 = swap ? sp : cp;
  s = ((k & 2) != 0) ? -s0 : s0;
  c = (((k + 1) & 2) != 0) ? -c0 : c0;
}

/// t's translation: p's, plus p's rotation times the origin's offset.
inline void translateByOrigin(const Pose& p, const float* o, Pose& t) {
  for (int i = 0; i < 3; ++i) t.t[i] = p.t[i];
  for (int k = 0; k < 3; ++k) {
    if (o[9 + k] == 0.0f) continue;  // origins are sparse: skip zero offsets
    const V offset = splat(o[9 + k]);
    for (int i = 0; i < 3; ++i) t.t[i] = t.t[i] + p.r[3 * i + k] * offset;
  }
}

/// The rotation of a revolute body whose origin's rotation is a signed permutation, turned by
/// the lanes' joint values v: as revolutePermuted (sphere_kernel_one.h), the columns picked from
/// p's and the signs folded into the cosines and sines.
inline void revolutePermutedLanes(const Pose& p, const float* o, const int* perm, V v, Pose& t) {
  V sn, cs;
  sinCos(v, sn, cs);
  const V s0 = splat(o[3 * perm[0]]), s1 = splat(o[3 * perm[1] + 1]);
  const V s2 = splat(o[3 * perm[2] + 2]);
  const V c0 = s0 * cs, n0 = s0 * sn, c1 = s1 * cs, n1 = s1 * sn;
  for (int i = 0; i < 3; ++i) {
    const V a = p.r[3 * i + perm[0]], e = p.r[3 * i + perm[1]];
    t.r[3 * i] = a * c0 + e * n1;
    t.r[3 * i + 1] = e * c1 - a * n0;
    t.r[3 * i + 2] = p.r[3 * i + perm[2]] * s2;
  }
}

/// Poses of every body for the configurations in q (see Kernel::collides).
inline void forwardKinematics(const RobotView& robot, const float* q, Pose* poses) {
  const float* o = robot.bodyOrigin;
  for (int i = 0; i < 9; ++i) poses[0].r[i] = splat(o[i]);
  for (int i = 0; i < 3; ++i) poses[0].t[i] = splat(o[9 + i]);
  for (int b = 1; b < robot.numBodies; ++b) {
    const Pose& p = poses[robot.bodyParent[b]];
    o = robot.bodyOrigin + 12 * b;
    Pose& t = poses[b];
    const int* perm = robot.bodyPerm + 3 * b;
    translateByOrigin(p, o, t);
    if (perm[0] >= 0 && !robot.bodyPrismatic[b]) {
      revolutePermutedLanes(p, o, perm, loadLanes(q + robot.bodyVariable[b] * kLanes), t);
      continue;
    }
    if (perm[0] >= 0) {
      // The origin's rotation is a signed permutation (URDF rpy in multiples of pi/2): column j
      // of R_p O is sign * column perm[j] of R_p.
      for (int j = 0; j < 3; ++j) {
        const V sign = splat(o[3 * perm[j] + j]);
        for (int i = 0; i < 3; ++i) t.r[3 * i + j] = p.r[3 * i + perm[j]] * sign;
      }
    } else {
      for (int i = 0; i < 3; ++i) {
        const V a0 = p.r[3 * i], a1 = p.r[3 * i + 1], a2 = p.r[3 * i + 2];
        for (int j = 0; j < 3; ++j) {
          t.r[3 * i + j] = a0 * splat(o[j]) + a1 * splat(o[3 + j]) + a2 * splat(o[6 + j]);
        }
      }
    }
    const V v = loadLanes(q + robot.bodyVariable[b] * kLanes);
    if (robot.bodyPrismatic[b]) {
      for (int i = 0; i < 3; ++i) t.t[i] = t.t[i] + t.r[3 * i + 2] * v;
      continue;
    }
    V s, c;
    sinCos(v, s, c);
    for (int i = 0; i < 3; ++i) {  // R <- R Rz(v)
      const V a = t.r[3 * i], e = t.r[3 * i + 1];
      t.r[3 * i] = a * c + e * s;
      t.r[3 * i + 1] = e * c - a * s;
    }
  }
}

/// A point posed by a body's transform, out = R p + t, for p stored as lanes
/// (RobotView::sphereLanes: x, y and z in kLanes floats each).
inline void transformLanes(const Pose& p, const float* local, V* out) {
  const V x = loadLanes(local), y = loadLanes(local + kLanes), z = loadLanes(local + 2 * kLanes);
  for (int i = 0; i < 3; ++i)
    out[i] = p.r[3 * i] * x + p.r[3 * i + 1] * y + p.r[3 * i + 2] * z + p.t[i];
}

/// Obstacle parameters for the distance tests: Bcast reads one obstacle's record and broadcasts
/// it to every lane; Slots reads parameter i of kW obstacles stored side by side (a block of
/// kLanes obstacle slots, parameter-major), one obstacle per lane.
struct Bcast {
  const float* p;
  V operator()(int i) const { return splat(p[i]); }
};
struct Slots {
  const float* p;
  V operator()(int i) const { return loadLanes(p + i * kLanes); }
};

/// Squared distance from each lane's point to an obstacle (parameters as in WorldView).
template <class P>
inline V sphereDistance2(const V* c, P o) {
  const V dx = c[0] - o(0), dy = c[1] - o(1), dz = c[2] - o(2);
  return dx * dx + dy * dy + dz * dz;
}

template <class P>
inline V capsuleDistance2(const V* c, P o) {
  const V px = c[0] - o(0), py = c[1] - o(1), pz = c[2] - o(2);
  const V dx = o(3), dy = o(4), dz = o(5);
  const V u = vmin(vmax((px * dx + py * dy + pz * dz) * o(6), splat(0.0f)), splat(1.0f));
  const V ex = px - u * dx, ey = py - u * dy, ez = pz - u * dz;
  return ex * ex + ey * ey + ez * ez;
}

template <class P>
inline V axisBoxDistance2(const V* c, P o) {
  V d2 = splat(0.0f);
  for (int i = 0; i < 3; ++i) {
    const V out = vmax(vabs(c[i] - o(i)) - o(3 + i), splat(0.0f));
    d2 = d2 + out * out;
  }
  return d2;
}

template <class P>
inline V boxDistance2(const V* c, P o) {
  const V px = c[0] - o(0), py = c[1] - o(1), pz = c[2] - o(2);
  V d2 = splat(0.0f);
  for (int i = 0; i < 3; ++i) {
    const V local = px * o(3 + 3 * i) + py * o(4 + 3 * i) + pz * o(5 + 3 * i);
    const V out = vmax(vabs(local) - o(12 + i), splat(0.0f));
    d2 = d2 + out * out;
  }
  return d2;
}

template <class P>
inline V cylinderDistance2(const V* c, P o) {
  const V px = c[0] - o(0), py = c[1] - o(1), pz = c[2] - o(2);
  const V ax = o(3), ay = o(4), az = o(5);
  const V axial = px * ax + py * ay + pz * az;
  const V rx = px - axial * ax, ry = py - axial * ay, rz = pz - axial * az;
  const V radial = vmax(vsqrt(rx * rx + ry * ry + rz * rz) - o(6), splat(0.0f));
  const V along = vmax(vabs(axial) - o(7), splat(0.0f));
  return radial * radial + along * along;
}

/// Whether a ball of radius r (per lane) at the lanes' points meets an obstacle: the obstacle's
/// test as a function of its parameters (touching counts).
template <class P>
inline auto axisBoxHit(const V* c, V r, P o) {
  return axisBoxDistance2(c, o) <= r * r;
}
template <class P>
inline auto boxHit(const V* c, V r, P o) {
  return boxDistance2(c, o) <= r * r;
}
template <class P>
inline auto sphereHit(const V* c, V r, P o) {
  const V s = r + o(3);
  return sphereDistance2(c, o) <= s * s;
}
template <class P>
inline auto capsuleHit(const V* c, V r, P o) {
  const V s = r + o(7);
  return capsuleDistance2(c, o) <= s * s;
}
template <class P>
inline auto cylinderHit(const V* c, V r, P o) {
  return cylinderDistance2(c, o) <= r * r;
}

/// Largest signed distance from each lane's point to the planes of a polytope (record: m,
/// bounding sphere, m planes): <= 0 inside; a lower bound of the distance outside.
inline V polytopeDistance(const V* c, const float* o) {
  const int m = static_cast<int>(o[0]);
  const float* plane = o + 5;
  V d = splat(-3.0e38f);
  for (int i = 0; i < m; ++i, plane += 4) {
    d = vmax(d, c[0] * splat(plane[0]) + c[1] * splat(plane[1]) + c[2] * splat(plane[2]) -
                    splat(plane[3]));
  }
  return d;
}

/// Lane bits of the lanes whose point is strictly within its lane's r of some ball of the
/// clouds; only the first `lanes` lanes are queried, and with `first` the search stops at the
/// first lane that hits.
inline unsigned cloudsBits(const WorldView& w, const V* c, V r, int lanes, bool first) {
  float x[kW], y[kW], z[kW], radius[kW];
  storeLanes(x, c[0]);
  storeLanes(y, c[1]);
  storeLanes(z, c[2]);
  storeLanes(radius, r);
  unsigned bits = 0;
  for (int l = 0; l < lanes && l < kW; ++l) {
    const float rl = radius[l];
    for (int k = 0; k < w.numClouds; ++k) {
      const float* b = w.cloudBounds + 6 * k;
      if (x[l] + rl <= b[0] || y[l] + rl <= b[1] || z[l] + rl <= b[2] || x[l] - rl >= b[3] ||
          y[l] - rl >= b[4] || z[l] - rl >= b[5]) {
        continue;
      }
      if (w.cloudQuery(w.clouds[k], x[l], y[l], z[l], rl)) {
        bits |= 1u << l;
        break;
      }
    }
    if (first && bits != 0) break;
  }
  return bits;
}

/// Whether some lane's point is strictly within its lane's r of some ball of the clouds.
inline bool cloudsHit(const WorldView& w, const V* c, V r, int lanes) {
  return cloudsBits(w, c, r, lanes, true) != 0;
}

/// Polytope p (record as in WorldView) against balls at the lanes' points, lane by lane: bit k
/// set when lane k's ball meets both the polytope's bounding sphere and (the test above) its
/// planes. Both are needed of the same ball: the planes alone reach beyond sharp vertices.
inline unsigned polytopeBits(const V* c, V r, const float* p) {
  const V reach = r + splat(p[4]);
  const unsigned near = laneBits(sphereDistance2(c, Bcast{p + 1}) <= reach * reach);
  return near == 0 ? 0u : near & laneBits(polytopeDistance(c, p) <= r);
}
