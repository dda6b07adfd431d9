# cmake -DCLI=PREFIX/bin/lesplan -DRUNS="PROGRAM|FILTER;..." -P security_on_installed.cmake
# Runs the security cases of the test programs against the installed `lesplan` (their
# LESPLAN_CLI): a database never makes a command load code, nothing is written or deleted outside
# the output directory, outputs never follow planted symbolic links, merge never writes its
# inputs. Each program's filter names its cases; a filter that matches no test fails.
foreach(run IN LISTS RUNS)
  string(REPLACE "|" ";" parts "${run}")
  list(GET parts 0 program)
  list(GET parts 1 filter)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env LESPLAN_CLI=${CLI} ${program}
                          --gtest_filter=${filter}
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${program} --gtest_filter=${filter} against ${CLI} failed (${rc}):\n${out}${err}")
  endif()
  if(NOT out MATCHES "\\[  PASSED  \\] [1-9][0-9]* test")
    message(FATAL_ERROR "${program} --gtest_filter=${filter}: no test ran:\n${out}")
  endif()
  string(REGEX MATCH "\\[  PASSED  \\] [0-9]+ tests?" passed "${out}")
  message(STATUS "${filter}: ${passed} against ${CLI}")
endforeach()
