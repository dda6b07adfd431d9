# collision_bench: nanoseconds per state check and per edge check (Panda shelf, Baxter pillar).
find_package(benchmark REQUIRED)
add_executable(collision_bench collision_bench.cpp)
target_link_libraries(collision_bench PRIVATE lesplan::collision benchmark::benchmark)
lesplan_warnings(collision_bench)
# point_cloud_bench: PointCloudIndex sphere queries against brute force on the same cloud.
add_executable(point_cloud_bench point_cloud_bench.cpp)
target_link_libraries(point_cloud_bench PRIVATE lesplan::collision benchmark::benchmark)
lesplan_warnings(point_cloud_bench)
# collision_count: fixed work for instruction counts under callgrind (see the file's comment).
add_executable(collision_count collision_count.cpp)
target_link_libraries(collision_count PRIVATE lesplan::collision)
lesplan_warnings(collision_count)
