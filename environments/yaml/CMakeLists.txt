# lesplan::yaml: the checked YAML reader of every file format (lesplan/environments/yaml_reader.h).
# The lowest of the environment libraries: lesplan::robot, lesplan::environments and the bench
# tools link it. yaml-cpp is public here (the reader takes YAML nodes) and reaches no further:
# the libraries above link lesplan::yaml privately.
lesplan_add_library(lesplan_yaml yaml src/yaml_reader.cpp)
target_link_libraries(lesplan_yaml PUBLIC lesplan::core yaml-cpp)
