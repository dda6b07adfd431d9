#include "sphere_robot_data.h"

#include <array>
#include <cmath>
#include <string>

#include "lesplan/core/types.h"
#include "sphere_records.h"

namespace lesplan::spheres {
namespace {

/// A rotation M with M e_z = axis (unit).
Eigen::Matrix3d alignZ(const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
}

/// How far from a signed permutation a joint origin's rotation may be to be taken as one: 1e-9,
/// below float32's resolution (6e-8), in which the kernel poses the bodies. Some URDF files
/// write pi/2 with 11 decimals (VAMP's panda_spherized.urdf: 1.57079632679, 4.9e-12 off).
constexpr double kPermutationTolerance = 1e-9;

/// For a rotation within kPermutationTolerance of a signed permutation: the row of each column's
/// nonzero entry, with `snapped` set to the exact permutation; otherwise {-1, -1, -1}.
std::array<int, 3> signedPermutation(const Eigen::Matrix3d& r, Eigen::Matrix3d& snapped) {
  std::array<int, 3> perm{-1, -1, -1};
  Eigen::Matrix3d exact = Eigen::Matrix3d::Zero();
  for (int j = 0; j < 3; ++j) {
    for (int k = 0; k < 3; ++k) {
      if (std::abs(std::abs(r(k, j)) - 1.0) < kPermutationTolerance) {
        perm[static_cast<std::size_t>(j)] = k;
        exact(k, j) = r(k, j) > 0 ? 1.0 : -1.0;
      }
    }
  }
  if ((r - exact).cwiseAbs().maxCoeff() > kPermutationTolerance || perm[0] < 0 || perm[1] < 0 ||
      perm[2] < 0) {
    return {-1, -1, -1};
  }
  snapped = exact;
  return perm;
}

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

Sphere transformed(const Eigen::Isometry3d& t, const Sphere& s) { return {t * s.centre, s.radius}; }

/// Throws Error "collision 'spheres': robot view: <what>" unless `ok`.
void require(bool ok, const char* what) {
  if (!ok) throw Error(std::string("collision 'spheres': robot view: ") + what);
}

/// Whether an array of `count` records is there (no records need no array).
bool present(const void* p, int count) { return count <= 0 || p != nullptr; }

void validateBodies(const RobotView& v) {
  require(v.numBodies >= 1 && v.bodyParent && v.bodyVariable && v.bodyVariableLanes &&
              v.bodyPrismatic && v.bodyOrigin && v.bodyPerm,
          "a body array is missing");
  require(v.bodyParent[0] == -1, "body 0 is not the root");
  for (int b = 1; b < v.numBodies; ++b) {
    require(v.bodyParent[b] >= 0 && v.bodyParent[b] < b, "a body comes before its parent");
    require(v.bodyVariable[b] >= 0 && v.bodyVariable[b] < v.numVariables,
            "a body's variable is out of range");
  }
  for (int i = 0; i < 3 * v.numBodies; ++i) {
    require(v.bodyPerm[i] >= -1 && v.bodyPerm[i] <= 2, "a permutation row is outside -1..2");
  }
  const int padded = (v.numBodies + kLanes - 1) / kLanes * kLanes;
  for (int b = 0; b < padded; ++b) {
    require(v.bodyVariableLanes[b] == (b < v.numBodies ? v.bodyVariable[b] : 0),
            "bodyVariableLanes is not bodyVariable padded with 0");
  }
}

/// Link l's blocks: its spheres in order from slot 0, parameter-major, the slots after them far
/// away with radius 0; and the centres repeated in lanes.
void validateSphereBlocks(const RobotView& v, int l) {
  for (int b = v.linkBlock[l]; b < v.linkBlock[l + 1]; ++b) {
    const float* block = v.sphereBlocks + 4 * kLanes * b;
    for (int k = 0; k < kLanes; ++k) {
      const int i = v.linkBegin[l] + (b - v.linkBlock[l]) * kLanes + k;
      if (i >= v.linkBegin[l + 1]) {
        require(block[k] >= 1e17f && block[3 * kLanes + k] == 0.0f,
                "a padding slot is not far away with radius 0");
        continue;
      }
      for (int d = 0; d < 4; ++d) {
        require(block[d * kLanes + k] == v.sphere[4 * i + d], "a sphere block differs");
      }
    }
  }
  for (int i = v.linkBegin[l]; i < v.linkBegin[l + 1]; ++i) {
    for (int d = 0; d < 3; ++d) {
      for (int k = 0; k < kLanes; ++k) {
        require(v.sphereLanes[3 * kLanes * i + kLanes * d + k] == v.sphere[4 * i + d],
                "sphereLanes differs from the spheres");
      }
    }
  }
}

/// Link l's bounding sphere holds each of its spheres (to float rounding) and is in boundLanes.
void validateBound(const RobotView& v, int l) {
  const float* b = v.bound + 4 * l;
  for (int i = v.linkBegin[l]; i < v.linkBegin[l + 1]; ++i) {
    const float* s = v.sphere + 4 * i;
    require(s[3] >= 0.0f, "a sphere has a negative radius");
    const double d = std::hypot(double(s[0]) - b[0], double(s[1]) - b[1], double(s[2]) - b[2]);
    require(d + s[3] <= b[3] + 1e-5 * (1.0 + b[3]), "a link's bound does not hold its spheres");
  }
  for (int d = 0; d < 3; ++d) {
    for (int k = 0; k < kLanes; ++k) {
      require(v.boundLanes[3 * kLanes * l + kLanes * d + k] == b[d],
              "boundLanes differs from the bounds");
    }
  }
}

void validateLinks(const RobotView& v) {
  require(v.numLinks >= 0 && v.linkBegin && v.linkBlock && present(v.linkBody, v.numLinks) &&
              present(v.bound, v.numLinks) && present(v.boundLanes, v.numLinks),
          "a link array is missing");
  require(v.linkBegin[0] == 0 && v.linkBlock[0] == 0, "the first link does not start at 0");
  const int spheres = v.linkBegin[v.numLinks];
  require(present(v.sphere, spheres) && present(v.sphereLanes, spheres) &&
              present(v.sphereBlocks, v.linkBlock[v.numLinks]),
          "a sphere array is missing");
  for (int l = 0; l < v.numLinks; ++l) {
    require(v.linkBody[l] >= 0 && v.linkBody[l] < v.numBodies, "a link's body is out of range");
    const int n = v.linkBegin[l + 1] - v.linkBegin[l];
    require(n >= 1, "a link has no spheres");
    require(v.linkBlock[l + 1] - v.linkBlock[l] == (n + kLanes - 1) / kLanes,
            "a link's blocks do not hold its spheres");
    validateSphereBlocks(v, l);
    validateBound(v, l);
  }
}

void validatePairs(const RobotView& v) {
  require(v.numEnvLinks >= 0 && present(v.envLinks, v.numEnvLinks), "envLinks is missing");
  for (int e = 0; e < v.numEnvLinks; ++e) {
    require(v.envLinks[e] >= 0 && v.envLinks[e] < v.numLinks, "an envLink is out of range");
  }
  require(v.numPairs >= 0 && present(v.pairs, v.numPairs), "pairs is missing");
  require(v.numLeadPairs >= 0 && v.numLeadPairs <= v.numPairs, "more lead pairs than pairs");
  require(v.pairsFirst || v.numLeadPairs == 0, "lead pairs without pairsFirst");
  for (int p = 0; p < v.numPairs; ++p) {
    const int a = v.pairs[2 * p], b = v.pairs[2 * p + 1];
    require(a >= 0 && a < v.numLinks && b >= 0 && b < v.numLinks && a != b,
            "a pair does not name two links");
    if (p < v.numLeadPairs) continue;
    const int blk = (p - v.numLeadPairs) / kLanes, slot = (p - v.numLeadPairs) % kLanes;
    require(v.pairBoundIndex && v.pairReach, "the pairs' bound blocks are missing");
    require(v.pairBoundIndex[2 * kLanes * blk + slot] == 4 * a &&
                v.pairBoundIndex[2 * kLanes * blk + kLanes + slot] == 4 * b,
            "a pair's bound indices differ from the pair");
    require(v.pairReach[kLanes * blk + slot] == v.bound[4 * a + 3] + v.bound[4 * b + 3],
            "a pair's reach is not the sum of its bounds' radii");
  }
}

}  // namespace

void validateView(const RobotView& v) {
  validateBodies(v);
  validateLinks(v);
  validatePairs(v);
}

int RobotData::addBody(int parent, int variable, bool prismatic, const Eigen::Isometry3d& origin) {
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

RobotView RobotData::view() {
  const RobotView v = viewUnchecked();
#ifndef NDEBUG
  validateView(v);
#endif
  return v;
}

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

}  // namespace lesplan::spheres
