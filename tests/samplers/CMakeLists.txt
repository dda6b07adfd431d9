lesplan_add_test(samplers_test
  SOURCES informed_sampler_test.cpp
  LIBS lesplan::lesplan)
