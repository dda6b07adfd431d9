// The README's plugin example (path_bias_plugin.cpp, loaded as a plugin) passes the sampler
// conformance suite; this file is also the README's "Testing a plugin" example.
// plugin_conformance_test.cpp -> add_executable(path_bias_test plugin_conformance_test.cpp)
//   target_link_libraries(path_bias_test PRIVATE lesplan::testing GTest::gtest_main)
#include "lesplan/testing/sampler_conformance.h"

const lesplan::Registries& pathBiasRegistries() {
  static const lesplan::Registries registries = [] {
    lesplan::Registries r;
    lesplan::registerBuiltins(r);
    lesplan::loadPlugin(LESPLAN_README_PLUGIN, r);  // e.g. "./libpath_bias.so"
    return r;
  }();
  return registries;
}

LESPLAN_SAMPLER_CONFORMANCE(PathBias, pathBiasRegistries,
                            lesplan::testing::SamplerCase{"path-bias"},
                            lesplan::testing::SamplerCase{"path-bias", {{"sigma", 0.02}}});
