find_package(benchmark REQUIRED)
# Micro-benchmarks of the planner's hot path; see BENCHMARKS.md for how to run and read them.
add_executable(lesplan_bench planner_bench.cpp)
target_link_libraries(lesplan_bench PRIVATE lesplan::lesplan benchmark::benchmark)
lesplan_warnings(lesplan_bench)

# Heap allocations per iteration in steady state (see BENCHMARKS.md).
add_executable(lesplan_allocation_count allocation_count.cpp)
target_link_libraries(lesplan_allocation_count PRIVATE lesplan::lesplan)

# Per-sample and per-iteration cost of the samplers on potential-6d (see BENCHMARKS.md).
#   cmake --build <build> --target sampler_bench && <build>/tools/bench/sampler_bench
add_executable(sampler_bench sampler_bench.cpp)
target_link_libraries(sampler_bench PRIVATE lesplan::lesplan benchmark::benchmark)
lesplan_warnings(sampler_bench)

# The time to a first solution on MoveIt problem sets, in one process (see BENCHMARKS.md).
add_executable(first_solution_profile first_solution_profile.cpp)
target_link_libraries(first_solution_profile PRIVATE lesplan::lesplan)
lesplan_warnings(first_solution_profile)

# Inverse kinematics of the Panda hand: median time per solve (see BENCHMARKS.md).
#   cmake --build <build> --target ik_bench && <build>/tools/bench/ik_bench
add_executable(ik_bench ik_bench.cpp)
target_link_libraries(ik_bench PRIVATE lesplan::robot benchmark::benchmark)
lesplan_warnings(ik_bench)
