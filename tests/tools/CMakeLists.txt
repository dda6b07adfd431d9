# Tests of the benchmark tools: statistics, experiment files, the database schema, and the
# `lesplan bench|export|report` commands end to end (the binary's path is compiled in).
lesplan_add_test(tools_bench_tests
  SOURCES statistics_test.cpp experiment_config_test.cpp benchmark_database_test.cpp
          benchmark_database_sharing_test.cpp bench_cli_test.cpp bench_sharing_test.cpp
          bench_distributed_test.cpp planner_arena_export_test.cpp
          write_file_atomically_test.cpp list_command_test.cpp reference_cost_search_test.cpp
  LIBS lesplan_benchtools)
target_compile_definitions(tools_bench_tests PRIVATE
  LESPLAN_CLI_PATH="$<TARGET_FILE:lesplan_cli>"
  OMPL_BENCHMARK_STATISTICS="/usr/bin/ompl_benchmark_statistics"
  LESPLAN_EXPERIMENTS_DIR="${CMAKE_SOURCE_DIR}/experiments"
  LESPLAN_SCHEMA_V0_FILE="${CMAKE_CURRENT_SOURCE_DIR}/data/benchmark_schema_v0.sql")
add_dependencies(tools_bench_tests lesplan_cli)
# The shipped experiments' OMPL pipelines validate in-process (ExperimentConfig tests).
if(TARGET lesplan_bench_ompl_linked)
  target_link_libraries(tools_bench_tests PRIVATE lesplan_bench_ompl_linked)
endif()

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

# The `lesplan` binary on bad input: exit statuses and one-line messages (docs/cli.md's table).
lesplan_add_test(cli_errors_test SOURCES cli_errors_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(cli_errors_test PRIVATE
  LESPLAN_CLI_PATH="$<TARGET_FILE:lesplan_cli>"
  LESPLAN_ROBOT_DATA_DIR="${CMAKE_SOURCE_DIR}/environments/robot/data"
  LESPLAN_ENV_DATA_DIR="${CMAKE_SOURCE_DIR}/environments/data"
  LESPLAN_CLI_DOC="${CMAKE_SOURCE_DIR}/docs/cli.md")
target_link_libraries(cli_errors_test PRIVATE lesplan::core)
add_dependencies(cli_errors_test lesplan_cli)

# The `lesplan` binary's --json output, its bash completion script (in bash) and help text.
lesplan_add_test(cli_output_test SOURCES cli_output_test.cpp
  LIBS lesplan::lesplan nlohmann_json::nlohmann_json)
target_compile_definitions(cli_output_test PRIVATE LESPLAN_CLI_PATH="$<TARGET_FILE:lesplan_cli>")
add_dependencies(cli_output_test lesplan_cli)

# `mpirun -np 3` on this host (LESPLAN_WITH_MPI): label mpi, not fast (the sanitizer pass builds
# without MPI). Each test runs a few seconds of trials on three ranks.
if(LESPLAN_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  add_executable(mpi_bench_test mpi_bench_test.cpp)
  target_link_libraries(mpi_bench_test PRIVATE lesplan_benchtools GTest::gtest GTest::gtest_main)
  target_include_directories(mpi_bench_test PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  lesplan_warnings(mpi_bench_test)
  target_compile_definitions(mpi_bench_test PRIVATE LESPLAN_CLI_PATH="$<TARGET_FILE:lesplan_cli>"
    LESPLAN_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  add_dependencies(mpi_bench_test lesplan_cli)
  gtest_discover_tests(mpi_bench_test TEST_PREFIX "mpi_bench_test." DISCOVERY_TIMEOUT 120
    PROPERTIES TIMEOUT 300 LABELS mpi)
endif()

# tools/slurm/*.sbatch parse and run their lesplan command lines (a stand-in srun, no Slurm).
add_test(NAME slurm_scripts_test
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_scripts_test.sh $<TARGET_FILE:lesplan_cli>
          ${CMAKE_SOURCE_DIR})
set_tests_properties(slurm_scripts_test PROPERTIES LABELS fast TIMEOUT 300)

# The shared libraries `lesplan --version`, `plan` and an OMPL bench map (not timed).
add_test(NAME startup_libraries_test
  COMMAND ${CMAKE_COMMAND} -DLESPLAN=$<TARGET_FILE:lesplan_cli>
          -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/startup_libraries -DWITH_OMPL=${LESPLAN_WITH_OMPL}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/startup_libraries_test.cmake)
set_tests_properties(startup_libraries_test PROPERTIES LABELS fast TIMEOUT 120)

# A library that creates $LESPLAN_MARKER_FILE when it is loaded, and the tests that name it in a
# database: `plot` must not load it; no name in a database or experiment file makes `bench -o`,
# `plot` or `export` write or delete outside the output directory.
add_library(lesplan_marker_plugin MODULE marker_plugin.cpp)
set_target_properties(lesplan_marker_plugin PROPERTIES PREFIX "")
lesplan_add_test(tools_database_safety_test SOURCES database_safety_test.cpp
  LIBS lesplan_benchtools)
target_compile_definitions(tools_database_safety_test PRIVATE
  LESPLAN_CLI_PATH="$<TARGET_FILE:lesplan_cli>"
  LESPLAN_MARKER_PLUGIN="$<TARGET_FILE:lesplan_marker_plugin>"
  LESPLAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(tools_database_safety_test lesplan_cli lesplan_marker_plugin)

# `lesplan validate` on planned and edited Panda paths, and on bad input.
lesplan_add_test(validate_cli_test SOURCES validate_cli_test.cpp LIBS lesplan::core)
target_compile_definitions(validate_cli_test PRIVATE
  LESPLAN_CLI_PATH="$<TARGET_FILE:lesplan_cli>"
  LESPLAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(validate_cli_test lesplan_cli)

# Names with commas, quotes and line breaks in the files `plan --out` writes (CSV quoting, YAML
# scalars) and refused at URDF load; the CSV and YAML writers and reader on their own.
lesplan_add_test(output_names_test SOURCES output_names_test.cpp
  LIBS lesplan_benchtools yaml-cpp nlohmann_json::nlohmann_json)
target_compile_definitions(output_names_test PRIVATE
  LESPLAN_CLI_PATH="$<TARGET_FILE:lesplan_cli>"
  LESPLAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(output_names_test lesplan_cli)
