# The README's C++ examples are extracted into these files (plugin_conformance_test.cpp also runs
# the README's plugin through the sampler conformance suite); this test keeps them compiling and
# running (tests/readme/check_readme_sync.py fails when the README and the files drift apart).
add_library(path_bias MODULE path_bias_plugin.cpp)
target_link_libraries(path_bias PRIVATE lesplan::lesplan)
lesplan_add_test(readme_test SOURCES readme_test.cpp plugin_conformance_test.cpp
  LIBS lesplan::lesplan lesplan::testing)
target_compile_definitions(readme_test PRIVATE LESPLAN_README_PLUGIN="$<TARGET_FILE:path_bias>")
add_dependencies(readme_test path_bias)
add_test(NAME readme.ExamplesMatchTheReadme
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_readme_sync.py ${CMAKE_SOURCE_DIR}/README.md
          ${CMAKE_CURRENT_SOURCE_DIR}/readme_test.cpp ${CMAKE_CURRENT_SOURCE_DIR}/path_bias_plugin.cpp
          ${CMAKE_CURRENT_SOURCE_DIR}/plugin_conformance_test.cpp)
