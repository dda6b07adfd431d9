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
       }) {
    EXPECT_NE(out.find(line), std::string::npos) << line << "\n" << out;
  }
}

}  // namespace
}  // namespace lesplan
