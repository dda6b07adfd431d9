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

# The install tree's library directory relative to its bindir: where the `lesplan` executable
# finds liblesplan_cli.so and the bench tools find their modules (bench_lib/tool_module.h) when
# they are not next to the executable (the build tree).
file(RELATIVE_PATH LESPLAN_MODULE_DIR ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})

# The `lesplan` executable (lesplan_cli): libc only. It prints --version itself and loads
# liblesplan_cli.so, built beside it, for every other command line (cli/launcher.cpp).
add_executable(lesplan_cli cli/launcher.cpp cli/process_clock.cpp)
set_target_properties(lesplan_cli PROPERTIES OUTPUT_NAME lesplan)
target_compile_definitions(lesplan_cli PRIVATE LESPLAN_VERSION="${PROJECT_VERSION}"
  LESPLAN_MODULE_DIR="${LESPLAN_MODULE_DIR}")
target_link_libraries(lesplan_cli PRIVATE ${CMAKE_DL_LIBS})
add_dependencies(lesplan_cli lesplan_cli_library)
lesplan_warnings(lesplan_cli)
install(TARGETS lesplan_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The command-line tool, liblesplan_cli.so (lesplan_cli_library). Each sub-command lives in its
# own cli/*_command.cpp. Only its entry (cli_entry.h) is exported: the code of the tool, CLI11 and
# the static bench libraries binds within the library (hidden visibility, --exclude-libs).
add_library(lesplan_cli_library SHARED
  cli/main.cpp
  cli/plan_command.cpp
  cli/trajectory_output.cpp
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
  cli/validate_command.cpp
  cli/completion_command.cpp
  cli/process_clock.cpp
)
set_target_properties(lesplan_cli_library PROPERTIES OUTPUT_NAME lesplan_cli
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON INSTALL_RPATH "$ORIGIN")
target_compile_definitions(lesplan_cli_library PRIVATE LESPLAN_VERSION="${PROJECT_VERSION}")
target_link_libraries(lesplan_cli_library PRIVATE lesplan::lesplan CLI11::CLI11
  nlohmann_json::nlohmann_json)
target_link_options(lesplan_cli_library PRIVATE -Wl,--exclude-libs,ALL ${LESPLAN_NO_UNDEFINED})
add_subdirectory(bench_lib)
add_subdirectory(view)
target_link_libraries(lesplan_cli_library PRIVATE lesplan_benchtools lesplan_view)
lesplan_warnings(lesplan_cli_library)
install(TARGETS lesplan_cli_library LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})

if(LESPLAN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
