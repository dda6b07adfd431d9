#pragma once
/// @file srdf.h
/// The Semantic Robot Description Format (SRDF, MoveIt's companion of URDF): planning groups,
/// named group states and the link pairs exempt from self-collision checks. Read with tinyxml2
/// (used only inside srdf.cpp).

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lesplan/robot/allowed_collision_matrix.h"
#include "lesplan/robot/robot_model.h"

namespace lesplan {

/// A parsed SRDF document:
/// ```
/// <robot name="panda">
///   <group name="panda_arm"> <chain base_link="panda_link0" tip_link="panda_link8"/> </group>
///   <group name="hand"> <link name="panda_hand"/> <joint name="panda_finger_joint1"/> </group>
///   <group name="both"> <group name="panda_arm"/> <group name="hand"/> </group>
///   <group_state name="ready" group="panda_arm"> <joint name="panda_joint1" value="0"/> ...
///   <disable_collisions link1="panda_link0" link2="panda_link1" reason="Adjacent"/>
/// </robot>
/// ```
/// Of `virtual_joint` only the first one is kept (MoveIt's root joint: its `parent_frame` is the
/// planning frame); `end_effector`, `passive_joint` and any other elements are ignored. The
/// document alone is checked for form (required attributes, numbers); the names it uses are
/// checked against a robot by validate() and by the queries that take a robot.
class Srdf final {
 public:
  /// One `<group>`: its members in document order.
  struct Group {
    std::string name;
    /// `<chain base_link tip_link>` elements, as (base, tip).
    std::vector<std::pair<std::string, std::string>> chains;
    std::vector<std::string> joints;
    std::vector<std::string> links;
    /// Names of subgroups (`<group name>` inside a group).
    std::vector<std::string> subgroups;
  };
  /// One `<group_state>`: joint name -> value, in document order.
  struct GroupState {
    std::string name;
    std::string group;
    std::vector<std::pair<std::string, double>> values;
  };
  /// The first `<virtual_joint name type parent_frame child_link>`: the joint placing the
  /// robot's root link (child_link) in the world (parent_frame). A fixed one has no variables; a
  /// floating one is a full pose (x, y, z, rotation); a planar one x, y and a rotation theta about
  /// z (MoveIt's FixedJointModel, FloatingJointModel, PlanarJointModel).
  struct VirtualJoint {
    enum class Type { kFixed, kFloating, kPlanar };
    std::string name;
    Type type = Type::kFixed;
    std::string parentFrame;
    std::string childLink;
  };
  /// One `<disable_collisions>`; `reason` as written (e.g. "Adjacent", "Never"; may be empty).
  struct DisabledCollision {
    std::string link1;
    std::string link2;
    std::string reason;
  };

  /// Reads the SRDF file at `path`. Throws Error naming the file for an unreadable file,
  /// malformed XML, a root element other than `<robot>`, a missing attribute, a non-numeric
  /// joint value, a duplicated group, a repeated (group_state, group) pair or a virtual joint
  /// whose type is not fixed, floating or planar.
  static Srdf fromFile(const std::string& path);
  /// Parses SRDF text; `source` (a file name or a description) starts every error message.
  static Srdf fromString(const std::string& xml, const std::string& source = "srdf");

  [[nodiscard]] const std::string& source() const { return source_; }
  /// The `name` attribute of `<robot>` (possibly empty).
  [[nodiscard]] const std::string& robotName() const { return robotName_; }
  [[nodiscard]] const std::vector<Group>& groups() const { return groups_; }
  /// The `parent_frame` of the first `<virtual_joint>` (MoveIt's model frame, the frame of its
  /// planning scene and trajectories, e.g. "world"); empty when the SRDF has none.
  [[nodiscard]] const std::string& virtualJointParentFrame() const {
    return virtualJointParentFrame_;
  }
  /// The first `<virtual_joint>`; nullopt when the SRDF has none.
  [[nodiscard]] const std::optional<VirtualJoint>& virtualJoint() const { return virtualJoint_; }
  [[nodiscard]] const std::vector<GroupState>& groupStates() const { return groupStates_; }
  [[nodiscard]] const std::vector<DisabledCollision>& disabledCollisions() const {
    return disabled_;
  }
  /// The group named `name`; throws Error naming it (and the known groups) when there is none.
  [[nodiscard]] const Group& group(const std::string& name) const;

  /// The movable (non-fixed) joints of group `group` in `robot`'s tree order (its links() order,
  /// which is MoveIt's joint-model-group order): the joints on each chain from base_link to
  /// tip_link (tip_link must descend from base_link), the listed joints, the joints from the
  /// parents of the listed links, and those of the subgroups, recursively; each joint once.
  /// Throws Error for an unknown group, a subgroup cycle, an unknown link or joint, or a chain
  /// whose tip does not descend from its base. Fixed joints are dropped; whether a joint is
  /// active in `robot` does not matter.
  [[nodiscard]] std::vector<std::string> groupJoints(const std::string& group,
                                                     const RobotModel& robot) const;

  /// The joint values (name -> value) of the group state `name`. With `group` non-empty, the
  /// state must belong to that group (several groups may have a state of the same name);
  /// otherwise the name must be unambiguous. Throws Error for an unknown name, a state of
  /// another group, an ambiguous name, or (checked against `robot`) a joint the robot does not
  /// have or a fixed joint.
  [[nodiscard]] std::map<std::string, double> namedState(const std::string& name,
                                                         const std::string& group,
                                                         const RobotModel& robot) const;

  /// Allows every `<disable_collisions>` pair in `acm` (sized for `robot`), with its reason
  /// lower-cased ("Adjacent" -> "adjacent"; "srdf" when none is given). A pair naming a link
  /// `robot` does not have is skipped (validate() warns about it, as MoveIt does).
  void addDisabledCollisions(AllowedCollisionMatrix& acm, const RobotModel& robot) const;

  /// Checks the document against `robot`: every link and joint a group names (chains, members)
  /// must exist — otherwise Error "<source>: group 'g' names joints 'a', 'b' and links 'c' that
  /// robot 'r' does not have" — as must group-state joints; subgroups and group-state groups
  /// must name groups of this document, without a subgroup cycle. Returns the warnings, one line
  /// each starting with the source (MoveIt warns about these and goes on): a `<robot name>`
  /// other than the URDF's, and disable_collisions naming links `robot` lacks (those pairs are
  /// ignored), and a virtual joint whose child_link is not the URDF's root link (MoveIt skips
  /// such a joint; lesplan then refuses a multi_dof_joint_state naming it).
  [[nodiscard]] std::vector<std::string> validate(const RobotModel& robot) const;

 private:
  Srdf() = default;
  [[noreturn]] void fail(const std::string& message) const;
  /// Throws unless every link and joint `g` names exists in `robot` (naming all that do not) and
  /// its subgroups are groups of this document.
  void validateGroup(const Group& g, const RobotModel& robot) const;
  void collectJoints(const Group& g, const RobotModel& robot, std::vector<char>& inGroup,
                     std::vector<std::string>& stack) const;
  [[nodiscard]] int jointLink(const std::string& joint, const RobotModel& robot,
                              const std::string& where) const;
  [[nodiscard]] int link(const std::string& name, const RobotModel& robot,
                         const std::string& where) const;

  std::string source_;
  std::string robotName_;
  std::vector<Group> groups_;
  std::vector<GroupState> groupStates_;
  std::vector<DisabledCollision> disabled_;
  std::string virtualJointParentFrame_;
  std::optional<VirtualJoint> virtualJoint_;
};

}  // namespace lesplan
