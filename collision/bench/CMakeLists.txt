# collision_bench: nanoseconds per state check and per edge check (Panda shelf, Baxter pillar).
find_package(benchmark REQUIRED)
add_executable(collision_bench collision_bench.cpp)
target_link_libraries(collision_bench PRIVATE lesplan::collision benchmark::benchmark)
lesplan_warnings(collision_bench)
