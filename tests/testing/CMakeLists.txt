# lesplan::testing: the conformance suites (GoogleTest) every module kind's implementations pass,
# and the helpers they are built from. Installed and exported with the framework, so that plugin
# authors run the same suites on their modules: target_link_libraries(t lesplan::testing).
lesplan_add_library(lesplan_testing testing
  src/collision_case.cpp
  src/conformance_case.cpp
  src/growth_checks.cpp
  src/growth_case.cpp
  src/hand_made_tree.cpp
  src/planner_invariants.cpp
  src/processing_case.cpp
  src/recording_sampler.cpp
  src/refinement_case.cpp
  src/sampler_case.cpp
  src/sphere_arm.cpp
  src/test_problems.cpp
  src/tree_checks.cpp
)
target_link_libraries(lesplan_testing PUBLIC lesplan::lesplan GTest::gtest)
