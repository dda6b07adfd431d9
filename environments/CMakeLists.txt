# lesplan::yaml (the YAML reader) first: lesplan::robot and lesplan::environments link it.
add_subdirectory(yaml)

lesplan_add_library(lesplan_environments environments
  src/register_environments.cpp
  src/potential_costmap.cpp
  src/potential_environments.cpp
  src/environment_file.cpp
)
# mvec: glibc's vector math (the AVX2 closed forms of the potential cost-map).
target_link_libraries(lesplan_environments PUBLIC lesplan::core PRIVATE lesplan::yaml mvec)
# Example environment files (loadEnvironmentFile / the command line's --env-file).
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/lesplan/environments)

add_subdirectory(robot)
target_link_libraries(lesplan_environments PUBLIC lesplan::robot)
