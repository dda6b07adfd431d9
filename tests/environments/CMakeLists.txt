lesplan_add_test(environments_test
  SOURCES potential_costmap_test.cpp potential_environments_test.cpp environment_file_test.cpp
          yaml_reader_test.cpp
  LIBS lesplan::environments lesplan::yaml)
target_compile_definitions(environments_test PRIVATE
  LESPLAN_ENVIRONMENTS_DATA_DIR="${CMAKE_SOURCE_DIR}/environments/data")
