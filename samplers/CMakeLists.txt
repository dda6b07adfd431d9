add_library(lesplan_samplers
  src/register_samplers.cpp
  src/informed_sampler.cpp
  src/relevant_vertex_set.cpp
  src/subtree_sizes.cpp
  src/les_objective.cpp
  src/relevant_region_sampler.cpp
  src/les_sampler.cpp
)
add_library(lesplan::samplers ALIAS lesplan_samplers)
set_target_properties(lesplan_samplers PROPERTIES EXPORT_NAME samplers OUTPUT_NAME lesplan_samplers)
target_include_directories(lesplan_samplers PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lesplan_samplers PUBLIC lesplan::core)
lesplan_warnings(lesplan_samplers)
install(TARGETS lesplan_samplers EXPORT lesplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

if(LESPLAN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
