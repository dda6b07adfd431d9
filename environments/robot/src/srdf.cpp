#include "lesplan/robot/srdf.h"

#include <tinyxml2.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

#include "lesplan/core/text_file.h"

namespace lesplan {
namespace {

using tinyxml2::XMLElement;

/// "<element> at line <n>" for messages.
std::string at(const XMLElement* e) {
  std::string s = "<";  // appended piecewise: g++ 12 -O2 warns (-Wrestrict) on "<" + std::string
  s += e->Name();
  s += "> at line ";
  s += std::to_string(e->GetLineNum());
  return s;
}

std::string lowerCasedSrdf(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// Whether link `a` is `b` or an ancestor of it.
bool isAncestorOrSelf(const RobotModel& robot, int a, int b) {
  for (int i = b; i >= 0; i = robot.links()[static_cast<std::size_t>(i)].parent) {
    if (i == a) return true;
  }
  return false;
}

bool hasLink(const RobotModel& robot, const std::string& name) {
  const auto& links = robot.links();
  return std::any_of(links.begin(), links.end(),
                     [&](const RobotLink& l) { return l.name == name; });
}

bool hasJoint(const RobotModel& robot, const std::string& name) {
  const auto& links = robot.links();
  return std::any_of(links.begin(), links.end(),
                     [&](const RobotLink& l) { return l.parent >= 0 && l.jointName == name; });
}

/// "'a', 'b'".
std::string quoted(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "'" : ", '") + n + "'";
  return s;
}

/// A `<group>`: its chains, joints, links and subgroups. `fail(message)` throws.
template <class Attribute, class Fail>
Srdf::Group readGroup(const XMLElement* e, const Attribute& attribute, const Fail& fail) {
  Srdf::Group g;
  g.name = attribute(e, "name");
  for (const XMLElement* m = e->FirstChildElement(); m; m = m->NextSiblingElement()) {
    const std::string member = m->Name();
    if (member == "chain") {
      g.chains.emplace_back(attribute(m, "base_link"), attribute(m, "tip_link"));
    } else if (member == "joint") {
      g.joints.push_back(attribute(m, "name"));
    } else if (member == "link") {
      g.links.push_back(attribute(m, "name"));
    } else if (member == "group") {
      g.subgroups.push_back(attribute(m, "name"));
    } else if (member == "passive_joint") {
      // Written inside groups by MoveIt's Setup Assistant (moveit_resources' panda.srdf);
      // a passive joint is never planned for, and MoveIt's srdfdom skips it there too.
      (void)attribute(m, "name");
    } else {
      fail(at(m) + ": unknown group member (known: chain, joint, link, group, passive_joint)");
    }
  }
  return g;
}

/// A `<group_state>`: one finite value per joint, each joint once. `fail(message)` throws.
template <class Attribute, class Fail>
Srdf::GroupState readGroupState(const XMLElement* e, const Attribute& attribute, const Fail& fail) {
  Srdf::GroupState s;
  s.name = attribute(e, "name");
  s.group = attribute(e, "group");
  for (const XMLElement* j = e->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const std::string joint = attribute(j, "name");
    const std::string text = attribute(j, "value");
    // MoveIt allows a list of values for multi-variable joints; lesplan's joints have one.
    std::istringstream is(text);
    double value = 0.0;
    std::string rest;
    if (!(is >> value) || (is >> rest) || !std::isfinite(value)) {
      fail(at(j) + ": joint '" + joint + "' value '" + text + "' is not one finite number");
    }
    for (const auto& [name, v] : s.values) {
      if (name == joint) fail(at(j) + ": duplicate joint '" + joint + "'");
    }
    s.values.emplace_back(joint, value);
  }
  return s;
}

/// A `<virtual_joint>`; its type is fixed, floating or planar (any case, as srdfdom reads it).
template <class Attribute>
Srdf::VirtualJoint readVirtualJoint(const XMLElement* e, const Attribute& attribute,
                                    const Srdf& srdf) {
  Srdf::VirtualJoint j;
  j.name = attribute(e, "name");
  j.parentFrame = attribute(e, "parent_frame");
  if (!j.parentFrame.empty() && j.parentFrame.front() == '/') j.parentFrame.erase(0, 1);
  j.childLink = attribute(e, "child_link");
  const std::string type = lowerCasedSrdf(attribute(e, "type"));
  if (type == "fixed") {
    j.type = Srdf::VirtualJoint::Type::kFixed;
  } else if (type == "floating") {
    j.type = Srdf::VirtualJoint::Type::kFloating;
  } else if (type == "planar") {
    j.type = Srdf::VirtualJoint::Type::kPlanar;
  } else {
    throw Error(srdf.source() + ": " + at(e) + ": virtual joint '" + j.name + "' has type '" +
                attribute(e, "type") + "' (known: fixed, floating, planar)");
  }
  return j;
}

}  // namespace

void Srdf::fail(const std::string& message) const { throw Error(source_ + ": " + message); }

Srdf Srdf::fromFile(const std::string& path) {
  return fromString(readTextFile(path, "SRDF file"), path);
}

Srdf Srdf::fromString(const std::string& xml, const std::string& source) {
  Srdf srdf;
  srdf.source_ = source;
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    srdf.fail("malformed XML: " + std::string(doc.ErrorStr() ? doc.ErrorStr() : "parse error"));
  }
  const XMLElement* robot = doc.RootElement();
  if (!robot || std::string(robot->Name()) != "robot")
    srdf.fail("the root element must be <robot>");
  if (const char* n = robot->Attribute("name")) srdf.robotName_ = n;

