#pragma once
/// @file robot_model.h
/// A robot loaded from URDF: kinematic tree, active joints, limits, forward kinematics and
/// per-link collision primitives. urdfdom is used only inside robot_model.cpp.

#include <Eigen/Geometry>
#include <span>
#include <string>
#include <vector>

#include "lesplan/core/types.h"

namespace lesplan {

/// One collision volume of a link, in the link frame.
struct CollisionPrimitive {
  enum class Type { kBox, kSphere, kCylinder, kConvexMesh, kCone };
  Type type = Type::kSphere;
  /// Box: full edge lengths (x, y, z). Sphere: (radius, 0, 0). Cylinder (axis = local z):
  /// (radius, length, 0). Convex mesh: unused. Cone (axis = local z, apex towards +z):
  /// (radius, height, 0), the frame at half height (as shape_msgs/SolidPrimitive CONE).
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  /// Convex mesh: the mesh's vertices (scaled), in the primitive frame; the volume is their hull.
  std::vector<Eigen::Vector3d> vertices;
  /// Pose of the primitive in the link frame.
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
};

enum class JointType { kFixed, kRevolute, kPrismatic };

/// A link with the joint that connects it to its parent.
struct RobotLink {
  std::string name;
  /// Index of the parent link in RobotModel::links(); -1 for the root.
  int parent = -1;
  /// Name of the joint from the parent (empty for the root).
  std::string jointName;
  JointType jointType = JointType::kFixed;
  /// Parent link frame -> joint frame (the URDF joint origin).
  Eigen::Isometry3d jointOrigin = Eigen::Isometry3d::Identity();
  /// Unit joint axis in the joint frame.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  /// Index of the joint's variable in a configuration; -1 when the joint is fixed or not active
  /// (inactive movable joints are held at position 0).
  int variable = -1;
  std::vector<CollisionPrimitive> collisions;
};

/// A robot model: links in topological order (every parent before its children; the root first).
/// Immutable after construction, so one model may be shared by several threads.
class RobotModel final {
 public:
  /// Parses the URDF file at `path`; `activeJoints` names the joints that form a configuration,
  /// in that order (revolute or prismatic, with limits). Mesh files are resolved relative to the
  /// URDF's directory ("file://" accepted, "package://" not). Throws Error for an unreadable or
  /// malformed URDF, an unknown, fixed, continuous, mimic or duplicated active joint name, a
  /// missing or unreadable mesh file, or an empty active joint list.
  static RobotModel fromUrdfFile(const std::string& path,
                                 const std::vector<std::string>& activeJoints);
  /// As fromUrdfFile, from the XML text; relative mesh paths are resolved against `baseDir`.
  static RobotModel fromUrdfString(const std::string& xml,
                                   const std::vector<std::string>& activeJoints,
                                   const std::string& baseDir = ".");

  [[nodiscard]] const std::string& name() const { return name_; }
  /// Number of active joints (the dimension of a configuration).
  [[nodiscard]] int dof() const { return static_cast<int>(jointNames_.size()); }
  [[nodiscard]] const std::vector<std::string>& jointNames() const { return jointNames_; }
  /// Joint limits of the active joints, in configuration order.
  [[nodiscard]] const State& lower() const { return lower_; }
  [[nodiscard]] const State& upper() const { return upper_; }
  [[nodiscard]] const std::vector<RobotLink>& links() const { return links_; }
  [[nodiscard]] int numLinks() const { return static_cast<int>(links_.size()); }
  /// Index of the link named `name`; throws Error naming it when there is none.
  [[nodiscard]] int linkIndex(const std::string& name) const;

  /// Forward kinematics: poses[i] = pose of links()[i] in the root frame for configuration q.
  /// Requires q.size() == dof() and poses.size() == numLinks() (checked; Error otherwise).
  /// Does not allocate.
  void forwardKinematics(ConstStateRef q, std::span<Eigen::Isometry3d> poses) const;
  /// Convenience: the pose of one link (allocates; not for hot paths).
  [[nodiscard]] Eigen::Isometry3d linkPose(ConstStateRef q, const std::string& link) const;

 private:
  RobotModel() = default;
  std::string name_;
  std::vector<RobotLink> links_;
  std::vector<std::string> jointNames_;
  State lower_, upper_;
};

}  // namespace lesplan
