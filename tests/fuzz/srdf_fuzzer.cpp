// libFuzzer target: the SRDF reader (lesplan::Srdf::fromString).
#include "fuzz_util.h"
#include "lesplan/robot/srdf.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return lesplan::fuzz::readInput(
      data, size, [](const std::string& text) { (void)lesplan::Srdf::fromString(text, "fuzz"); });
}
