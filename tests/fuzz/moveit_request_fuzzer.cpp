// libFuzzer target: the MoveIt motion-plan request reader (lesplan::MotionPlanRequest).
#include "fuzz_util.h"
#include "readers.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return lesplan::fuzz::readInput(data, size, lesplan::fuzz::readMoveItRequest);
}
