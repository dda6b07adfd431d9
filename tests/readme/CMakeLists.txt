# The C++ examples of README.md and docs/*.md are extracted into these files and into
# examples/sampler_plugin/ (whose plugin_conformance_test.cpp also runs the example plugin through
# the sampler conformance suite); this test keeps them compiling and running
# (tests/readme/check_readme_sync.py fails when a block of the documentation and the files drift
# apart).
set(plugin_example ${CMAKE_SOURCE_DIR}/examples/sampler_plugin)
add_library(path_bias MODULE ${plugin_example}/path_bias_plugin.cpp)
target_link_libraries(path_bias PRIVATE lesplan::lesplan)
lesplan_add_test(readme_test SOURCES readme_test.cpp ${plugin_example}/plugin_conformance_test.cpp
  LIBS lesplan::lesplan lesplan::testing)
target_compile_definitions(readme_test PRIVATE PATH_BIAS_PLUGIN="$<TARGET_FILE:path_bias>")
add_dependencies(readme_test path_bias)
add_test(NAME readme.ExamplesMatchTheReadme
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_sync.py
          ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/docs
          --sources ${CMAKE_CURRENT_SOURCE_DIR}/readme_test.cpp
          ${plugin_example}/path_bias_plugin.cpp ${plugin_example}/plugin_conformance_test.cpp)
# The check itself: a block that no source holds fails it, naming the file and line.
add_test(NAME readme.SyncCheckRefusesAnUncompiledBlock
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_sync.py
          ${CMAKE_CURRENT_SOURCE_DIR}/uncompiled_block.md
          --sources ${CMAKE_CURRENT_SOURCE_DIR}/readme_test.cpp)
set_tests_properties(readme.SyncCheckRefusesAnUncompiledBlock PROPERTIES
  PASS_REGULAR_EXPRESSION "uncompiled_block.md:5: cpp block not in any source")
# Every relative link of README.md, docs/, BENCHMARKS.md and RESULTS.md names a file and heading
# that exist.
add_test(NAME readme.LinksResolve
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_links.py
          ${CMAKE_SOURCE_DIR}/README.md ${CMAKE_SOURCE_DIR}/docs ${CMAKE_SOURCE_DIR}/BENCHMARKS.md
          ${CMAKE_SOURCE_DIR}/RESULTS.md)
