# Tests of the OMPL comparison backend (only with LESPLAN_WITH_OMPL=ON).
lesplan_add_test(ompl_test
  SOURCES ompl_adapter_test.cpp ompl_runner_test.cpp
  LIBS lesplan::ompl)
