lesplan_add_test(core_test
  SOURCES rng_test.cpp graph_test.cpp nearest_neighbors_test.cpp params_test.cpp
          objective_test.cpp collision_checker_test.cpp time_parameterization_test.cpp
          nearest_name_test.cpp
  LIBS lesplan::lesplan lesplan::testing)
lesplan_add_test(process_memory_test
  SOURCES process_memory_test.cpp
  LIBS lesplan::core)
lesplan_add_test(growth_conformance_test
  SOURCES growth_conformance_test.cpp growth_steering_test.cpp
  LIBS lesplan::testing)
lesplan_add_test(connect_growth_test
  SOURCES connect_growth_test.cpp
  LIBS lesplan::lesplan lesplan::testing)
lesplan_add_test(refinement_conformance_test
  SOURCES refinement_conformance_test.cpp
  LIBS lesplan::testing)
