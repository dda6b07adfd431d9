// SRDF chains (MoveIt's <chain base_link tip_link>): the group's joints are the movable joints on
// the path from base_link down to tip_link, the joint into tip_link included and the joint into
// base_link not, in the URDF's order. Chains whose tip joint moves (a tip short of the flange),
// chains that start above the root link, and the same joints named one by one give the same list.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "lesplan/robot/register_robot_environments.h"
#include "lesplan/robot/robot_model.h"
#include "lesplan/robot/srdf.h"

namespace lesplan {
namespace {

std::vector<std::string> pandaJoints(int first, int last) {
  std::vector<std::string> out;
  for (int i = first; i <= last; ++i) out.push_back("panda_joint" + std::to_string(i));
  return out;
}

const RobotModel& panda() {
  static const RobotModel robot =
      RobotModel::fromUrdfFile(robotDataDirectory() + "/panda.urdf", pandaJoints(1, 7));
  return robot;
}

Srdf chainGroup(const std::string& base, const std::string& tip) {
  return Srdf::fromString("<robot name=\"panda\"><group name=\"g\"><chain base_link=\"" + base +
                              "\" tip_link=\"" + tip + "\"/></group></robot>",
                          "chain.srdf");
}

Srdf jointGroup(const std::vector<std::string>& joints) {
  std::string body;
  for (const std::string& j : joints) body += "<joint name=\"" + j + "\"/>";
  return Srdf::fromString("<robot name=\"panda\"><group name=\"g\">" + body + "</group></robot>",
                          "joints.srdf");
}

// panda.urdf: panda_link{i-1} -> panda_joint{i} (revolute) -> panda_link{i}, i = 1..7, then
// panda_joint8 (fixed) -> panda_link8.
TEST(SrdfChain, TheTipJointIsInTheGroupWhenItMoves) {
  EXPECT_EQ(chainGroup("panda_link0", "panda_link7").groupJoints("g", panda()), pandaJoints(1, 7));
  EXPECT_EQ(chainGroup("panda_link0", "panda_link6").groupJoints("g", panda()), pandaJoints(1, 6));
  EXPECT_EQ(chainGroup("panda_link0", "panda_link1").groupJoints("g", panda()), pandaJoints(1, 1));
  // Through a fixed tip joint the list ends at the last movable one.
  EXPECT_EQ(chainGroup("panda_link0", "panda_link8").groupJoints("g", panda()), pandaJoints(1, 7));
}

TEST(SrdfChain, TheJointIntoTheBaseLinkIsNotInTheGroup) {
  EXPECT_EQ(chainGroup("panda_link2", "panda_link5").groupJoints("g", panda()), pandaJoints(3, 5));
  EXPECT_EQ(chainGroup("panda_link3", "panda_link4").groupJoints("g", panda()), pandaJoints(4, 4));
  EXPECT_TRUE(chainGroup("panda_link4", "panda_link4").groupJoints("g", panda()).empty());
}

TEST(SrdfChain, AChainIsTheSameGroupAsItsJointsNamedOneByOne) {
  for (int base = 0; base < 7; ++base) {
    for (int tip = base + 1; tip <= 7; ++tip) {
      const Srdf chain =
          chainGroup("panda_link" + std::to_string(base), "panda_link" + std::to_string(tip));
      const std::vector<std::string> joints = pandaJoints(base + 1, tip);
      EXPECT_EQ(chain.groupJoints("g", panda()), jointGroup(joints).groupJoints("g", panda()))
          << "chain panda_link" << base << " -> panda_link" << tip;
      EXPECT_EQ(chain.groupJoints("g", panda()), joints);
    }
  }
}

}  // namespace
}  // namespace lesplan
