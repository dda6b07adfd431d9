#pragma once
/// @file robot_model.h
/// A robot loaded from URDF: kinematic tree, active joints, limits, forward kinematics and
/// per-link collision primitives. urdfdom is used only inside robot_model.cpp.

#include <Eigen/Geometry>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "lesplan/core/types.h"

namespace lesplan {

/// One collision volume of a link, in the link frame.
struct CollisionPrimitive {
  enum class Type { kBox, kSphere, kCylinder, kConvexMesh, kCone, kCapsule };
  Type type = Type::kSphere;
  /// Box: full edge lengths (x, y, z). Sphere: (radius, 0, 0). Cylinder (axis = local z):
  /// (radius, length, 0). Convex mesh: unused. Cone (axis = local z, apex towards +z):
  /// (radius, height, 0), the frame at half height (as shape_msgs/SolidPrimitive CONE).
  /// Capsule (axis = local z): (radius, length of the axis segment, 0); the points within radius
  /// of the segment from (0, 0, -length/2) to (0, 0, length/2).
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  /// Convex mesh: the mesh's vertices (scaled), in the primitive frame; the volume is their hull.
  std::vector<Eigen::Vector3d> vertices;
  /// Pose of the primitive in the link frame.
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();
};

/// The largest magnitude of a length or coordinate of collision geometry (sizes, positions, mesh
/// vertices), in metres. Bullet stores geometry in single precision, where 1e4 m still resolves
/// 1 mm; larger values (1e300 overflows to infinity there) would make obstacles vanish.
inline constexpr double kMaxGeometryMagnitude = 1e4;

/// Throws Error "<what>: <field> ..." unless every number of `p` (size, origin, vertices) is
/// finite and of magnitude <= kMaxGeometryMagnitude.
void requireValidGeometry(const CollisionPrimitive& p, const std::string& what);

/// The largest magnitude of a revolute or prismatic joint's limit (radians or metres): beyond it
/// the joint-limit box's diagonal, and with it the default range eta, would overflow (limits of
/// +-1e300 are finite, their squares are not).
inline constexpr double kMaxJointLimit = 1e6;

enum class JointType { kFixed, kRevolute, kPrismatic };

/// A link with the joint that connects it to its parent.
struct RobotLink {
  std::string name;
  /// Index of the parent link in RobotModel::links(); -1 for the root.
  int parent = -1;
  /// Name of the joint from the parent (empty for the root).
  std::string jointName;
  JointType jointType = JointType::kFixed;
  /// Parent link frame -> joint frame (the URDF joint origin). For the root: the base pose
  /// (world <- root link; RobotModel::basePose), the identity unless set by withBasePose.
  Eigen::Isometry3d jointOrigin = Eigen::Isometry3d::Identity();
  /// Unit joint axis in the joint frame.
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
  /// Index of the joint's variable in a configuration; -1 when the joint is fixed or not active
  /// (inactive movable joints are held at heldPosition).
  int variable = -1;
  /// Movable joint: whether the URDF gives it limits, and those limits (0 when it gives none).
  bool hasLimits = false;
  double lower = 0.0;
  double upper = 0.0;
  /// Movable joint: the URDF's `<limit velocity>` (rad/s or m/s); 0 when it gives none (urdfdom
  /// reads an absent attribute as 0, and MoveIt reads 0 as "no velocity limit").
  double maxVelocity = 0.0;
  /// Movable joint: whether the URDF declares it continuous, or a mimic of another joint (such
  /// joints cannot be active; a mimic joint does not follow its master, it is held like any
  /// inactive joint).
  bool continuous = false;
  bool mimic = false;
  /// The position of the joint while it is not active (see RobotModel::withHeldPositions); 0 for
  /// fixed joints.
  double heldPosition = 0.0;
  std::vector<CollisionPrimitive> collisions;
};

/// Options of URDF loading.
struct UrdfLoadOptions {
  /// Directories searched first for the packages of package:// URIs (see PackageResolver).
  std::vector<std::string> packagePaths;
};

/// A robot model: links in topological order (every parent before its children; the root first).
/// Immutable after construction, so one model may be shared by several threads.
class RobotModel final {
 public:
  /// Parses the URDF file at `path` into a model with no active joints (dof 0; pick them with
  /// withActiveJoints). Collision mesh URIs are resolved by a PackageResolver over
  /// `options.packagePaths` (package://, file://, or relative to the URDF's directory) and read
  /// by readMeshParts: each part becomes its own convex-mesh primitive. Visual geometry is never
  /// read. Throws Error naming the file for an unreadable or malformed URDF, an unsupported joint
  /// type, an unresolvable package, a missing or unreadable collision mesh, or a revolute or
  /// prismatic joint (named) whose limits are not finite, exceed +-kMaxJointLimit or have
  /// lower > upper, or whose velocity limit is not a finite number >= 0.
  static RobotModel loadUrdfFile(const std::string& path, const UrdfLoadOptions& options = {});
  /// As loadUrdfFile, from the XML text; relative mesh paths are resolved against `baseDir`.
  static RobotModel loadUrdfString(const std::string& xml, const std::string& baseDir = ".",
                                   const UrdfLoadOptions& options = {});

