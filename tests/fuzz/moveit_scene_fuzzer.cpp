// libFuzzer target: the MoveIt planning-scene reader (lesplan::MoveItScene::fromYamlString)
// against the Panda of the shipped fixtures.
#include "fuzz_util.h"
#include "lesplan/robot/moveit_scene.h"
#include "lesplan/robot/robot_model.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const lesplan::RobotModel robot =
      lesplan::RobotModel::loadUrdfFile(LESPLAN_FUZZ_ROBOT_URDF);
  return lesplan::fuzz::readInput(data, size, [](const std::string& text) {
    (void)lesplan::MoveItScene::fromYamlString(text, robot, "fuzz");
  });
}
