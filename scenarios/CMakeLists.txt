# The scenario runner: YAML scenarios, the run pipeline (a run folder, its
# log, units in processes), trials and shifts through it, reports.
find_package(yaml-cpp REQUIRED)
add_library(spatula_scenarios
  scenario.cc
  service_approach_check.cc
  scenario_values.cc
  scenario_schema.cc
  scenario_fields.cc
  expect_fields.cc
  expectations.cc
  junit.cc
  run_compare.cc
  run_compare_report.cc
  scenario_reference.cc
  location_forms.cc
  draws.cc
  runner.cc
  sweep.cc
  sweep_crossings.cc
  run_pool.cc
  run_folder.cc
  run_log.cc
  run_pipeline.cc
  shard.cc
  log_merge.cc
  run_merge.cc
  sweep_merge.cc
  slurm_jobs.cc
  process_pool.cc
  report.cc
  kitchen_map.cc
  service_runner.cc
  service_run.cc
  service_report.cc
  service_timeline.cc
  figures.cc
  json_file.cc
  record_compare.cc
  replay.cc
  html_report.cc
)
spatula_library(spatula_scenarios scenarios EXPORT_NAME scenarios)
target_link_libraries(spatula_scenarios
  PUBLIC spatula::trials nlohmann_json::nlohmann_json
  PRIVATE yaml-cpp fmt::fmt opencv_core opencv_imgproc opencv_imgcodecs)
