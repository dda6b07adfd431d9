# lesplan_benchtools: experiment files, the trial runner, the OMPL-format SQLite database, log
# export, statistics and reports behind `lesplan bench|export|plot|report`.
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)
add_library(lesplan_benchtools STATIC
  experiment_config.cpp
  sqlite_connection.cpp
  benchmark_database.cpp
  database_merger.cpp
  trial_runner.cpp
  bench_runner.cpp
  worker_pool.cpp
  trial_executor.cpp
  trial_schedule.cpp
  trial_codec.cpp
  bench_launch.cpp
  progress_display.cpp
  ompl_log_writer.cpp
  planner_arena_export.cpp
  statistics.cpp
  report_writer.cpp
  problem_set_report.cpp
  problem_generator.cpp
  plot_runner.cpp
  stored_pipeline.cpp
  output_paths.cpp
  ompl_trial.cpp
  write_file_atomically.cpp
  csv_text.cpp
  reference_cost_search.cpp
  tool_module.cpp
)
target_include_directories(lesplan_benchtools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(lesplan_benchtools PUBLIC lesplan::lesplan lesplan::yaml SQLite::SQLite3
  nlohmann_json::nlohmann_json Threads::Threads PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(lesplan_benchtools PRIVATE
  LESPLAN_TOOLS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/.."
  LESPLAN_MODULE_DIR="${LESPLAN_MODULE_DIR}")  # see tools/CMakeLists.txt
lesplan_warnings(lesplan_benchtools)

# lesplan_add_tool_module(TARGET sources...): a library of `lesplan bench` that only the runs
# needing it load (tool_module.h): built next to the `lesplan` executable, installed in the
# libdir, every symbol it uses resolved at link time (LESPLAN_NO_UNDEFINED, tools/CMakeLists.txt).
function(lesplan_add_tool_module target)
  add_library(${target} SHARED ${ARGN})
  set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY $<TARGET_FILE_DIR:lesplan_cli>
    INSTALL_RPATH "$ORIGIN")
  target_link_options(${target} PRIVATE ${LESPLAN_NO_UNDEFINED})
  lesplan_warnings(${target})
  add_dependencies(lesplan_cli ${target})
  install(TARGETS ${target} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endfunction()

# `ompl:*` pipelines run through the optional OMPL backend (tools/ompl, added by the top level:
# liblesplan_bench_ompl.so, ompl_backend_api.h). `mpirun -np N lesplan bench ...` spreads trials
# over MPI ranks (mpi/, LESPLAN_WITH_MPI); only liblesplan_bench_mpi.so (mpi/mpi_transport.cpp)
# links MPI.
if(LESPLAN_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
  target_sources(lesplan_benchtools PRIVATE mpi/mpi_session.cpp mpi/mpi_executor.cpp
    mpi/mpi_worker.cpp mpi/mpi_launch.cpp)
  target_compile_definitions(lesplan_benchtools PRIVATE LESPLAN_HAVE_MPI)
  lesplan_add_tool_module(lesplan_bench_mpi mpi/mpi_transport.cpp)
  target_include_directories(lesplan_bench_mpi PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_link_libraries(lesplan_bench_mpi PRIVATE MPI::MPI_CXX)
  target_compile_definitions(lesplan_bench_mpi PRIVATE OMPI_SKIP_MPICXX=1)
endif()
if(LESPLAN_WITH_OMPL)
  target_compile_definitions(lesplan_benchtools PRIVATE LESPLAN_HAVE_OMPL)
endif()
