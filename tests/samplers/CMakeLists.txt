add_subdirectory(plugin)
lesplan_add_test(samplers_test
  SOURCES informed_sampler_test.cpp relevant_region_sampler_test.cpp les_sampler_test.cpp
          sampler_conformance_test.cpp reference_cost_test.cpp
  LIBS lesplan::lesplan lesplan::testing)
target_compile_definitions(samplers_test PRIVATE
  LESPLAN_EXAMPLE_PLUGIN="$<TARGET_FILE:lesplan_example_sampler_plugin>")
add_dependencies(samplers_test lesplan_example_sampler_plugin)
