# lesplan::lesplan: every module plus registerBuiltins().
add_library(lesplan_all src/register_builtins.cpp)
add_library(lesplan::lesplan ALIAS lesplan_all)
set_target_properties(lesplan_all PROPERTIES EXPORT_NAME lesplan OUTPUT_NAME lesplan)
target_include_directories(lesplan_all PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lesplan_all PUBLIC lesplan::core lesplan::samplers lesplan::processing
  lesplan::collision lesplan::environments)
lesplan_warnings(lesplan_all)
install(TARGETS lesplan_all EXPORT lesplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# The command-line tool. Each sub-command lives in its own cli/*_command.cpp.
add_executable(lesplan_cli
  cli/main.cpp
  cli/plan_command.cpp
  cli/list_command.cpp
  cli/cli_common.cpp
  cli/bench_command.cpp
  cli/export_command.cpp
  cli/merge_command.cpp
  cli/plot_command.cpp
  cli/report_command.cpp
  cli/spherize_command.cpp
  cli/generate_problems_command.cpp
  cli/view_command.cpp
  cli/reference_cost_command.cpp
  cli/process_clock.cpp
)
set_target_properties(lesplan_cli PROPERTIES OUTPUT_NAME lesplan)
target_compile_definitions(lesplan_cli PRIVATE LESPLAN_VERSION="${PROJECT_VERSION}")
target_link_libraries(lesplan_cli PRIVATE lesplan::lesplan CLI11::CLI11 nlohmann_json::nlohmann_json)
add_subdirectory(bench_lib)
add_subdirectory(view)
target_link_libraries(lesplan_cli PRIVATE lesplan_benchtools lesplan_view)
lesplan_warnings(lesplan_cli)
install(TARGETS lesplan_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(LESPLAN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
