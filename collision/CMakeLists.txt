# lesplan::collision: the collision backends none, bullet and cgal, and PointCloudIndex (sphere
# queries against a point cloud). Bullet and CGAL are PRIVATE dependencies, included only by
# their backend's .cpp file.
find_package(Bullet REQUIRED)
find_package(CGAL REQUIRED)

lesplan_add_library(lesplan_collision collision
  src/register_collision.cpp
  src/bullet_collision_checker.cpp
  src/bullet_shapes.cpp
  src/cgal_collision_checker.cpp
  src/convex_hull_planes.cpp
  src/sphere_collision_checker.cpp
  src/sphere_motion_rates.cpp
  src/sphere_motion_screen.cpp
  src/sphere_robot_data.cpp
  src/sphere_world_data.cpp
  src/sphere_kernel_scalar.cpp
  src/sphere_kernel_avx2.cpp
  src/point_cloud_index.cpp
)
# The AVX2 kernel is compiled for AVX2 and FMA and only called on CPUs that have both (checked at
# run time); everything else is built for the baseline instruction set.
set_source_files_properties(src/sphere_kernel_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
# Bullet's headers are third-party: system include (no project warnings from them).
set(LESPLAN_BULLET_INCLUDE_DIRS "")
foreach(dir ${BULLET_INCLUDE_DIRS})
  if(IS_ABSOLUTE "${dir}")
    list(APPEND LESPLAN_BULLET_INCLUDE_DIRS "${dir}")
  else()
    list(APPEND LESPLAN_BULLET_INCLUDE_DIRS "${BULLET_ROOT_DIR}/${dir}")
  endif()
endforeach()
target_include_directories(lesplan_collision SYSTEM PRIVATE ${LESPLAN_BULLET_INCLUDE_DIRS})
target_link_libraries(lesplan_collision
  PUBLIC lesplan::core lesplan::robot
  PRIVATE BulletCollision LinearMath CGAL::CGAL)

# Generates the allowed-collision matrix file of a robot (see allowed_collision_matrix.h).
add_executable(lesplan_robot_acm tools/robot_acm.cpp)
target_link_libraries(lesplan_robot_acm PRIVATE lesplan::collision)
lesplan_warnings(lesplan_robot_acm)

if(LESPLAN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
