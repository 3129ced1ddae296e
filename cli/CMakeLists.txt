add_executable(spatula
  main.cc
  options.cc
  model_command.cc
  plan_command.cc
  bench_command.cc
  bench_vision_command.cc
  export_go_to_command.cc
  library_command.cc
  render_command.cc
  detect_command.cc
  trial_command.cc
  run_command.cc
  replay_command.cc
  sweep_command.cc
  service_command.cc
  compare_command.cc
  merge_command.cc
  slurm_command.cc
  run_gates.cc
  figures_command.cc
  scenario_fields_command.cc
)
spatula_header_root(spatula PRIVATE cli)
target_link_libraries(spatula PRIVATE spatula::bench spatula::planner spatula::sim spatula::vision spatula::trials spatula::scenarios CLI11::CLI11 nlohmann_json::nlohmann_json fmt::fmt)
# Put the tool at the top of the build tree: build/<preset>/spatula.
set_target_properties(spatula PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
