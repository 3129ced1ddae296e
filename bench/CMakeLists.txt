# The planning benchmark behind `spatula bench` (bench/planning_bench.h):
# planner and common only.
add_library(spatula_bench planning_bench.cc)
spatula_library(spatula_bench bench EXPORT_NAME bench HEADERS planning_bench.h)
target_link_libraries(spatula_bench PUBLIC spatula::planner PRIVATE nlohmann_json::nlohmann_json)

# Micro-benchmarks of the planner's inner loops (Google Benchmark). Figures,
# never pass/fail: run ./build/release/bench/spatula_micro_bench.
if(SPATULA_BUILD_BENCH)
  find_package(benchmark QUIET)
  if(benchmark_FOUND)
    add_executable(spatula_micro_bench robot_model_bench.cc)
    target_link_libraries(spatula_micro_bench PRIVATE spatula::planner spatula::sim benchmark::benchmark_main)
  else()
    message(STATUS "Google Benchmark not found: no spatula_micro_bench (SPATULA_BUILD_BENCH)")
  endif()
endif()

# What preloading the GL driver saves each trial's process (sim/
# gl_driver_preload.h). Figures: run ./build/release/bench/gl_preload_bench.
add_executable(gl_preload_bench gl_preload_bench.cc)
target_link_libraries(gl_preload_bench PRIVATE spatula::sim)

# What the overhead camera's self-calibration against the markers costs a
# look. Figures: run ./build/release/bench/marker_calibration_bench.
add_executable(marker_calibration_bench marker_calibration_bench.cc)
target_link_libraries(marker_calibration_bench PRIVATE spatula::trials)
