// libFuzzer target: the experiment file reader (lesplan::parseExperiment).
#include "bench_lib/experiment_config.h"
#include "fuzz_util.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return lesplan::fuzz::readInput(data, size, [](const std::string& text) {
    (void)lesplan::parseExperiment(text, LESPLAN_FUZZ_BASE_DIR "/fuzz.yaml");
  });
}
