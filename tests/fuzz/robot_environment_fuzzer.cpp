// libFuzzer target: the robot and point environment reader (lesplan::parseRobotEnvironmentYaml).
#include "fuzz_util.h"
#include "readers.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return lesplan::fuzz::readInput(data, size, lesplan::fuzz::readRobotEnvironment);
}
