find_package(GTest REQUIRED)
include(GoogleTest)

# lesplan_add_test(NAME SOURCES a.cpp b.cpp LIBS lesplan::core ...): one GoogleTest executable,
# its tests discovered by ctest.
function(lesplan_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  lesplan_warnings(${name})
  gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT 900)
endfunction()

set(LESPLAN_SKIP_TEST_DIRS "" CACHE STRING "Test folders not to build (a ;-list), for partial builds")
foreach(dir core samplers processing collision environments tools install readme)
  if(dir IN_LIST LESPLAN_SKIP_TEST_DIRS)
    continue()
  endif()
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
