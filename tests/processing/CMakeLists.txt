lesplan_add_test(processing_test
  SOURCES processing_test.cpp planner_test.cpp refinement_test.cpp
    partial_shortcut_reference_test.cpp goal_end_test.cpp pipeline_options_test.cpp
  LIBS lesplan::lesplan lesplan::testing)

# Invariant fuzzing of the planner (random pipelines on random problems, the invariants after
# every iteration): 20000 iterations in the suite, 10^6 in the label `long`, which the default
# run leaves out (the presets exclude it): ctest --test-dir build/release -L long.
lesplan_add_test(invariant_fuzz_test
  SOURCES invariant_fuzz_test.cpp
  LIBS lesplan::lesplan lesplan::testing)
add_test(NAME invariant_fuzz.Long COMMAND invariant_fuzz_test
  --gtest_filter=InvariantFuzz.RandomPipelinesOnRandomProblemsKeepEveryInvariant)
set_tests_properties(invariant_fuzz.Long PROPERTIES LABELS long TIMEOUT 36000
  ENVIRONMENT "LESPLAN_INVARIANT_ITERATIONS=1000000;LESPLAN_INVARIANT_SEED=2")
