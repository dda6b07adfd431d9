# Tests of the benchmark tools: statistics, experiment files, the database schema, and the
# `lesplan bench|export|report` commands end to end (the binary's path is compiled in).
lesplan_add_test(tools_bench_tests
  SOURCES statistics_test.cpp experiment_config_test.cpp benchmark_database_test.cpp
          bench_cli_test.cpp write_file_atomically_test.cpp list_command_test.cpp
  LIBS lesplan_benchtools)
target_compile_definitions(tools_bench_tests PRIVATE
  LESPLAN_CLI_PATH="$<TARGET_FILE:lesplan_cli>"
  OMPL_BENCHMARK_STATISTICS="/usr/bin/ompl_benchmark_statistics"
  LESPLAN_EXPERIMENTS_DIR="${CMAKE_SOURCE_DIR}/experiments")
add_dependencies(tools_bench_tests lesplan_cli)

# Every shipped experiment's pipelines under an iteration budget, against recorded fingerprints.
lesplan_add_test(shipped_fingerprint_test SLOW
  SOURCES shipped_experiments_fingerprint_test.cpp
  LIBS lesplan_benchtools)
if(TARGET shipped_fingerprint_test)
  target_compile_definitions(shipped_fingerprint_test PRIVATE
    LESPLAN_EXPERIMENTS_DIR="${CMAKE_SOURCE_DIR}/experiments"
    LESPLAN_FINGERPRINTS_FILE="${CMAKE_CURRENT_SOURCE_DIR}/data/shipped_experiment_fingerprints.txt")
endif()

# The inputs the fuzz targets found (tests/data/fuzz/<reader>/), fed to the readers of
# tests/fuzz/readers.h.
lesplan_add_test(reader_regression_test
  SOURCES reader_regression_test.cpp
  LIBS lesplan_benchtools)
target_include_directories(reader_regression_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/fuzz)
target_compile_definitions(reader_regression_test PRIVATE ${LESPLAN_FUZZ_READER_DIRS}
  LESPLAN_FUZZ_REGRESSIONS="${CMAKE_SOURCE_DIR}/tests/data/fuzz")
