# Tests of the OMPL comparison backend (only with LESPLAN_WITH_OMPL=ON): the adapter, the runner,
# and `lesplan bench` with `ompl:*` pipelines end to end (the binary's path is compiled in).
lesplan_add_test(ompl_test
  SOURCES ompl_adapter_test.cpp ompl_runner_test.cpp ompl_bench_test.cpp
          symbol_isolation_test.cpp
  LIBS lesplan::ompl lesplan_benchtools)
target_include_directories(ompl_test PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../tools)
target_compile_definitions(ompl_test PRIVATE LESPLAN_CLI_PATH="$<TARGET_FILE:lesplan_cli>")
add_dependencies(ompl_test lesplan_cli)
