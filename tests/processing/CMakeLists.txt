lesplan_add_test(processing_test
  SOURCES processing_test.cpp planner_test.cpp refinement_test.cpp
  LIBS lesplan::lesplan lesplan::testing)
