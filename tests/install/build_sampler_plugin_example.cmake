# Configures, builds and runs examples/sampler_plugin against the installed PREFIX (installed by
# install.ConsumerProjectBuildsAndPlans): the plugin passes lesplan's sampler conformance suite
# through its own ctest, and the installed `lesplan plan --plugin` plans with it.
file(REMOVE_RECURSE ${EXAMPLE_BUILD})
execute_process(COMMAND ${CMAKE_COMMAND} -S ${EXAMPLE_SOURCE} -B ${EXAMPLE_BUILD}
  -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${EXAMPLE_COMPILER}
  "-DCMAKE_CXX_FLAGS=${EXAMPLE_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${EXAMPLE_FLAGS}"
  "-DCMAKE_MODULE_LINKER_FLAGS=${EXAMPLE_FLAGS}" RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring examples/sampler_plugin failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${EXAMPLE_BUILD} -j2 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building examples/sampler_plugin failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_CTEST_COMMAND} --test-dir ${EXAMPLE_BUILD} --output-on-failure
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the example plugin failed lesplan's sampler conformance suite (${rc})")
endif()
execute_process(COMMAND ${PREFIX}/bin/lesplan plan --plugin ${EXAMPLE_BUILD}/libpath_bias.so
  --sampler path-bias --sampler-param sigma=0.2 --env potential-2d --iterations 3000 --seed 1 --json
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "\"best_cost\": *[0-9]")
  message(FATAL_ERROR "the installed lesplan plan with the example plugin failed (${rc}): ${err}")
endif()
message(STATUS "sampler plugin example: conformance passed, planned with the installed lesplan")
