add_library(lesplan_core
  src/types.cpp
  src/rng.cpp
  src/state_space.cpp
  src/objective.cpp
  src/goal.cpp
  src/problem.cpp
  src/connectivity_graph.cpp
  src/pool_allocator.cpp
  src/nearest_neighbors.cpp
  src/kd_tree_nearest_neighbors.cpp
  src/params.cpp
  src/registry.cpp
  src/collision_checker.cpp
  src/sampler.cpp
  src/processing.cpp
  src/extend_growth.cpp
  src/goal_bias_sampler.cpp
  src/planner.cpp
  src/pipeline_builder.cpp
)
add_library(lesplan::core ALIAS lesplan_core)
set_target_properties(lesplan_core PROPERTIES EXPORT_NAME core OUTPUT_NAME lesplan_core)
target_include_directories(lesplan_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lesplan_core PUBLIC Eigen3::Eigen Boost::headers PRIVATE nanoflann::nanoflann ${CMAKE_DL_LIBS})
lesplan_warnings(lesplan_core)
install(TARGETS lesplan_core EXPORT lesplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
