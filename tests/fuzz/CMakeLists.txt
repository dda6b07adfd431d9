# libFuzzer targets of the file readers (LESPLAN_FUZZ=ON, clang; the `sanitize` preset). Each
# runs for LESPLAN_FUZZ_SECONDS in the ctest label `fuzz` (libFuzzer seed 1: the same inputs in the
# same order on every machine, as far as the time allows), from a seed corpus of the shipped files
# copied into the build tree (new inputs are added there, never to the sources). Any crash,
# sanitizer report, input slower than LESPLAN_FUZZ_TIMEOUT seconds or memory above 2 GiB fails
# the test; libFuzzer leaves the input in the build tree as crash-*, timeout-* or oom-*, and it
# becomes a regression test of the normal suite: put it in tests/data/fuzz/<reader>/
# (tests/tools/reader_regression_test.cpp feeds every file there to its reader).
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(STATUS "lesplan: the fuzz targets need clang (tools/install-deps installs clang-14); "
                 "the fuzz tests are skipped")
  add_test(NAME fuzz.NeedsClang COMMAND ${CMAKE_COMMAND} -E echo
           "fuzz: skipped, the fuzz targets need clang (configure with the sanitize preset)")
  set_tests_properties(fuzz.NeedsClang PROPERTIES LABELS fuzz SKIP_REGULAR_EXPRESSION "skipped")
  return()
endif()

set(LESPLAN_FUZZ_SECONDS 30 CACHE STRING "Seconds each fuzz test runs")
set(LESPLAN_FUZZ_TIMEOUT 10 CACHE STRING "Seconds one input may take before it counts as a hang")
set(robot_data ${CMAKE_SOURCE_DIR}/environments/robot/data)
set(test_data ${CMAKE_SOURCE_DIR}/tests/data)

# lesplan_add_fuzzer(NAME SEEDS globs...): NAME_fuzzer.cpp, seeded with the files the globs match
# and the regression inputs of tests/data/fuzz/NAME (the reader's name in readers.h).
function(lesplan_add_fuzzer name)
  cmake_parse_arguments(F "" "" "SEEDS" ${ARGN})
  add_executable(${name}_fuzzer ${name}_fuzzer.cpp)
  target_link_libraries(${name}_fuzzer PRIVATE lesplan_benchtools)
  target_include_directories(${name}_fuzzer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  target_link_options(${name}_fuzzer PRIVATE -fsanitize=fuzzer)
  target_compile_definitions(${name}_fuzzer PRIVATE ${LESPLAN_FUZZ_READER_DIRS})
  lesplan_warnings(${name}_fuzzer)
  set(seeds ${CMAKE_CURRENT_BINARY_DIR}/seeds/${name})
  set(corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name})
  set(artifacts ${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name})
  file(REMOVE_RECURSE ${seeds})
  file(MAKE_DIRECTORY ${seeds} ${corpus} ${artifacts})
  file(GLOB seed_files LIST_DIRECTORIES false ${F_SEEDS} ${test_data}/fuzz/${name}/*)
  if(NOT seed_files)
    message(FATAL_ERROR "fuzz target ${name}: no seed files match ${F_SEEDS}")
  endif()
  foreach(f ${seed_files})
    string(MD5 h "${f}")
    get_filename_component(base ${f} NAME)
    configure_file(${f} ${seeds}/${h}-${base} COPYONLY)
  endforeach()
  add_test(NAME fuzz.${name}
    COMMAND ${name}_fuzzer -seed=1 -max_total_time=${LESPLAN_FUZZ_SECONDS}
            -timeout=${LESPLAN_FUZZ_TIMEOUT} -rss_limit_mb=2048 -print_final_stats=1
            -artifact_prefix=${artifacts}/ ${corpus} ${seeds})
  set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz
    TIMEOUT 600)
endfunction()

lesplan_add_fuzzer(environment_yaml
  SEEDS ${CMAKE_SOURCE_DIR}/environments/data/*.yaml ${robot_data}/*.yaml
        ${test_data}/*.yaml ${test_data}/moveit/panda.yaml)
lesplan_add_fuzzer(robot_environment
  SEEDS ${robot_data}/*-shelf.yaml ${robot_data}/*-pillar.yaml ${robot_data}/boxes-2d.yaml
        ${robot_data}/*-spheres.yaml ${test_data}/*.yaml)
lesplan_add_fuzzer(scene
  SEEDS ${robot_data}/shelf.yaml ${robot_data}/pillar.yaml
        ${test_data}/moveit/equivalence/scene_lesplan.yaml)
lesplan_add_fuzzer(urdf SEEDS ${robot_data}/*.urdf ${test_data}/lesplan_test_description/urdf/*.urdf)
lesplan_add_fuzzer(srdf
  SEEDS ${test_data}/moveit/*.srdf ${test_data}/lesplan_test_description/srdf/*.srdf)
lesplan_add_fuzzer(experiment SEEDS ${CMAKE_SOURCE_DIR}/experiments/*.yaml)
lesplan_add_fuzzer(moveit_scene
  SEEDS ${test_data}/moveit/scene*.yaml ${test_data}/moveit/problems/*scene*.yaml)
lesplan_add_fuzzer(moveit_request
  SEEDS ${test_data}/moveit/request*.yaml ${test_data}/moveit/problems/*request*.yaml)
