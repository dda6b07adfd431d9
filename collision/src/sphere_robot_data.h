#pragma once
/// @file sphere_robot_data.h
/// The robot side of the `spheres` backend: the arrays behind a RobotView (sphere_kernel.h) and
/// how a robot model or a point robot becomes them (private to lesplan::collision).

#include <Eigen/Geometry>
#include <algorithm>
#include <vector>

#include "lesplan/robot/allowed_collision_matrix.h"
#include "lesplan/robot/robot_model.h"
#include "lesplan/robot/sphere_model.h"
#include "sphere_kernel.h"
#include "sphere_records.h"

namespace lesplan::spheres {

/// Throws Error naming the first invariant of `v` that does not hold: counts >= 0, the arrays
/// present where their counts are positive, bodies after their parents with variables in range
/// and permutation rows in -1..2, links' sphere ranges and kLanes blocks consistent (padding
/// slots far away with radius 0), environment links and pairs naming links (a pair two distinct
/// ones), numLeadPairs <= numPairs and 0 unless pairsFirst, and each bounding-sphere block's
/// indices and reaches those of its pairs. Called on every view a debug build makes, and by
/// tests (SphereCollisionChecker::validateViews).
void validateView(const RobotView& v);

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

  /// A body moved by `variable` (a rotation about, or with `prismatic` a translation along, its
  /// frame's z axis) after `origin` from body `parent`'s frame; an origin's rotation within 1e-9
  /// of a signed permutation is snapped to it. Returns the body's index.
  int addBody(int parent, int variable, bool prismatic, const Eigen::Isometry3d& origin);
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
  /// The view of the arrays (the pairs' blocks rebuilt from `pairs`); validated (validateView)
  /// in debug builds.
  [[nodiscard]] RobotView view();
  [[nodiscard]] RobotView viewUnchecked() {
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
    RobotView v;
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

/// Where a link frame sits: in which body, and its pose in that body's frame.
struct LinkFrame {
  int body = 0;
  Eigen::Isometry3d inBody = Eigen::Isometry3d::Identity();
};

/// One body per active joint, its axis turned onto z; every link's frame in its body.
std::vector<LinkFrame> buildBodies(const RobotModel& robot, RobotData& data);

/// The links with spheres, in their bodies' frames; moving ones go to data.envLinks, those fixed
/// to the root to `fixedLinks`. Returns the view index of each model link (-1: no spheres).
std::vector<int> addLinks(const RobotModel& robot, const SphereModel& model,
                          const std::vector<LinkFrame>& frames, RobotData& data,
                          std::vector<int>& fixedLinks);

/// The link pairs outside the allowed-collision matrix: pairs on different bodies go to
/// data.pairs; rigid pairs (one body, not the root's) to `rigidPairs`; pairs fixed to the root
/// are not checked (as `bullet`).
void addSelfPairs(const RobotModel& robot, const AllowedCollisionMatrix& allowed,
                  const std::vector<int>& viewOf, RobotData& data, std::vector<int>& rigidPairs);

/// A point robot: one prismatic body per coordinate (x, y[, z]) and one sphere at the last.
void buildPointRobot(int dimension, double radius, RobotData& data);

}  // namespace lesplan::spheres
