lesplan_add_library(lesplan_core core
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
  src/refinement.cpp
  src/shortcut_refinement.cpp
  src/reduce_refinement.cpp
  src/relax_refinement.cpp
  src/chain_refinement.cpp
  src/path_insertion.cpp
  src/planner.cpp
  src/pipeline_builder.cpp
)
target_link_libraries(lesplan_core PUBLIC Eigen3::Eigen Boost::headers PRIVATE nanoflann::nanoflann ${CMAKE_DL_LIBS})
