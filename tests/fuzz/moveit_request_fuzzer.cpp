// libFuzzer target: the MoveIt motion-plan request reader
// (lesplan::MotionPlanRequest::fromYamlString).
#include "fuzz_util.h"
#include "lesplan/robot/motion_plan_request.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return lesplan::fuzz::readInput(data, size, [](const std::string& text) {
    (void)lesplan::MotionPlanRequest::fromYamlString(text, "fuzz");
  });
}
