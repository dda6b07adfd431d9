add_library(lesplan_processing
  src/register_processing.cpp
  src/rrt_star_processing.cpp
  src/rrt_sharp_processing.cpp
)
add_library(lesplan::processing ALIAS lesplan_processing)
set_target_properties(lesplan_processing PROPERTIES EXPORT_NAME processing OUTPUT_NAME lesplan_processing)
target_include_directories(lesplan_processing PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lesplan_processing PUBLIC lesplan::core)
lesplan_warnings(lesplan_processing)
install(TARGETS lesplan_processing EXPORT lesplanTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
