// The example plugin (path_bias_plugin.cpp, loaded as a plugin from the path PATH_BIAS_PLUGIN)
// passes the sampler conformance suite; this file is also docs/cpp.md's "Testing a plugin".
// plugin_conformance_test.cpp -> add_executable(path_bias_test plugin_conformance_test.cpp)
//   target_link_libraries(path_bias_test PRIVATE lesplan::testing GTest::gtest_main)
#include "lesplan/testing/sampler_conformance.h"

const lesplan::Registries& pathBiasRegistries() {
  static const lesplan::Registries registries = [] {
    lesplan::Registries r;
    lesplan::registerBuiltins(r);
    lesplan::loadPlugin(PATH_BIAS_PLUGIN, r);  // e.g. "./libpath_bias.so"
    return r;
  }();
  return registries;
}

LESPLAN_SAMPLER_CONFORMANCE(PathBias, pathBiasRegistries,
                            lesplan::testing::SamplerCase{"path-bias"},
                            lesplan::testing::SamplerCase{"path-bias", {{"sigma", 0.02}}});
