# A sampler plugin built outside lesplan's tree, against the installed package:
#   cmake -S examples/sampler_plugin -B build/sampler_plugin -DCMAKE_PREFIX_PATH=PREFIX
#   cmake --build build/sampler_plugin && ctest --test-dir build/sampler_plugin
#   lesplan plan --plugin build/sampler_plugin/libpath_bias.so --sampler path-bias --env potential-2d
cmake_minimum_required(VERSION 3.25)
project(lesplan_sampler_plugin LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(lesplan REQUIRED)
find_package(GTest REQUIRED)

# The plugin: a shared library that `lesplan plan --plugin` (or lesplan::loadPlugin) loads.
add_library(path_bias MODULE path_bias_plugin.cpp)
target_link_libraries(path_bias PRIVATE lesplan::lesplan)

# Its conformance test: lesplan's sampler suite (lesplan::testing) on the loaded plugin.
add_executable(path_bias_test plugin_conformance_test.cpp)
target_link_libraries(path_bias_test PRIVATE lesplan::testing GTest::gtest_main)
target_compile_definitions(path_bias_test PRIVATE PATH_BIAS_PLUGIN="$<TARGET_FILE:path_bias>")
add_dependencies(path_bias_test path_bias)

enable_testing()
add_test(NAME path_bias_conformance COMMAND path_bias_test)
