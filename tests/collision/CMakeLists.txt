lesplan_add_test(collision_robot_model_test
  SOURCES robot_model_test.cpp
  LIBS lesplan::robot)
lesplan_add_test(collision_conformance_test
  SOURCES collision_conformance_test.cpp
  LIBS lesplan::testing)
lesplan_add_test(collision_bullet_robot_test
  SOURCES bullet_robot_test.cpp
  LIBS lesplan::collision)
lesplan_add_test(collision_bullet_scene_test
  SOURCES bullet_scene_test.cpp
  LIBS lesplan::collision)
lesplan_add_test(collision_point_cloud_index_test
  SOURCES point_cloud_index_test.cpp
  LIBS lesplan::collision)
lesplan_add_test(collision_robot_planning_test
  SOURCES robot_planning_test.cpp
  LIBS lesplan::lesplan)
lesplan_add_test(collision_moveit_formats_test
  SOURCES moveit_formats_test.cpp srdf_chain_test.cpp
  LIBS lesplan::robot lesplan::collision)
target_compile_definitions(collision_moveit_formats_test PRIVATE
  LESPLAN_MOVEIT_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data/moveit")
lesplan_add_test(collision_sphere_test
  SOURCES sphere_collision_test.cpp
  LIBS lesplan::testing)
lesplan_add_test(collision_arm_path_validity_test
  SOURCES arm_path_validity_test.cpp
  LIBS lesplan::lesplan)
target_compile_definitions(collision_arm_path_validity_test PRIVATE
  LESPLAN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
