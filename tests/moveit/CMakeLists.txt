# MoveIt problems end to end: the same scene in MoveIt's and lesplan's formats (Bullet answers on
# random states), a moveit environment planned, a problem set through `lesplan bench`, start
# states that name URDF-fixed joints and a problem set with an invalid problem.
lesplan_add_test(moveit_problem_test
  SOURCES moveit_problem_test.cpp moveit_bench_test.cpp fixed_joints_test.cpp
    reproducible_plan_test.cpp moveit_files_cli_test.cpp base_pose_test.cpp
  LIBS lesplan_benchtools)
target_compile_definitions(moveit_problem_test PRIVATE
  LESPLAN_CLI_PATH="$<TARGET_FILE:lesplan_cli>"
  LESPLAN_MOVEIT_DATA="${CMAKE_SOURCE_DIR}/tests/data/moveit"
  LESPLAN_ROBOT_DATA_DIR="${CMAKE_SOURCE_DIR}/environments/robot/data")
target_include_directories(moveit_problem_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/tools)
add_dependencies(moveit_problem_test lesplan_cli)

# `lesplan generate-problems`: the shipped arm sets regenerate byte for byte and every problem
# needs planning; bad input fails with one line.
lesplan_add_test(problem_generator_test
  SOURCES problem_generator_test.cpp
  LIBS lesplan_benchtools)
target_compile_definitions(problem_generator_test PRIVATE
  LESPLAN_CLI_PATH="$<TARGET_FILE:lesplan_cli>"
  LESPLAN_MOVEIT_DATA="${CMAKE_SOURCE_DIR}/tests/data/moveit"
  LESPLAN_ROBOT_DATA_DIR="${CMAKE_SOURCE_DIR}/environments/robot/data")
target_include_directories(problem_generator_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/tools)
add_dependencies(problem_generator_test lesplan_cli)

# `lesplan plan --out` on a MoveIt Panda problem: the time-parameterised trajectory.yaml (limits,
# waypoints, planning frame, scaling from flags and request, joint_limits.yaml and its errors).
lesplan_add_test(trajectory_cli_test
  SOURCES trajectory_cli_test.cpp
  LIBS lesplan_benchtools yaml-cpp nlohmann_json::nlohmann_json)
target_compile_definitions(trajectory_cli_test PRIVATE
  LESPLAN_CLI_PATH="$<TARGET_FILE:lesplan_cli>"
  LESPLAN_MOVEIT_DATA="${CMAKE_SOURCE_DIR}/tests/data/moveit"
  LESPLAN_ROBOT_DATA_DIR="${CMAKE_SOURCE_DIR}/environments/robot/data")
target_include_directories(trajectory_cli_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/tools)
add_dependencies(trajectory_cli_test lesplan_cli)
# Pose goals of MoveIt requests planned through `lesplan plan` (connect, lean-connect, extend),
# the reached state checked against the constraints; bad constraints exit 2.
lesplan_add_test(moveit_pose_goal_test
  SOURCES pose_goal_cli_test.cpp
  LIBS lesplan::robot)
target_compile_definitions(moveit_pose_goal_test PRIVATE
  LESPLAN_CLI_PATH="$<TARGET_FILE:lesplan_cli>"
  LESPLAN_MOVEIT_DATA="${CMAKE_SOURCE_DIR}/tests/data/moveit"
  LESPLAN_ROBOT_DATA_DIR="${CMAKE_SOURCE_DIR}/environments/robot/data")
add_dependencies(moveit_pose_goal_test lesplan_cli)
