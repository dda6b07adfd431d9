add_library(lesplan_environments
  src/register_environments.cpp
  src/potential_costmap.cpp
  src/potential_environments.cpp
  src/environment_file.cpp
  src/yaml_reader.cpp
)
add_library(lesplan::environments ALIAS lesplan_environments)
set_target_properties(lesplan_environments PROPERTIES EXPORT_NAME environments OUTPUT_NAME lesplan_environments)
target_include_directories(lesplan_environments PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lesplan_environments PUBLIC lesplan::core PRIVATE yaml-cpp)
lesplan_warnings(lesplan_environments)
install(TARGETS lesplan_environments EXPORT lesplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# Example environment files (loadEnvironmentFile / the command line's --env-file).
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/lesplan/environments)

add_subdirectory(robot)
target_link_libraries(lesplan_environments PUBLIC lesplan::robot)
