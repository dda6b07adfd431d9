// libFuzzer target: the environment file reader (lesplan::parseEnvironmentYaml, every `type:`,
// the robot and point forms dispatched to lesplan::robot).
#include "fuzz_util.h"
#include "lesplan/environments/environment_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return lesplan::fuzz::readInput(data, size, [](const std::string& text) {
    (void)lesplan::parseEnvironmentYaml(text, LESPLAN_FUZZ_BASE_DIR "/fuzz.yaml");
  });
}
