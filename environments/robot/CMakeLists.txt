# lesplan::robot: URDF robot models (urdfdom; meshes read with assimp, package:// URIs
# resolved), scenes, point worlds, the MoveIt formats (SRDF with tinyxml2, planning scenes and
# motion-plan requests) and the environments built from YAML files (panda-shelf, baxter-pillar,
# boxes-2d, scene-file, moveit files and problems).
find_package(urdfdom REQUIRED)
find_package(console_bridge REQUIRED)  # urdfdom logs through it: parse errors are captured
find_package(tinyxml2 REQUIRED)
find_package(assimp REQUIRED)

lesplan_add_library(lesplan_robot robot
  src/robot_model.cpp
  src/inverse_kinematics.cpp
  src/pose_goal.cpp
  src/mesh_file.cpp
  src/package_resolver.cpp
  src/scene.cpp
  src/point_cloud_file.cpp
  src/allowed_collision_matrix.cpp
  src/srdf.cpp
  src/moveit_yaml.cpp
  src/multi_dof_joint_state.cpp
  src/moveit_scene.cpp
  src/moveit_scene_limits.cpp
  src/motion_plan_request.cpp
  src/joint_limits_file.cpp
  src/robot_world.cpp
  src/point_world.cpp
  src/register_robot_environments.cpp
  src/moveit_environment.cpp
  src/convex_hull.cpp
  src/sphere_model.cpp
  src/sphere_volume.cpp
  src/spherized_urdf.cpp
)
target_link_libraries(lesplan_robot
  PUBLIC lesplan::core Eigen3::Eigen
  PRIVATE urdfdom::urdfdom_model console_bridge::console_bridge tinyxml2::tinyxml2 lesplan::yaml
  ${CMAKE_DL_LIBS})
# assimp is loaded when the first mesh is read (mesh_file.cpp), by the soname built against: its
# headers only at build time.
target_include_directories(lesplan_robot SYSTEM PRIVATE
  $<TARGET_PROPERTY:assimp::assimp,INTERFACE_INCLUDE_DIRECTORIES>)
target_compile_definitions(lesplan_robot PRIVATE
  LESPLAN_ASSIMP_SONAME="$<TARGET_SONAME_FILE_NAME:assimp::assimp>")
target_compile_definitions(lesplan_robot PRIVATE
  LESPLAN_ROBOT_SOURCE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  LESPLAN_ROBOT_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/lesplan/robot")
install(DIRECTORY data/ DESTINATION ${CMAKE_INSTALL_DATADIR}/lesplan/robot)