  auto attribute = [&](const XMLElement* e, const char* name) {
    const char* v = e->Attribute(name);
    if (!v || !*v) srdf.fail(at(e) + ": missing attribute '" + std::string(name) + "'");
    return std::string(v);
  };
  const auto fail = [&](const std::string& message) { srdf.fail(message); };

  for (const XMLElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const std::string kind = e->Name();
    if (kind == "group") {
      Group g = readGroup(e, attribute, fail);
      for (const Group& other : srdf.groups_) {
        if (other.name == g.name) srdf.fail(at(e) + ": duplicate group '" + g.name + "'");
      }
      srdf.groups_.push_back(std::move(g));
    } else if (kind == "group_state") {
      GroupState s = readGroupState(e, attribute, fail);
      for (const GroupState& other : srdf.groupStates_) {
        if (other.name == s.name && other.group == s.group) {
          srdf.fail(at(e) + ": duplicate group_state '" + s.name + "' of group '" + s.group + "'");
        }
      }
      srdf.groupStates_.push_back(std::move(s));
    } else if (kind == "disable_collisions") {
      const char* reason = e->Attribute("reason");
      srdf.disabled_.push_back(
          {attribute(e, "link1"), attribute(e, "link2"), reason ? std::string(reason) : ""});
    } else if (kind == "virtual_joint" && !srdf.virtualJoint_) {
      srdf.virtualJoint_ = readVirtualJoint(e, attribute, srdf);
      srdf.virtualJointParentFrame_ = srdf.virtualJoint_->parentFrame;
    }
    // end_effector, passive_joint, link_sphere_approximation, ...: ignored.
  }
  return srdf;
}

const Srdf::Group& Srdf::group(const std::string& name) const {
  for (const Group& g : groups_) {
    if (g.name == name) return g;
  }
  std::string known;
  for (const Group& g : groups_) known += (known.empty() ? "" : ", ") + g.name;
  fail("unknown group '" + name + "' (known: " + (known.empty() ? "none" : known) + ")");
}

int Srdf::link(const std::string& name, const RobotModel& robot, const std::string& where) const {
  const auto& links = robot.links();
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == name) return static_cast<int>(i);
  }
  fail(where + ": link '" + name + "' is not a link of robot '" + robot.name() + "'");
}

int Srdf::jointLink(const std::string& joint, const RobotModel& robot,
                    const std::string& where) const {
  const auto& links = robot.links();
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].parent >= 0 && links[i].jointName == joint) return static_cast<int>(i);
  }
  fail(where + ": joint '" + joint + "' is not a joint of robot '" + robot.name() + "'");
}

void Srdf::collectJoints(const Group& g, const RobotModel& robot, std::vector<char>& inGroup,
                         std::vector<std::string>& stack) const {
  if (std::find(stack.begin(), stack.end(), g.name) != stack.end()) {
    std::string cycle;
    for (const std::string& s : stack) cycle += s + " -> ";
    fail("group cycle: " + cycle + g.name);
  }
  stack.push_back(g.name);
  const std::string where = "group '" + g.name + "'";
  for (const auto& [base, tip] : g.chains) {
    const int b = link(base, robot, where + " chain");
    const int t = link(tip, robot, where + " chain");
    if (!isAncestorOrSelf(robot, b, t)) {
      fail(where + ": chain tip_link '" + tip + "' does not descend from base_link '" + base + "'");
    }
    for (int i = t; i != b; i = robot.links()[static_cast<std::size_t>(i)].parent) {
      inGroup[static_cast<std::size_t>(i)] = 1;
    }
  }
  for (const std::string& j : g.joints)
    inGroup[static_cast<std::size_t>(jointLink(j, robot, where))] = 1;
  for (const std::string& l : g.links) {
    const int i = link(l, robot, where);
    if (robot.links()[static_cast<std::size_t>(i)].parent >= 0) {
      inGroup[static_cast<std::size_t>(i)] = 1;
    }
  }
  for (const std::string& s : g.subgroups) collectJoints(group(s), robot, inGroup, stack);
  stack.pop_back();
}

std::vector<std::string> Srdf::groupJoints(const std::string& groupName,
                                           const RobotModel& robot) const {
  std::vector<char> inGroup(robot.links().size(), 0);  // by child link of the joint
  std::vector<std::string> stack;
  collectJoints(group(groupName), robot, inGroup, stack);
  std::vector<std::string> joints;
  for (std::size_t i = 0; i < robot.links().size(); ++i) {
    const RobotLink& l = robot.links()[i];
    if (inGroup[i] && l.parent >= 0 && l.jointType != JointType::kFixed) {
      joints.push_back(l.jointName);
    }
  }
  return joints;
}

