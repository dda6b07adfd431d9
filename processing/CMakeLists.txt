lesplan_add_library(lesplan_processing processing
  src/register_processing.cpp
  src/rrt_processing.cpp
  src/rrt_star_processing.cpp
  src/rrt_sharp_processing.cpp
)
target_link_libraries(lesplan_processing PUBLIC lesplan::core)
