# The closed loop: the only library that uses planner, sim and vision
# together (locate, plan, aim, track, judge, record).
add_library(spatula_trials
  trial_planner.cc
  planner_factory.cc
  believed_world.cc
  aimed_flip.cc
  collocation_planner.cc
  task_space_planner.cc
  planner_world.cc
  reachability.cc
  landing_aim.cc
  camera_locator.cc
  frame_saver.cc
  flip_trial.cc
  flip_placement.cc
  translate_trial.cc
  transfer_trial.cc
  trial_record.cc
  plots.cc
  realism.cc
  vision_bench.cc
  belief.cc
  service.cc
  service_task_plan.cc
  service_tickets.cc
  service_verdicts.cc
  shift_world.cc
  ticket_matching.cc
  tray_spots.cc
  service_scheduler.cc
  video_recorder.cc
  exact_schedule.cc
  swept_blade.cc
)
spatula_library(spatula_trials trials EXPORT_NAME trials)
target_link_libraries(spatula_trials
  PUBLIC spatula::planner spatula::taskspace spatula::sim spatula::common nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt opencv_core opencv_imgproc opencv_imgcodecs opencv_videoio)
# camera_locator.h hands the detector's options and results through.
target_link_libraries(spatula_trials PUBLIC spatula::vision spatula::vision_types)
