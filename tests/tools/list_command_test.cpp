// `lesplan list`: every module with its parameters' types, ranges or choices, units and defaults.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <memory>
#include <string>

namespace lesplan {
namespace {

std::string outputOf(const std::string& command) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return out;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe.get()) != nullptr) out += buffer.data();
  return out;
}

TEST(ListCommand, ShowsTypesRangesChoicesUnitsAndDefaults) {
  const std::string out = outputOf(std::string(LESPLAN_CLI_PATH) + " list 2>&1");
  for (const char* line : {
           "p_les (double in [0, 1], default 0.5)",
           "gradient (enum {auto, analytic, numeric}, default auto)",
           "children_subset (enum {contiguous, all, bernoulli}, default contiguous)",
           "depth (string, default 2)",
           "heap_slots (int in [1, inf), default 10)",
           "epsilon_factor (double in (0, inf) [eta], default 1.5)",
           "near (enum {radius, k, complete}, default radius)",
           "resolution (double in [0, inf) [state units], default 0)",
           "width (double in (0, inf), default 3)",
           // The pipeline settings (PipelineOptions), as module parameters are shown.
           "pipeline settings:",
           "  goal_bias (double in [0, 1], default 0.05)  probability of sampling the goal",
           "  eta (double in (0, inf) or default, default default)  range",
           "  seed (integer in [0, 2^64 - 1], default 1)",
           "  nearest_index (enum {bucket-kd-tree, nanoflann, brute-force}, default "
           "bucket-kd-tree)",
       }) {
    EXPECT_NE(out.find(line), std::string::npos) << line << "\n" << out;
  }
}

}  // namespace
}  // namespace lesplan
