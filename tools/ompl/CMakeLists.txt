# lesplan_ompl (lesplan::ompl): the optional OMPL 1.5 comparison backend. Only this
# library links OMPL; the core libraries stay OMPL-free. Built when LESPLAN_WITH_OMPL is ON.
# Installed (the installed `lesplan` executable links it) but not exported: it is a benchmarking
# tool, and consumers of find_package(lesplan) must not need OMPL.
find_package(ompl CONFIG REQUIRED)  # /usr/share/ompl/cmake/omplConfig.cmake (Debian libompl-dev)
find_package(Threads REQUIRED)

add_library(lesplan_ompl
  src/ompl_adapter.cpp
  src/ompl_runner.cpp
)
add_library(lesplan::ompl ALIAS lesplan_ompl)
set_target_properties(lesplan_ompl PROPERTIES OUTPUT_NAME lesplan_ompl)
target_include_directories(lesplan_ompl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# OMPL's config gives plain variables (no imported target). Its headers are system headers for us
# (they do not build cleanly under -Wpedantic).
target_include_directories(lesplan_ompl SYSTEM PUBLIC ${OMPL_INCLUDE_DIRS})
target_link_libraries(lesplan_ompl PUBLIC lesplan::lesplan ${OMPL_LIBRARIES} Threads::Threads)
lesplan_warnings(lesplan_ompl)
install(TARGETS lesplan_ompl LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})

# OMPL's RRT# against lesplan's rrt-sharp + informed: iterations per second and final cost.
add_executable(ompl_vs_lesplan ompl_vs_lesplan_bench.cpp)
target_link_libraries(ompl_vs_lesplan PRIVATE lesplan::ompl)
lesplan_warnings(ompl_vs_lesplan)

# OMPL's RRT# stopped every few iterations: its near-set radius and size, neighbour lists, the
# goal's neighbours, rewirings and informed measure (RESULTS.md, "Why OMPL's radius configuration
# stalls").
add_executable(ompl_near_set_probe ompl_near_set_probe.cpp)
target_link_libraries(ompl_near_set_probe PRIVATE lesplan::ompl)
lesplan_warnings(ompl_near_set_probe)

# liblesplan_bench_ompl.so: the `ompl:*` pipelines of `lesplan bench` (ompl_backend_api.h), loaded
# only by runs that have such pipelines, so that no other command maps OMPL.
lesplan_add_tool_module(lesplan_bench_ompl src/ompl_bench_backend.cpp)
target_include_directories(lesplan_bench_ompl PRIVATE ${CMAKE_SOURCE_DIR}/tools)
target_link_libraries(lesplan_bench_ompl PRIVATE lesplan::ompl)
# lesplan_bench_ompl_linked: for programs that carry the backend in-process instead (the Python
# module, tests): links the library and hands it to the bench tools (provideOmplBackend).
add_library(lesplan_bench_ompl_linked OBJECT src/provide_ompl_bench_backend.cpp)
target_include_directories(lesplan_bench_ompl_linked PRIVATE ${CMAKE_SOURCE_DIR}/tools)
target_link_libraries(lesplan_bench_ompl_linked PUBLIC lesplan_bench_ompl lesplan::lesplan)
lesplan_warnings(lesplan_bench_ompl_linked)
