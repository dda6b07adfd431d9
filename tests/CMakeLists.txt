find_package(GTest REQUIRED)
include(GoogleTest)

# lesplan_add_test(NAME [SLOW] SOURCES a.cpp b.cpp LIBS lesplan::core ...): one GoogleTest
# executable, its tests discovered by ctest with the label `fast`, or `slow` with SLOW (programs
# whose work cannot shrink in a sanitizer build, e.g. bit-for-bit fingerprints of full budgets;
# not built when LESPLAN_SLOW_TESTS is OFF). The sanitizer pass runs `ctest -L fast`.
function(lesplan_add_test name)
  cmake_parse_arguments(T "SLOW" "" "SOURCES;LIBS" ${ARGN})
  if(T_SLOW AND NOT LESPLAN_SLOW_TESTS)
    return()
  endif()
  set(label fast)
  if(T_SLOW)
    set(label slow)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  lesplan_warnings(${name})
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 120
    PROPERTIES TIMEOUT 900 LABELS ${label})
endfunction()

# The directories the fuzzed readers (tests/fuzz/readers.h) resolve relative paths against.
set(LESPLAN_FUZZ_READER_DIRS
  LESPLAN_FUZZ_ROBOT_DATA="${CMAKE_SOURCE_DIR}/environments/robot/data"
  LESPLAN_FUZZ_EXPERIMENTS="${CMAKE_SOURCE_DIR}/experiments")

set(LESPLAN_SKIP_TEST_DIRS "" CACHE STRING "Test folders not to build (a ;-list), for partial builds")
foreach(dir core samplers processing collision robot environments tools view install readme ompl format
    moveit fuzz)
  if(dir IN_LIST LESPLAN_SKIP_TEST_DIRS)
    continue()
  endif()
  if(dir STREQUAL "ompl" AND NOT LESPLAN_WITH_OMPL)
    continue()
  endif()
  if(dir STREQUAL "fuzz" AND NOT LESPLAN_FUZZ)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
