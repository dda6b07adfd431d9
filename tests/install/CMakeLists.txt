# `cmake --install` exports a package: an outside project's find_package(lesplan) and
# target_link_libraries(x lesplan::lesplan) work against the installed tree.
# A sanitized build installs sanitized libraries: the consumer must then be built with the same
# runtime (linked first), or the libraries' code runs before the sanitizer is initialised. The
# consumer is built with the compiler of the libraries: header code compiled by both must agree,
# and it need not across compilers (Eigen frees its aligned blocks with its own header and
# offset under GCC's -fsanitize=address, which defines __SANITIZE_ADDRESS__, and with free()
# under clang 14, which does not: a vector allocated in a clang-built library and freed in a
# GCC-built consumer is a heap-buffer-overflow).
set(consumer_flags "")
if(LESPLAN_SANITIZE)
  set(consumer_flags "-fsanitize=address,undefined")
endif()
add_test(NAME install.ConsumerProjectBuildsAndPlans
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${CMAKE_BINARY_DIR}
    "-DCONSUMER_FLAGS=${consumer_flags}"
    -DCONSUMER_COMPILER=${CMAKE_CXX_COMPILER}
    -DWITH_OMPL=${LESPLAN_WITH_OMPL}
    -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix
    -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DCONSUMER_BUILD=${CMAKE_CURRENT_BINARY_DIR}/consumer-build
    -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
set_tests_properties(install.ConsumerProjectBuildsAndPlans PROPERTIES TIMEOUT 900
  PASS_REGULAR_EXPRESSION "consumer: best cost [0-9.]+")
set_tests_properties(install.ConsumerProjectBuildsAndPlans PROPERTIES FIXTURES_SETUP installed)

# examples/sampler_plugin, as a user builds it outside the tree: find_package(lesplan) against the
# installed prefix, its plugin through its own conformance test (lesplan::testing), then loaded by
# the installed `lesplan plan --plugin`.
add_test(NAME install.SamplerPluginExampleBuildsAndPasses
  COMMAND ${CMAKE_COMMAND}
    "-DEXAMPLE_FLAGS=${consumer_flags}"
    -DEXAMPLE_COMPILER=${CMAKE_CXX_COMPILER}
    -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/prefix
    -DEXAMPLE_SOURCE=${CMAKE_SOURCE_DIR}/examples/sampler_plugin
    -DEXAMPLE_BUILD=${CMAKE_CURRENT_BINARY_DIR}/sampler-plugin-build
    -P ${CMAKE_CURRENT_SOURCE_DIR}/build_sampler_plugin_example.cmake)
set_tests_properties(install.SamplerPluginExampleBuildsAndPasses PROPERTIES
  FIXTURES_REQUIRED installed TIMEOUT 900
  PASS_REGULAR_EXPRESSION "sampler plugin example: conformance passed")

# The security cases against the installed `lesplan` (after the test above installed it).
if(TARGET tools_database_safety_test AND TARGET cli_errors_test AND TARGET tools_bench_tests)
  set(security_runs
    "$<TARGET_FILE:tools_database_safety_test>|DatabaseSafety.*"
    "$<TARGET_FILE:cli_errors_test>|CliErrors.OutputsAreNeverWrittenThroughPlantedSymbolicLinks"
    "$<TARGET_FILE:tools_bench_tests>|BenchmarkDatabaseSharing.Merge*")
  add_test(NAME install.SecurityCasesOnTheInstalledCli
    COMMAND ${CMAKE_COMMAND} -DCLI=${CMAKE_CURRENT_BINARY_DIR}/prefix/bin/lesplan
      "-DRUNS=${security_runs}" -P ${CMAKE_CURRENT_SOURCE_DIR}/security_on_installed.cmake)
  set_tests_properties(install.SecurityCasesOnTheInstalledCli PROPERTIES
    FIXTURES_REQUIRED installed TIMEOUT 900)
endif()