std::map<std::string, double> Srdf::namedState(const std::string& name, const std::string& group,
                                               const RobotModel& robot) const {
  const GroupState* found = nullptr;
  std::vector<std::string> groupsWithName;
  for (const GroupState& s : groupStates_) {
    if (s.name != name) continue;
    groupsWithName.push_back(s.group);
    if (group.empty() || s.group == group) {
      if (found) {
        fail("group_state '" + name + "' is defined for several groups (" + found->group + ", " +
             s.group + "): name the group");
      }
      found = &s;
    }
  }
  if (!found && groupsWithName.empty()) fail("unknown group_state '" + name + "'");
  if (!found) {
    std::string groups;
    for (const std::string& g : groupsWithName) groups += (groups.empty() ? "" : ", ") + g;
    fail("group_state '" + name + "' is not a state of group '" + group + "' (it is of " + groups +
         ")");
  }
  std::map<std::string, double> values;
  const std::string where = "group_state '" + name + "'";
  for (const auto& [joint, value] : found->values) {
    const RobotLink& l = robot.links()[static_cast<std::size_t>(jointLink(joint, robot, where))];
    if (l.jointType == JointType::kFixed) fail(where + ": joint '" + joint + "' is fixed");
    values[joint] = value;
  }
  return values;
}

void Srdf::addDisabledCollisions(AllowedCollisionMatrix& acm, const RobotModel& robot) const {
  if (acm.numLinks() != robot.numLinks()) {
    fail("allowed-collision matrix has " + std::to_string(acm.numLinks()) + " links, robot '" +
         robot.name() + "' " + std::to_string(robot.numLinks()));
  }
  for (const DisabledCollision& d : disabled_) {
    if (!hasLink(robot, d.link1) || !hasLink(robot, d.link2)) continue;  // validate() warns
    const std::string where = "disable_collisions";
    acm.allow(link(d.link1, robot, where), link(d.link2, robot, where),
              d.reason.empty() ? "srdf" : lowerCasedSrdf(d.reason));
  }
}

void Srdf::validateGroup(const Group& g, const RobotModel& robot) const {
  std::vector<std::string> joints, links;
  const auto missingLink = [&](const std::string& l) {
    if (!hasLink(robot, l) && std::find(links.begin(), links.end(), l) == links.end()) {
      links.push_back(l);
    }
  };
  for (const auto& [base, tip] : g.chains) {
    missingLink(base);
    missingLink(tip);
  }
  for (const std::string& l : g.links) missingLink(l);
  for (const std::string& j : g.joints) {
    if (!hasJoint(robot, j) && std::find(joints.begin(), joints.end(), j) == joints.end()) {
      joints.push_back(j);
    }
  }
  if (!joints.empty() || !links.empty()) {
    const std::string jointPart = joints.empty() ? "" : "joints " + quoted(joints);
    const std::string linkPart = links.empty() ? "" : "links " + quoted(links);
    fail("group '" + g.name + "' names " + jointPart +
         (joints.empty() || links.empty() ? "" : " and ") + linkPart + " that robot '" +
         robot.name() + "' does not have");
  }
  for (const std::string& sub : g.subgroups) (void)group(sub);
}

std::vector<std::string> Srdf::validate(const RobotModel& robot) const {
  std::vector<std::string> warnings;
  if (!robotName_.empty() && robotName_ != robot.name()) {
    warnings.push_back(source_ + ": written for robot '" + robotName_ + "', the URDF is of '" +
                       robot.name() + "'");
  }
  std::vector<std::string> stack;
  for (const Group& g : groups_) validateGroup(g, robot);
  for (const Group& g : groups_) {
    std::vector<char> inGroup(robot.links().size(), 0);
    collectJoints(g, robot, inGroup, stack);  // chain ancestry and subgroup cycles
  }
  for (const GroupState& s : groupStates_) {
    const std::string where = "group_state '" + s.name + "'";
    (void)group(s.group);
    for (const auto& [joint, value] : s.values) (void)jointLink(joint, robot, where);
  }
  std::vector<std::string> unknown;
  for (const DisabledCollision& d : disabled_) {
    for (const std::string* l : {&d.link1, &d.link2}) {
      if (!hasLink(robot, *l) && std::find(unknown.begin(), unknown.end(), *l) == unknown.end()) {
        unknown.push_back(*l);
      }
    }
  }
  if (virtualJoint_ && virtualJoint_->childLink != robot.links().front().name) {
    warnings.push_back(source_ + ": virtual joint '" + virtualJoint_->name + "': child_link '" +
                       virtualJoint_->childLink + "' is not the root link '" +
                       robot.links().front().name + "' of robot '" + robot.name() +
                       "'; it cannot place the robot");
  }
  if (!unknown.empty()) {
    warnings.push_back(source_ + ": disable_collisions: ignored the pairs naming links robot '" +
                       robot.name() + "' does not have: " + quoted(unknown));
  }
  return warnings;
}

}  // namespace lesplan
