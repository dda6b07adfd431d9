// libFuzzer target: the robot and point environment reader (lesplan::parseRobotEnvironmentYaml);
// relative paths resolve against the shipped robot data, so seeds load the real URDFs and scenes.
#include "fuzz_util.h"
#include "lesplan/robot/register_robot_environments.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return lesplan::fuzz::readInput(data, size, [](const std::string& text) {
    (void)lesplan::parseRobotEnvironmentYaml(text, LESPLAN_FUZZ_BASE_DIR "/fuzz.yaml");
  });
}
