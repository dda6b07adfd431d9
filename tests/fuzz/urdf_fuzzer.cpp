// libFuzzer target: the URDF model builder (lesplan::RobotModel::fromUrdfString) with every
// joint of the parsed model active.
#include <vector>

#include "fuzz_util.h"
#include "lesplan/robot/robot_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return lesplan::fuzz::readInput(data, size, [](const std::string& text) {
    // fromUrdfString(text, joints) is loadUrdfString(text).withActiveJoints(joints).
    const auto model = lesplan::RobotModel::loadUrdfString(text, LESPLAN_FUZZ_BASE_DIR);
    (void)model.withActiveJoints(model.jointNames());
  });
}
