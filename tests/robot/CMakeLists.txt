# Robot descriptions as published: package:// resolution, meshes read with assimp, URDF load
# options and active/held joints, and the fixture package tests/data/lesplan_test_description
# planned through `lesplan plan --env-file` (the binary's path is compiled in).
lesplan_add_test(robot_description_test
  SOURCES package_resolver_test.cpp mesh_file_test.cpp robot_model_joints_test.cpp
          test_arm_test.cpp
  LIBS lesplan::lesplan)
target_compile_definitions(robot_description_test PRIVATE
  LESPLAN_CLI_PATH="$<TARGET_FILE:lesplan_cli>"
  LESPLAN_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data")
add_dependencies(robot_description_test lesplan_cli)

# Scene YAML: capsules and point clouds (inline, .xyz, ASCII and binary PLY) and their errors;
# the size caps of MoveIt scenes (src/moveit_scene_limits.h).
lesplan_add_test(robot_scene_test
  SOURCES scene_test.cpp
  LIBS lesplan::robot lesplan::yaml)
target_include_directories(robot_scene_test PRIVATE ${CMAKE_SOURCE_DIR}/environments/robot/src)

# SphereModel: covers of every primitive, the spherized URDF, the volumes and `lesplan spherize`
# (the internal convex hull of src/ is tested too).
lesplan_add_test(sphere_model_test
  SOURCES sphere_model_test.cpp
  LIBS lesplan::lesplan)
target_include_directories(sphere_model_test PRIVATE ${CMAKE_SOURCE_DIR}/environments/robot/src)
target_compile_definitions(sphere_model_test PRIVATE
  LESPLAN_CLI_PATH="$<TARGET_FILE:lesplan_cli>"
  LESPLAN_TEST_DATA_DIR="${CMAKE_SOURCE_DIR}/tests/data")
add_dependencies(sphere_model_test lesplan_cli)

# Kinematics of a link: the chain's pose against forward kinematics, the Jacobian against
# central differences, inverse kinematics against forward kinematics (Panda).
lesplan_add_test(robot_inverse_kinematics_test
  SOURCES inverse_kinematics_test.cpp
  LIBS lesplan::robot)

# Pose goals: MoveIt's position and orientation constraint decisions on hand-computed cases, and
# the goal region of the Panda hand sampled by inverse kinematics.
lesplan_add_test(robot_pose_goal_test
  SOURCES pose_goal_test.cpp
  LIBS lesplan::robot)
