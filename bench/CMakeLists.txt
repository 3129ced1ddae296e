find_package(benchmark REQUIRED)
# Micro-benchmarks of the planner's inner loops (Google Benchmark). Figures,
# never pass/fail: run ./build/release/bench/spatula_micro_bench.
add_executable(spatula_micro_bench robot_model_bench.cc)
target_link_libraries(spatula_micro_bench PRIVATE spatula::planner spatula::sim benchmark::benchmark_main)
