find_package(benchmark REQUIRED)
# Per-sample and per-iteration cost of the samplers on potential-6d (see the lead's BENCHMARKS.md).
#   cmake --build <build> --target sampler_bench && <build>/samplers/bench/sampler_bench
add_executable(sampler_bench sampler_bench.cpp)
target_link_libraries(sampler_bench PRIVATE lesplan::lesplan benchmark::benchmark)
lesplan_warnings(sampler_bench)
