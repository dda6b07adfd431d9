# Installs the build tree into PREFIX, then configures, builds and runs the consumer project: its
# sampler through the conformance suite (lesplan::testing), then its planning program.
file(REMOVE_RECURSE ${PREFIX} ${CONSUMER_BUILD})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX}
  RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
# The installed command-line tool starts (every library it links is installed) and plans.
execute_process(COMMAND ${PREFIX}/bin/lesplan --version RESULT_VARIABLE rc OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "^lesplan [0-9]+\\.[0-9]+\\.[0-9]+")
  message(FATAL_ERROR "the installed lesplan --version failed (${rc}): ${out}${err}")
endif()
execute_process(COMMAND ${PREFIX}/bin/lesplan plan --env potential-2d --iterations 3000 --quiet
  --out ${PREFIX}/plan-out RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT EXISTS ${PREFIX}/plan-out/summary.json)
  message(FATAL_ERROR "the installed lesplan plan failed (${rc}): ${err}")
endif()
# The installed lesplan loads its OMPL backend from the install libdir (an ompl:* pipeline
# validates: --dry-run).
if(WITH_OMPL)
  file(WRITE ${PREFIX}/ompl.yaml "name: installed-ompl\ntime: 0.05\ntrials: 1\n"
    "environments: [potential-2d]\npipelines: [{name: 'ompl:RRTsharp'}]\n")
  execute_process(COMMAND ${PREFIX}/bin/lesplan bench ${PREFIX}/ompl.yaml --db ${PREFIX}/ompl.db
    --dry-run RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the installed lesplan bench with an OMPL pipeline failed (${rc}): ${err}")
  endif()
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -S ${CONSUMER_SOURCE} -B ${CONSUMER_BUILD}
  -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CONSUMER_COMPILER}
  "-DCMAKE_CXX_FLAGS=${CONSUMER_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_FLAGS}"
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the consumer project failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${CONSUMER_BUILD} -j2 RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the consumer project failed (${rc})")
endif()
# The conformance suite first: the test passes on the consumer program's "best cost" line, which
# must not be printed when the suite fails.
execute_process(COMMAND ${CONSUMER_BUILD}/consumer_conformance RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the consumer's sampler failed lesplan's conformance suite (${rc})")
endif()
execute_process(COMMAND ${CONSUMER_BUILD}/consumer RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the consumer program failed (${rc})")
endif()