  /// loadUrdfFile(path, options).withActiveJoints(activeJoints), errors prefixed by the file.
  static RobotModel fromUrdfFile(const std::string& path,
                                 const std::vector<std::string>& activeJoints,
                                 const UrdfLoadOptions& options = {});
  /// loadUrdfString(xml, baseDir, options).withActiveJoints(activeJoints).
  static RobotModel fromUrdfString(const std::string& xml,
                                   const std::vector<std::string>& activeJoints,
                                   const std::string& baseDir = ".",
                                   const UrdfLoadOptions& options = {});

  /// The same model with `joints` as its active joints, in that order (a configuration's
  /// variables; revolute or prismatic, with limits lower < upper); every other movable joint is
  /// held at its held position. Throws Error for an empty list, a name listed twice, an unknown,
  /// fixed, continuous or mimic joint, or one without limits lower < upper.
  [[nodiscard]] RobotModel withActiveJoints(const std::vector<std::string>& joints) const;
  /// The same model with the inactive movable joints named in `positions` held at the given
  /// positions (others keep theirs; 0 unless set). Names of active joints are ignored (their
  /// position comes from the configuration). Positions are not checked against the joint limits.
  /// Throws Error naming every name that is not a movable joint of the model, or a non-finite
  /// position.
  [[nodiscard]] RobotModel withHeldPositions(const std::map<std::string, double>& positions) const;

  /// The same model with its root link posed at `pose` in the world (world <- root: the pose of
  /// MoveIt's virtual joint, e.g. a mobile base): forward kinematics, and with it every consumer
  /// of link poses (collision checkers, KinematicChain, PoseGoal), then give world-frame poses.
  /// Throws Error unless `pose` is finite, its translation within kMaxGeometryMagnitude and its
  /// linear part a rotation (orthonormal, determinant 1, within 1e-9).
  [[nodiscard]] RobotModel withBasePose(const Eigen::Isometry3d& pose) const;
  /// The base pose (world <- root link); the identity unless set by withBasePose.
  [[nodiscard]] const Eigen::Isometry3d& basePose() const { return links_.front().jointOrigin; }

  [[nodiscard]] const std::string& name() const { return name_; }
  /// Number of active joints (the dimension of a configuration).
  [[nodiscard]] int dof() const { return static_cast<int>(jointNames_.size()); }
  [[nodiscard]] const std::vector<std::string>& jointNames() const { return jointNames_; }
  /// Joint limits of the active joints, in configuration order.
  [[nodiscard]] const State& lower() const { return lower_; }
  [[nodiscard]] const State& upper() const { return upper_; }
  /// The URDF velocity limits of the active joints, in configuration order; 0 where the URDF
  /// gives none.
  [[nodiscard]] const State& maxVelocity() const { return maxVelocity_; }
  [[nodiscard]] const std::vector<RobotLink>& links() const { return links_; }
  [[nodiscard]] int numLinks() const { return static_cast<int>(links_.size()); }
  /// Index of the link named `name`; throws Error naming it when there is none.
  [[nodiscard]] int linkIndex(const std::string& name) const;

  /// Forward kinematics: poses[i] = pose of links()[i] in the world frame (the root at
  /// basePose()) for configuration q.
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
  State lower_, upper_, maxVelocity_;
};

}  // namespace lesplan
