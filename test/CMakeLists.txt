find_package(GTest REQUIRED)
include(GoogleTest)

add_library(spatula_test_support INTERFACE)
# The suites' own helpers ("test/support/...", "test/test_models.h").
spatula_header_root(spatula_test_support INTERFACE test)
target_link_libraries(spatula_test_support INTERFACE GTest::gtest GTest::gtest_main GTest::gmock)

# Sanitizer builds: LeakSanitizer and Mesa. Mesa unloads its DRI driver at
# eglTerminate, and the driver's once-per-process allocations are then
# reported from frames with no module name (test/lsan.supp cannot name
# them). Test binaries keep the driver loaded (test/support/
# keep_gl_driver_loaded.cc); the spatula binary's GL tests, which cannot, run
# without leak checking (SPATULA_GL_CLI_TESTS below).
set(SPATULA_SANITIZED OFF)
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
  set(SPATULA_SANITIZED ON)
  find_file(SPATULA_DRI_DRIVER swrast_dri.so
            PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/dri /usr/lib64/dri /usr/lib/dri NO_DEFAULT_PATH)
  if(SPATULA_DRI_DRIVER)
    target_sources(spatula_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support/keep_gl_driver_loaded.cc)
    target_compile_definitions(spatula_test_support INTERFACE SPATULA_DRI_DRIVER="${SPATULA_DRI_DRIVER}")
    target_link_libraries(spatula_test_support INTERFACE ${CMAKE_DL_LIBS})
  endif()
endif()

# spatula_test(NAME SOURCES... LABELS ... LIBS ...): one GoogleTest binary,
# each TEST registered with ctest and labelled (with several labels, the
# binary is one ctest test).
function(spatula_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LABELS;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE spatula_test_support ${ARG_LIBS})
  list(LENGTH ARG_LABELS num_labels)
  if(num_labels GREATER 1)
    # gtest_discover_tests writes its properties into a generated script that
    # keeps only the first label of a list; a binary with several labels is
    # one ctest test instead.
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}")
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

spatula_test(common_stats_test
  SOURCES common/stats_test.cc
  LABELS unit LIBS spatula::common)
spatula_test(common_proportion_test
  SOURCES common/proportion_test.cc
  LABELS unit LIBS spatula::common)
spatula_test(common_quantities_test
  SOURCES common/quantities_test.cc
  LABELS unit LIBS spatula::common)
spatula_test(common_subprocess_test
  SOURCES common/subprocess_test.cc
  LABELS unit LIBS spatula::common)
spatula_test(common_csv_test
  SOURCES common/csv_test.cc
  LABELS unit LIBS spatula::common)
spatula_test(common_markdown_table_test
  SOURCES common/markdown_table_test.cc
  LABELS unit LIBS spatula::common)
spatula_test(common_exact_tests_test
  SOURCES common/exact_tests_test.cc
  LABELS unit LIBS spatula::common)
spatula_test(common_xml_text_test
  SOURCES common/xml_text_test.cc
  LABELS unit LIBS spatula::common)
spatula_test(common_utf8_test
  SOURCES common/utf8_test.cc
  LABELS unit LIBS spatula::common nlohmann_json::nlohmann_json)
spatula_test(planner_robot_model_test
  SOURCES planner/robot_model_test.cc
  LABELS unit LIBS spatula::planner spatula::sim spatula::trials)
spatula_test(planner_friction_cone_test
  SOURCES planner/friction_cone_test.cc
  LABELS unit LIBS spatula::planner)
spatula_test(planner_reverse_ad_test
  SOURCES planner/reverse_ad_test.cc
  LABELS unit LIBS spatula::planner)
spatula_test(planner_hessian_tape_test
  SOURCES planner/hessian_tape_test.cc
  LABELS unit LIBS spatula::planner spatula::sim spatula::trials)
spatula_test(planner_jet2_test
  SOURCES planner/jet2_test.cc
  LABELS unit LIBS spatula::planner)
spatula_test(planner_blas_threads_test
  SOURCES planner/blas_threads_test.cc
  LABELS unit LIBS spatula::planner)
spatula_test(planner_bezier_test
  SOURCES planner/bezier_test.cc
  LABELS unit LIBS spatula::planner)
spatula_test(planner_segment_nlp_test
  SOURCES planner/segment_nlp_test.cc
  LABELS unit LIBS spatula::planner spatula::sim spatula::trials)
spatula_test(planner_condensed_nlp_test
  SOURCES planner/condensed_nlp_test.cc
  LABELS unit LIBS spatula::planner spatula::sim spatula::trials)
spatula_test(planner_dense_kkt_test
  SOURCES planner/dense_kkt_test.cc
  LABELS unit LIBS spatula::planner spatula::sim spatula::trials)
spatula_test(planner_ipopt_clock_test
  SOURCES planner/ipopt_clock_test.cc
  LABELS unit LIBS spatula::planner PkgConfig::IPOPT)
spatula_test(planner_burger_flight_test
  SOURCES planner/burger_flight_test.cc
  LABELS unit LIBS spatula::planner spatula::sim spatula::trials)
spatula_test(planner_plan_io_test
  SOURCES planner/plan_io_test.cc
  LABELS unit LIBS spatula::planner nlohmann_json::nlohmann_json)
spatula_test(planner_motion_metrics_test
  SOURCES planner/motion_metrics_test.cc
  LABELS unit LIBS spatula::planner spatula::sim spatula::trials)
spatula_test(planner_withdraw_test
  SOURCES planner/withdraw_test.cc
  LABELS integration LIBS spatula::planner spatula::sim spatula::trials)
spatula_test(planner_natural_motion_test
  SOURCES planner/natural_motion_test.cc
  LABELS integration LIBS spatula::planner spatula::sim spatula::trials)
spatula_test(planner_warm_start_test
  SOURCES planner/warm_start_test.cc
  LABELS integration LIBS spatula::planner spatula::sim spatula::trials)
spatula_test(planner_plan_verification_test
  SOURCES planner/plan_verification_test.cc
  LABELS "integration;slow" LIBS spatula::planner spatula::sim spatula::trials)
spatula_test(sim_model_loader_test
  SOURCES sim/model_loader_test.cc
  LABELS unit LIBS spatula::sim)
spatula_test(sim_renderer_test
  SOURCES sim/renderer_test.cc
  LABELS integration LIBS spatula::sim opencv_imgcodecs)
spatula_test(sim_gl_driver_preload_test
  SOURCES sim/gl_driver_preload_test.cc
  LABELS integration LIBS spatula::sim ${CMAKE_DL_LIBS})
spatula_test(sim_trajectory_test
  SOURCES sim/trajectory_test.cc
  LABELS unit LIBS spatula::sim)
spatula_test(sim_tracker_test
  SOURCES sim/tracker_test.cc
  LABELS integration LIBS spatula::sim)
spatula_test(sim_servo_controller_test
  SOURCES sim/servo_controller_test.cc
  LABELS integration LIBS spatula::sim)
spatula_test(sim_judges_test
  SOURCES sim/judges_test.cc
  LABELS integration LIBS spatula::sim)
spatula_test(sim_perturbation_test
  SOURCES sim/perturbation_test.cc
  LABELS unit LIBS spatula::sim)
spatula_test(trials_flip_trial_test
  SOURCES trials/flip_trial_test.cc
  LABELS integration LIBS spatula::trials)
spatula_test(trials_planner_world_test
  SOURCES trials/planner_world_test.cc
  LABELS unit LIBS spatula::trials)
spatula_test(trials_landing_aim_test
  SOURCES trials/landing_aim_test.cc
  LABELS integration LIBS spatula::trials)
spatula_test(trials_belief_test
  SOURCES trials/belief_test.cc
  LABELS integration LIBS spatula::trials)
spatula_test(trials_latency_test
  SOURCES trials/latency_test.cc
  LABELS "integration;slow" LIBS spatula::trials)
spatula_test(trials_realism_test
  SOURCES trials/realism_test.cc
  LABELS unit LIBS spatula::trials)
spatula_test(trials_vision_bench_test
  SOURCES trials/vision_bench_test.cc
  LABELS integration LIBS spatula::trials)
spatula_test(trials_flip_placement_test
  SOURCES trials/flip_placement_test.cc
  LABELS unit LIBS spatula::trials)
spatula_test(trials_reachability_test
  SOURCES trials/reachability_test.cc
  LABELS unit LIBS spatula::trials)
spatula_test(trials_service_scheduler_test
  SOURCES trials/service_scheduler_test.cc
  LABELS unit LIBS spatula::trials)
spatula_test(trials_exact_schedule_test
  SOURCES trials/exact_schedule_test.cc
  LABELS unit LIBS spatula::trials)
spatula_test(trials_swept_blade_test
  SOURCES trials/swept_blade_test.cc
  LABELS unit LIBS spatula::trials)
spatula_test(trials_service_test
  SOURCES trials/service_test.cc
  LABELS integration LIBS spatula::trials)
spatula_test(trials_service_verdicts_test
  SOURCES trials/service_verdicts_test.cc
  LABELS unit LIBS spatula::trials)
spatula_test(trials_service_options_test
  SOURCES trials/service_options_test.cc
  LABELS unit LIBS spatula::trials)
spatula_test(trials_service_tickets_test
  SOURCES trials/service_tickets_test.cc
  LABELS unit LIBS spatula::trials)
spatula_test(trials_ticket_matching_test
  SOURCES trials/ticket_matching_test.cc
  LABELS unit LIBS spatula::trials)
spatula_test(trials_tray_spots_test
  SOURCES trials/tray_spots_test.cc
  LABELS unit LIBS spatula::trials)
spatula_test(trials_shift_world_test
  SOURCES trials/shift_world_test.cc
  LABELS integration LIBS spatula::trials)
spatula_test(trials_planner_factory_test
  SOURCES trials/planner_factory_test.cc
  LABELS integration LIBS spatula::trials)
spatula_test(sim_service_kitchen_test
  SOURCES sim/service_kitchen_test.cc
  LABELS unit LIBS spatula::sim)
spatula_test(trials_translate_trial_test
  SOURCES trials/translate_trial_test.cc
  LABELS integration LIBS spatula::trials)
spatula_test(trials_transfer_trial_test
  SOURCES trials/transfer_trial_test.cc
  LABELS "integration;slow" LIBS spatula::trials)
spatula_test(vision_camera_model_test
  SOURCES vision/camera_model_test.cc
  LABELS unit LIBS spatula::vision_types)
spatula_test(vision_sensor_noise_test
  SOURCES vision/sensor_noise_test.cc
  LABELS unit LIBS spatula::vision_types)
spatula_test(vision_burger_detector_unit_test
  SOURCES vision/burger_detector_unit_test.cc
  LABELS unit LIBS spatula::vision opencv_imgproc)
spatula_test(vision_calibration_markers_test
  SOURCES vision/calibration_markers_test.cc
  LABELS unit LIBS spatula::vision spatula::sim opencv_imgproc opencv_imgcodecs)
spatula_test(vision_burger_detector_test
  SOURCES vision/burger_detector_test.cc
  LABELS integration LIBS spatula::vision spatula::sim)

# The command-line tool, as a user runs it.
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh)
add_test(NAME cli.model_missing_file
  COMMAND bash ${expect} 2 "no such file" $<TARGET_FILE:spatula> model --model no/such/world.xml)
add_test(NAME cli.model_not_a_kitchen
  COMMAND bash ${expect} 2 "missing or wrong" $<TARGET_FILE:spatula> model
          --model ${CMAKE_CURRENT_SOURCE_DIR}/cli/empty_world.xml)
set_tests_properties(cli.model_missing_file cli.model_not_a_kitchen PROPERTIES LABELS unit)
# Shards and the cluster, as a user meets them: a bad --shard, a merge of
# no shards, and spatula slurm --dry-run quoting a path a shell would split.
add_test(NAME cli.shard_out_of_range
  COMMAND bash ${expect} 2 "--shard '4/4': expected I/N with N in [1, 1000000] and I in [0, N-1]"
          $<TARGET_FILE:spatula> run ${PROJECT_SOURCE_DIR}/scenarios/smoke.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/cli_shard --shard 4/4)
add_test(NAME cli.merge_refuses_a_folder_that_is_no_shard
  COMMAND bash ${expect} 2 "not a run's shard folder"
          $<TARGET_FILE:spatula> merge ${CMAKE_CURRENT_BINARY_DIR}/cli_merge_out ${CMAKE_CURRENT_BINARY_DIR}/no_such_shard)
add_test(NAME cli.slurm_dry_run_quotes_paths
  COMMAND bash ${expect} 0 "OUT='${CMAKE_CURRENT_BINARY_DIR}/it'\\''s a run'"
          $<TARGET_FILE:spatula> slurm ${PROJECT_SOURCE_DIR}/scenarios/smoke.yaml --out "${CMAKE_CURRENT_BINARY_DIR}/it's a run"
          --tasks 4 --dry-run)
add_test(NAME cli.slurm_bad_tasks
  COMMAND bash ${expect} 2 "--tasks"
          $<TARGET_FILE:spatula> slurm ${PROJECT_SOURCE_DIR}/scenarios/smoke.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/cli_slurm --tasks 0)
set_tests_properties(cli.shard_out_of_range cli.merge_refuses_a_folder_that_is_no_shard cli.slurm_dry_run_quotes_paths
                     cli.slurm_bad_tasks PROPERTIES LABELS unit)
add_test(NAME cli.render_burger_off_the_grill
  COMMAND bash ${expect} 2 "outside the grill" $<TARGET_FILE:spatula> render --burger 1.9,0
          --out ${CMAKE_CURRENT_BINARY_DIR}/cli_render.png)
add_test(NAME cli.render_writes_png
  COMMAND bash ${expect} 0 "wrote" $<TARGET_FILE:spatula> render --burger 0.8,-0.3
          --out ${CMAKE_CURRENT_BINARY_DIR}/cli_render.png)
add_test(NAME cli.detect_finds_the_burger
  COMMAND bash ${expect} 0 "found 1 burger" $<TARGET_FILE:spatula> detect --park
          --burger 0.7,-0.2 --overlay ${CMAKE_CURRENT_BINARY_DIR}/cli_detect.png)
# No EGL vendor (libglvnd finds none): a clear message and exit 1, no crash.
add_test(NAME cli.render_without_egl_fails_cleanly
  COMMAND ${CMAKE_COMMAND} -E env __EGL_VENDOR_LIBRARY_FILENAMES=/nonexistent.json
          bash ${expect} 1 "no headless OpenGL context" $<TARGET_FILE:spatula> render
          --out ${CMAKE_CURRENT_BINARY_DIR}/cli_render.png)
set_tests_properties(cli.render_burger_off_the_grill cli.render_without_egl_fails_cleanly
  PROPERTIES LABELS unit)
add_test(NAME cli.trial_burger_off_the_grill
  COMMAND bash ${expect} 2 "x = 1.9 m is outside the grill" $<TARGET_FILE:spatula> trial --burger 1.9,0,0.072)
add_test(NAME cli.trial_burger_not_a_number
  COMMAND bash ${expect} 2 "y = nan is not a finite number" $<TARGET_FILE:spatula> trial --burger 0.75,nan,0.072)
add_test(NAME cli.trial_negative_friction
  COMMAND bash ${expect} 2 "--blade-friction: blade_friction = -1 is out of range [0.05, 2]" $<TARGET_FILE:spatula> trial
          --burger 0.75,0,0.072 --blade-friction -1)
add_test(NAME cli.trial_bad_flip_contact_fraction
  COMMAND bash ${expect} 2 "--flip-contact-fraction: flip_contact_fraction = 2 is out of range [0.3, 1]" $<TARGET_FILE:spatula> trial
          --burger 0.75,0,0.072 --flip-contact-fraction 2)
# The same value, the same range and message as the scenario parser and the
# libraries (cli.run_rejects_friction, ValidatedQuantitiesTest).
add_test(NAME cli.trial_blade_friction_out_of_range
  COMMAND bash ${expect} 2 "--blade-friction: blade_friction = 5 is out of range [0.05, 2]" $<TARGET_FILE:spatula>
          trial --burger 0.75,0,0.072 --blade-friction 5)
add_test(NAME cli.trial_burger_not_three_numbers
  COMMAND bash ${expect} 2 "--burger" $<TARGET_FILE:spatula> trial --burger 0.75,0)
set_tests_properties(cli.trial_burger_off_the_grill cli.trial_burger_not_a_number cli.trial_negative_friction
  cli.trial_bad_flip_contact_fraction cli.trial_blade_friction_out_of_range cli.trial_burger_not_three_numbers
  PROPERTIES LABELS unit)
set_tests_properties(cli.render_writes_png cli.detect_finds_the_burger PROPERTIES
  LABELS integration)
add_test(NAME cli.plan_burger_off_the_grill
  COMMAND bash ${expect} 2 "burger location x = 1.9 m is outside the grill" $<TARGET_FILE:spatula> plan
          --behavior flip --burger 1.9,0,0.072 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_plan.json)
add_test(NAME cli.plan_burger_not_a_number
  COMMAND bash ${expect} 2 "x = nan is not a finite number" $<TARGET_FILE:spatula> plan
          --behavior flip --burger nan,0,0.072 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_plan.json)
add_test(NAME cli.plan_unknown_behavior
  COMMAND bash ${expect} 2 "is not one of flip, translate" $<TARGET_FILE:spatula> plan
          --behavior juggle --out ${CMAKE_CURRENT_BINARY_DIR}/cli_plan.json)
# Planners by name: an unknown kind exits 2 naming the registered ones, on
# every command that takes --planner; the task-space planner plans a flip.
add_test(NAME cli.plan_unknown_planner
  COMMAND bash ${expect} 2 "--planner magic is not registered (registered: collocation, task_space)"
          $<TARGET_FILE:spatula> plan --planner magic --burger 0.75,0,0.073 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_plan_magic.json)
add_test(NAME cli.trial_unknown_planner
  COMMAND bash ${expect} 2 "--planner magic is not registered (registered: collocation, task_space)"
          $<TARGET_FILE:spatula> trial --planner magic --burger 0.75,0,0.073)
add_test(NAME cli.bench_unknown_planner
  COMMAND bash ${expect} 2 "--planner magic is not registered (registered: collocation, task_space)"
          $<TARGET_FILE:spatula> bench --planner magic --quick --out ${CMAKE_CURRENT_BINARY_DIR}/cli_bench_magic.json)
add_test(NAME cli.plan_task_space_writes_plan
  COMMAND bash ${expect} 0 "flip plan (task_space planner" $<TARGET_FILE:spatula> plan --planner task_space
          --burger 0.75,0,0.073 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_plan_task_space.json)
set_tests_properties(cli.plan_unknown_planner cli.trial_unknown_planner cli.bench_unknown_planner
  cli.plan_task_space_writes_plan PROPERTIES LABELS unit)
add_test(NAME cli.plan_translate_writes_plan
  COMMAND bash ${expect} 0 "wrote" $<TARGET_FILE:spatula> plan --behavior translate
          --from 0.65,-0.30,0.122 --to 0.80,-0.10,0.122 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_plan.json)
add_test(NAME cli.plan_bad_ipopt_option
  COMMAND bash ${expect} 2 "--ipopt: Ipopt option mu_init = '0' is not valid; allowed: a number > 0"
          $<TARGET_FILE:spatula> plan --behavior flip --burger 0.75,0,0.072 --ipopt mu_init=0
          --out ${CMAKE_CURRENT_BINARY_DIR}/cli_plan_bad_ipopt.json)
add_test(NAME cli.plan_flip_height_cap_too_low
  COMMAND bash ${expect} 2 "--flip-max-height: flip_max_height_m = 0.1 m is out of range [0.15, 1] m (or infinite: no cap)" $<TARGET_FILE:spatula> plan
          --behavior flip --burger 0.75,0,0.072 --flip-max-height 0.1
          --out ${CMAKE_CURRENT_BINARY_DIR}/cli_plan_low_cap.json)
add_test(NAME cli.plan_mu_out_of_range
  COMMAND bash ${expect} 2 "--mu: blade_friction = 5 is out of range [0.05, 2]" $<TARGET_FILE:spatula> plan
          --behavior flip --burger 0.75,0,0.072 --mu 5 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_plan_mu.json)
add_test(NAME cli.plan_too_many_nodes
  COMMAND bash ${expect} 2 "--nodes: num_nodes = 99999 is out of range [5, 61]" $<TARGET_FILE:spatula> plan
          --behavior flip --burger 0.75,0,0.072 --nodes 99999 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_plan_nodes.json)
add_test(NAME cli.plan_even_nodes
  COMMAND bash ${expect} 2 "--nodes: num_nodes = 22 is not odd; allowed: odd integers in [5, 61]"
          $<TARGET_FILE:spatula> plan --behavior flip --burger 0.75,0,0.072 --nodes 22
          --out ${CMAKE_CURRENT_BINARY_DIR}/cli_plan_nodes.json)
add_test(NAME cli.plan_from_not_a_point
  COMMAND bash ${expect} 2 "--from" $<TARGET_FILE:spatula> plan --behavior translate --from 0.65,inf,0.122
          --to 0.80,-0.10,0.122 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_plan_from.json)
set_tests_properties(cli.plan_mu_out_of_range cli.plan_too_many_nodes cli.plan_even_nodes cli.plan_from_not_a_point
  PROPERTIES LABELS unit)
add_test(NAME cli.bench_quick_writes_its_figures
  COMMAND bash -c "$<TARGET_FILE:spatula> bench --quick --ipopt tol=1e-6 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_bench.json && \
    python3 -c \"import json, sys; d = json.load(open(sys.argv[1])); \
      assert d['pickup_and_flip']['runs'] == 2 and d['pickup_and_flip']['converged'] == 2, d['pickup_and_flip']; \
      assert all(d['segments'][s]['runs'] == 2 for s in ['go_to', 'scoop', 'pickup', 'flip', 'turn_back']); \
      assert d['translate']['runs'] == 1 and d['pickup_and_flip']['solve_time_s']['median'] > 0; \
      assert d['options']['ipopt'] == {'tol': '1e-6'}, d['options']\" ${CMAKE_CURRENT_BINARY_DIR}/cli_bench.json")
set_tests_properties(cli.bench_quick_writes_its_figures PROPERTIES LABELS integration)
add_test(NAME cli.bench_bad_ipopt_option
  COMMAND bash ${expect} 2 "--ipopt 'tol' must be NAME=VALUE" $<TARGET_FILE:spatula> bench --ipopt tol
          --out ${CMAKE_CURRENT_BINARY_DIR}/cli_bench_bad_ipopt.json)
set_tests_properties(cli.plan_burger_off_the_grill cli.plan_burger_not_a_number cli.plan_unknown_behavior
  cli.plan_bad_ipopt_option cli.plan_flip_height_cap_too_low cli.bench_bad_ipopt_option PROPERTIES LABELS unit)
set_tests_properties(cli.plan_translate_writes_plan PROPERTIES LABELS integration)
# The plan library end to end: build, check, warm and cold plans, a bad file.
add_test(NAME cli.plan_library_builds_checks_and_warms
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/plan_library.sh $<TARGET_FILE:spatula>
          ${CMAKE_CURRENT_BINARY_DIR}/cli_plan_library
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.plan_library_builds_checks_and_warms PROPERTIES LABELS integration)
# The go_to NLP export bench/casadi_go_to.py reads (which needs CasADi; this does not).
add_test(NAME cli.export_go_to_writes_the_nlp
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/export_go_to_json.sh $<TARGET_FILE:spatula>
          ${CMAKE_CURRENT_BINARY_DIR}/cli_export_go_to)
set_tests_properties(cli.export_go_to_writes_the_nlp PROPERTIES LABELS integration
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
add_test(NAME cli.export_go_to_burger_off_the_grill
  COMMAND bash ${expect} 2 "--burger: burger location x = 1.9 m is outside the grill" $<TARGET_FILE:spatula>
          export-go-to --burger 1.9,0,0.072 --out ${CMAKE_CURRENT_BINARY_DIR}/cli_export_go_to_bad.json)
set_tests_properties(cli.export_go_to_burger_off_the_grill PROPERTIES LABELS unit)
# Whatever a command did not expect is a message and exit 1, not an abort.
add_test(NAME cli.plan_with_a_model_path_that_is_not_utf8_does_not_abort
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/plan_odd_model_path.sh $<TARGET_FILE:spatula>
          ${PROJECT_SOURCE_DIR}/sim/models ${CMAKE_CURRENT_BINARY_DIR}/cli_plan_odd_model_path)
set_tests_properties(cli.plan_with_a_model_path_that_is_not_utf8_does_not_abort PROPERTIES LABELS integration)
# The vision benchmark: its table and JSON on a few images.
add_test(NAME cli.bench_vision_writes_its_figures
  COMMAND bash -c "$<TARGET_FILE:spatula> bench-vision --images 12 --out ${CMAKE_CURRENT_BINARY_DIR}/bench_vision.json \
                   | grep -q 'patties found within 5 mm' && grep -q '\"detection_rate\"' ${CMAKE_CURRENT_BINARY_DIR}/bench_vision.json \
                   && grep -q '\"position_error_mm\"' ${CMAKE_CURRENT_BINARY_DIR}/bench_vision.json")
set_tests_properties(cli.bench_vision_writes_its_figures PROPERTIES LABELS integration)
add_test(NAME cli.bench_vision_refuses_tuning_seeds
  COMMAND bash ${expect} 2 "tuned the detector" $<TARGET_FILE:spatula> bench-vision --images 3 --seed 7)
set_tests_properties(cli.bench_vision_refuses_tuning_seeds PROPERTIES LABELS unit)
# The closed loop with the camera: render, detect, plan from the detection, track, judge.
add_test(NAME cli.trial_plans_from_the_camera
  COMMAND bash ${expect} 0 "vision: found 1 burger; self-calibrated against 4 markers" $<TARGET_FILE:spatula> trial
          --burger 0.75,0,0.073 --realism ideal --save-frames ${CMAKE_CURRENT_BINARY_DIR}/trial_frames
          --json ${CMAKE_CURRENT_BINARY_DIR}/trial.json)
set_tests_properties(cli.trial_plans_from_the_camera PROPERTIES LABELS integration FIXTURES_SETUP trial_frames)
# --save-frames: the detection overlay and both cameras at every sub-behaviour boundary.
set(frames ${CMAKE_CURRENT_BINARY_DIR}/trial_frames)
add_test(NAME cli.trial_saves_boundary_frames
  COMMAND bash -c "for f in detection 00_after_go_to_side 01_after_scoop_side 02_after_pickup_overhead \
                   03_after_flip_side 04_after_turn_back_overhead; do test -s ${frames}/$f.png || \
                   { echo missing ${frames}/$f.png; exit 1; }; done")
set_tests_properties(cli.trial_saves_boundary_frames PROPERTIES LABELS integration FIXTURES_REQUIRED trial_frames)

# The scenario runner (issue: scenario runner).
spatula_test(scenarios_scenario_test
  SOURCES scenarios/scenario_test.cc
  LABELS unit LIBS spatula::scenarios)
spatula_test(scenarios_process_pool_test
  SOURCES scenarios/process_pool_test.cc
  LABELS unit LIBS spatula::scenarios)
spatula_test(scenarios_run_pipeline_test
  SOURCES scenarios/run_pipeline_test.cc
  LABELS unit LIBS spatula::scenarios)
spatula_test(scenarios_shard_test
  SOURCES scenarios/shard_test.cc
  LABELS unit LIBS spatula::scenarios)
spatula_test(scenarios_log_merge_test
  SOURCES scenarios/log_merge_test.cc
  LABELS unit LIBS spatula::scenarios)
spatula_test(scenarios_slurm_jobs_test
  SOURCES scenarios/slurm_jobs_test.cc
  LABELS unit LIBS spatula::scenarios)
spatula_test(scenarios_run_merge_test
  SOURCES scenarios/run_merge_test.cc
  LABELS integration LIBS spatula::scenarios)
spatula_test(scenarios_draws_test
  SOURCES scenarios/draws_test.cc
  LABELS unit LIBS spatula::scenarios)
spatula_test(scenarios_report_test
  SOURCES scenarios/report_test.cc
  LABELS unit LIBS spatula::scenarios)
spatula_test(scenarios_location_forms_test
  SOURCES scenarios/location_forms_test.cc
  LABELS unit LIBS spatula::scenarios)
spatula_test(scenarios_expectations_test
  SOURCES scenarios/expectations_test.cc
  LABELS unit LIBS spatula::scenarios)
spatula_test(scenarios_run_compare_test
  SOURCES scenarios/run_compare_test.cc
  LABELS unit LIBS spatula::scenarios)
spatula_test(scenarios_junit_test
  SOURCES scenarios/junit_test.cc
  LABELS unit LIBS spatula::scenarios)
spatula_test(scenarios_scenario_schema_test
  SOURCES scenarios/scenario_schema_test.cc
  LABELS unit LIBS spatula::scenarios)
spatula_test(scenarios_scenario_fuzz_test
  SOURCES scenarios/scenario_fuzz_test.cc
  LABELS unit LIBS spatula::scenarios)
spatula_test(scenarios_service_runner_test
  SOURCES scenarios/service_runner_test.cc
  LABELS unit LIBS spatula::scenarios opencv_core opencv_imgcodecs)
spatula_test(scenarios_frames_invariance_test
  SOURCES scenarios/frames_invariance_test.cc
  LABELS integration LIBS spatula::scenarios opencv_core opencv_videoio)
spatula_test(scenarios_record_compare_test
  SOURCES scenarios/record_compare_test.cc
  LABELS unit LIBS spatula::scenarios)
spatula_test(scenarios_replay_test
  SOURCES scenarios/replay_test.cc
  LABELS unit LIBS spatula::scenarios)
spatula_test(scenarios_html_report_test
  SOURCES scenarios/html_report_test.cc
  LABELS unit LIBS spatula::scenarios)
target_compile_definitions(scenarios_html_report_test PRIVATE
  SPATULA_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenarios")
spatula_test(scenarios_figures_test
  SOURCES scenarios/figures_test.cc
  LABELS unit LIBS spatula::scenarios)
spatula_test(scenarios_sweep_crossings_test
  SOURCES scenarios/sweep_crossings_test.cc
  LABELS unit LIBS spatula::scenarios)
spatula_test(scenarios_sweep_test
  SOURCES scenarios/sweep_test.cc
  LABELS "integration;scenarios" LIBS spatula::scenarios)
spatula_test(scenarios_runner_test
  SOURCES scenarios/runner_test.cc
  LABELS "integration;scenarios" LIBS spatula::scenarios)
set(bad ${CMAKE_CURRENT_SOURCE_DIR}/scenarios/bad)
set(rejects ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_rejects.sh)
foreach(case
    "misspelt|misspelt.yaml:3:1: trails: unknown key (did you mean 'trials'?)"
    "broken|broken.yaml:3:10: (YAML): not valid YAML: end of sequence flow not found"
    "wrong_type|wrong_type.yaml:3:9: trials: expected an integer in [1, 1000], got 'many'"
    "nan|nan.yaml:6:19: perturb.grill_height_m: grill_height_spread_m = nan is not a finite number; allowed: [0, 0.005] m"
    "inverted|inverted.yaml:6:19: perturb.burger_mass_kg: [0.13, 0.09] is inverted"
    "unreachable|unreachable.yaml:5: locations[1]: (1.4, 0) m is not reachable"
    "unknown_behavior|unknown_behavior.yaml:2:11: behavior: 'juggle' is not a behaviour; allowed: flip, translate"
    "out_of_range|out_of_range.yaml:3:9: trials: trials = 5000 is out of range [1, 1000]"
    "friction|friction.yaml:6:26: perturb.blade_friction[1]: blade_friction = 5 is out of range [0.05, 2]"
    # Bytes and text no YAML file should hold (no ';' in these: CMake would split the case).
    "not_utf8_comment|not_utf8_comment.yaml:1:52: (file): the text is not valid UTF-8 (byte 0xE9)"
    "not_utf8_name|not_utf8_name.yaml:1:11: (file): the text is not valid UTF-8 (byte 0xE9)"
    "nul_byte|nul_byte.yaml:3:10: (file): control character U+0000 is not allowed in a scenario file"
    "truncated|truncated.yaml:6:1: (YAML): not valid YAML: end of sequence flow not found"
    "huge_number|huge_number.yaml:7:15: perturb.position_m: placement_radius_m = inf is not a finite number"
    "empty|empty.yaml:1:1: (file): holds no scenario"
    "deep|deep.yaml:3:1212: (YAML): lists or mappings are nested"
    "expect_stage|expect_stage.yaml:7:5: expect.total.flipped: unknown key (did you mean 'flip'?)"
    "expect_rate|expect_rate.yaml:7:22: expect.total.flip.min_rate: min_rate = 90 is out of range [0, 1]")
  string(FIND "${case}" "|" bar)
  string(SUBSTRING "${case}" 0 ${bar} name)
  math(EXPR from "${bar} + 1")
  string(SUBSTRING "${case}" ${from} -1 text)
  add_test(NAME cli.run_rejects_${name}
    COMMAND bash ${rejects} $<TARGET_FILE:spatula> ${bad}/${name}.yaml "${text}"
            ${CMAKE_CURRENT_BINARY_DIR}/cli_run_rejects_${name})
  set_tests_properties(cli.run_rejects_${name} PROPERTIES LABELS unit)
endforeach()
# spatula sweep: a bad --vary or level is refused with exit 2 and nothing
# written; a sweep killed mid-way and resumed loses no trial.
set(sweep_tiny ${CMAKE_CURRENT_SOURCE_DIR}/cli/sweep_tiny.yaml)
set(sweep_rejects ${CMAKE_CURRENT_SOURCE_DIR}/cli/sweep_rejects.sh)
foreach(case
    "field|--vary perturb.blade_frict: not a field a sweep may vary: unknown key (did you mean 'perturb.blade_friction'?)|--vary|perturb.blade_frict=0.3"
    "level|--vary realism.control_delay_steps: control_delay_steps = 20 is out of range [0, 10]|--vary|realism.control_delay_steps=0,20"
    "three|--vary realism.control_delay_steps: a sweep varies at most 2 fields|--vary|planner.time_weight=1|--vary|realism.control_delay_steps=0")
  string(REPLACE "|" ";" parts "${case}")
  list(POP_FRONT parts name text)
  add_test(NAME cli.sweep_rejects_${name}
    COMMAND bash ${sweep_rejects} $<TARGET_FILE:spatula> ${CMAKE_CURRENT_BINARY_DIR}/cli_sweep_rejects_${name}
            "${text}" ${sweep_tiny} ${parts})
  set_tests_properties(cli.sweep_rejects_${name} PROPERTIES LABELS unit)
endforeach()
add_test(NAME cli.sweep_resume_after_kill
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/sweep_resume.sh $<TARGET_FILE:spatula> ${sweep_tiny}
          ${CMAKE_CURRENT_BINARY_DIR}/cli_sweep_resume)
set_tests_properties(cli.sweep_resume_after_kill PROPERTIES LABELS "integration;scenarios")
# The shipped sweep files parse, and every cell's scenario is reachable
# (--jobs is the last thing checked before a sweep runs).
# Every shipped sweep parses, its levels are valid and every cell is
# reachable: it stops only at --jobs 999, the last check before it runs.
foreach(sweep servo_delay pixel_noise exposure camera_calibration blade_friction patty_mass patty_thickness)
  add_test(NAME cli.sweep_${sweep}_file_is_valid
    COMMAND bash ${expect} 2 "--jobs = 999 must be in [1, 256]" $<TARGET_FILE:spatula> sweep
            ${PROJECT_SOURCE_DIR}/scenarios/sweeps/${sweep}.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/cli_sweep_${sweep} --jobs 999)
  set_tests_properties(cli.sweep_${sweep}_file_is_valid PROPERTIES LABELS unit)
endforeach()
# spatula service: the same file:line messages, exit 2 and nothing written;
# each behaviour's file refused by the other's command.
set(service_rejects ${CMAKE_CURRENT_SOURCE_DIR}/cli/service_rejects.sh)
foreach(case
    "service_cook|service_cook.yaml:4:14: cook_s[1]: cook_s = 1000 s is out of range [5, 600] s"
    "service_misspelt|service_misspelt.yaml:5:15: burgers[1].locaton: unknown key (did you mean 'location'?)"
    "service_crowded|service_crowded.yaml:5: burgers[1].location: (0.7, 0.05) m is 0.050 m from burgers[0]'s"
    "service_tray|service_tray.yaml:5: tray: (0.5, 0.9, 0.06) m is not on the tray's top face"
    "service_blocked|service_blocked.yaml:4: burgers[0].location: (0.62, -0.2) m has no clear approach"
    "service_trials|service_trials.yaml:3:9: trials: is for flip and translate"
    "misspelt|misspelt.yaml:3:1: trails: unknown key")
  string(FIND "${case}" "|" bar)
  string(SUBSTRING "${case}" 0 ${bar} name)
  math(EXPR from "${bar} + 1")
  string(SUBSTRING "${case}" ${from} -1 text)
  add_test(NAME cli.service_rejects_${name}
    COMMAND bash ${service_rejects} $<TARGET_FILE:spatula> ${bad}/${name}.yaml "${text}"
            ${CMAKE_CURRENT_BINARY_DIR}/cli_service_rejects_${name})
  set_tests_properties(cli.service_rejects_${name} PROPERTIES LABELS unit)
endforeach()
add_test(NAME cli.service_rejects_a_flip_scenario
  COMMAND bash ${service_rejects} $<TARGET_FILE:spatula> ${PROJECT_SOURCE_DIR}/scenarios/smoke.yaml
          "behavior flip is not a service scenario" ${CMAKE_CURRENT_BINARY_DIR}/cli_service_rejects_flip)
add_test(NAME cli.run_rejects_a_service_scenario
  COMMAND bash ${rejects} $<TARGET_FILE:spatula> ${PROJECT_SOURCE_DIR}/scenarios/service_small.yaml
          "behavior service runs whole shifts" ${CMAKE_CURRENT_BINARY_DIR}/cli_run_rejects_service)
set_tests_properties(cli.service_rejects_a_flip_scenario cli.run_rejects_a_service_scenario PROPERTIES LABELS unit)
# The CI service scenario end to end: its shift through the closed loop, the
# reports and the timeline (a shift that fails is in the reports too).
add_test(NAME cli.service_small_scenario
  COMMAND bash -c "rm -rf \"$1\" && \"$0\" service \"$2\" --out \"$1\" --jobs 1 && for f in shifts.jsonl service.json service.csv service.md timeline.png; do test -s \"$1/$f\" || { echo missing $f; exit 1; }; done && grep -q '| shifts that ran | ' \"$1/service.md\" && test $(wc -l < \"$1/shifts.jsonl\") -eq 1"
          $<TARGET_FILE:spatula> ${CMAKE_CURRENT_BINARY_DIR}/cli_service_small ${PROJECT_SOURCE_DIR}/scenarios/service_small.yaml)
set_tests_properties(cli.service_small_scenario PROPERTIES LABELS integration FIXTURES_SETUP service_small)
# --resume of a finished service run: no shift runs again, the reports say so.
add_test(NAME cli.service_resume_of_a_finished_run_runs_no_shift
  COMMAND bash -c "\"$0\" service \"$2\" --out \"$1\" --jobs 1 --resume --quiet && test $(wc -l < \"$1/shifts.jsonl\") -eq 1 && grep -q '\"resumed_shifts\": 1' \"$1/service.json\""
          $<TARGET_FILE:spatula> ${CMAKE_CURRENT_BINARY_DIR}/cli_service_small ${PROJECT_SOURCE_DIR}/scenarios/service_small.yaml)
set_tests_properties(cli.service_resume_of_a_finished_run_runs_no_shift
  PROPERTIES LABELS integration FIXTURES_REQUIRED service_small)
# CI gates: an expectation that fails exits 3 (named on stderr, in
# report.json, in a JUnit file the JUnit schema validates); --resume of the
# finished run with one that holds exits 0 without running a trial.
add_test(NAME cli.run_expectation_exit_codes_and_junit
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/gates.sh $<TARGET_FILE:spatula>
          ${CMAKE_CURRENT_SOURCE_DIR}/junit/junit-10.xsd ${CMAKE_CURRENT_BINARY_DIR}/cli_gates)
set_tests_properties(cli.run_expectation_exit_codes_and_junit PROPERTIES LABELS integration)
# compare on real runs: three Table I locations, ten trials each, the robot
# told a blade friction of 0.5 against the default; a flip regression, and
# no change between a run and itself.
add_test(NAME cli.compare_flags_a_believed_friction_regression
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/compare_real.sh $<TARGET_FILE:spatula>
          ${PROJECT_SOURCE_DIR}/build/plan_library.cbor ${CMAKE_CURRENT_BINARY_DIR}/cli_compare_real)
set_tests_properties(cli.compare_flags_a_believed_friction_regression PROPERTIES LABELS "integration;slow"
  TIMEOUT 1200)
add_test(NAME cli.run_junit_into_a_missing_folder
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh 2 "--junit no/such/folder/run.xml: the folder no/such/folder does not exist"
          $<TARGET_FILE:spatula> run ${PROJECT_SOURCE_DIR}/scenarios/smoke.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/cli_junit_missing
          --junit no/such/folder/run.xml)
set_tests_properties(cli.run_junit_into_a_missing_folder PROPERTIES LABELS unit)
add_test(NAME cli.compare_missing_run
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh 2 "no such run folder"
          $<TARGET_FILE:spatula> compare no/such/run_a no/such/run_b)
set_tests_properties(cli.compare_missing_run PROPERTIES LABELS unit)
add_test(NAME cli.run_missing_scenario
  COMMAND bash ${rejects} $<TARGET_FILE:spatula> no/such/scenario.yaml "cannot read the scenario file"
          ${CMAKE_CURRENT_BINARY_DIR}/cli_run_missing)
set_tests_properties(cli.run_missing_scenario PROPERTIES LABELS unit)
# The CI scenario end to end through the CLI: two perturbed trials through
# the camera, the reports and the map.
add_test(NAME cli.run_smoke_scenario
  COMMAND bash -c "rm -rf \"$1\" && \"$0\" run \"$2\" --out \"$1\" --jobs 2 --save-frames && test -s \"$1/report.md\" && test -s \"$1/map.png\" && test -s \"$1/frames/trial_0000/fig7.png\" && test -s \"$1/frames/trial_0000/02_after_pickup_side.png\" && grep -q '| \\*\\*total\\*\\* | \\*\\*' \"$1/report.md\""
          $<TARGET_FILE:spatula> ${CMAKE_CURRENT_BINARY_DIR}/cli_run_smoke ${PROJECT_SOURCE_DIR}/scenarios/smoke.yaml)
set_tests_properties(cli.run_smoke_scenario PROPERTIES LABELS integration)
# A scenario's name is text all the way to the plot scripts' titles: quotes,
# semicolons and a command in it stay text, and a file name that is not
# UTF-8 still gives reports (one trial each, about 15 s).
set(name_is_text ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_name_is_text.sh)
add_test(NAME cli.run_name_with_a_command_stays_text
  COMMAND bash ${name_is_text} $<TARGET_FILE:spatula> ${CMAKE_CURRENT_BINARY_DIR}/cli_run_name_command
          "x'; touch pwned; echo '")
add_test(NAME cli.run_name_with_an_apostrophe
  COMMAND bash ${name_is_text} $<TARGET_FILE:spatula> ${CMAKE_CURRENT_BINARY_DIR}/cli_run_name_apostrophe
          "Bob's grill" "Bob's grill \\xff.yaml")
set_tests_properties(cli.run_name_with_a_command_stays_text cli.run_name_with_an_apostrophe
  PROPERTIES LABELS integration)
add_test(NAME cli.plot_titles_are_plain_text
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/plot_title_is_text.sh ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/cli_plot_titles)
set_tests_properties(cli.plot_titles_are_plain_text PROPERTIES LABELS unit)
# The robustness map of a grid and of scattered locations, from synthetic reports.
add_test(NAME cli.plot_map_draws_a_grid_and_scattered_locations
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/plot_map_grid.sh ${PROJECT_SOURCE_DIR}
          ${CMAKE_CURRENT_BINARY_DIR}/cli_plot_map_grid)
set_tests_properties(cli.plot_map_draws_a_grid_and_scattered_locations PROPERTIES LABELS unit)

# The installed tool finds its data under PREFIX/share/spatula, not in the
# source tree: install, move the tree elsewhere, run it from an empty folder.
add_test(NAME cli.installed_tool_finds_its_data
  COMMAND bash -c "set -e; rm -rf \"$1\" && ${CMAKE_COMMAND} --install \"$0\" --prefix \"$1/a\" >/dev/null && \
    mv \"$1/a\" \"$1/b\" && mkdir -p \"$1/empty\" && cd \"$1/empty\" && \
    \"$1/b/bin/spatula\" model | grep -q \"($1/b/share/spatula/sim/models/kitchen.xml)\" && \
    test -s \"$1/b/share/spatula/scenarios/plots/plot_trial.py\" && test -s \"$1/b/share/spatula/scenarios/table1.yaml\""
  ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/installed)
set_tests_properties(cli.installed_tool_finds_its_data PROPERTIES LABELS unit)

# The spatula binary's tests that open an EGL context (see SPATULA_SANITIZED
# above): no leak check in sanitizer builds; address and undefined-behaviour
# checks stay on.
if(SPATULA_SANITIZED)
  set_tests_properties(cli.render_writes_png cli.detect_finds_the_burger cli.trial_plans_from_the_camera
                       cli.trial_saves_boundary_frames PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
endif()

# The layering is the build's: forbidden includes fail to compile.
include(${CMAKE_CURRENT_SOURCE_DIR}/layers/layers.cmake)

# The installed package: an outside project (test/package/) finds it with
# find_package(spatula), links spatula::planner and plans one go_to.
add_test(NAME package.find_package_plans_a_go_to
  COMMAND bash -c "set -e; rm -rf \"$1\" && ${CMAKE_COMMAND} --install \"$0\" --prefix \"$1/prefix\" >/dev/null && \
    ${CMAKE_COMMAND} -S \"$2\" -B \"$1/build\" -G Ninja -DCMAKE_PREFIX_PATH=\"$1/prefix\" -DCMAKE_BUILD_TYPE=Release >/dev/null && \
    ${CMAKE_COMMAND} --build \"$1/build\" && \
    \"$1/build/plan_go_to\" \"$1/prefix/share/spatula/sim/models/kitchen.xml\""
  ${PROJECT_BINARY_DIR} ${CMAKE_CURRENT_BINARY_DIR}/package ${CMAKE_CURRENT_SOURCE_DIR}/package)
set_tests_properties(package.find_package_plans_a_go_to PROPERTIES
  LABELS integration TIMEOUT 900)
# spatula replay, --save-frames failed and --video failed on a run with a
# failed trial; then its report.html in headless Chromium (every image and
# video shown, no script error, a screenshot that is not blank).
add_test(NAME cli.replay_matches_and_finds_tampering
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/replay.sh $<TARGET_FILE:spatula>
          ${CMAKE_CURRENT_SOURCE_DIR}/cli/replay_tiny.yaml ${CMAKE_CURRENT_BINARY_DIR}/cli_replay)
set_tests_properties(cli.replay_matches_and_finds_tampering PROPERTIES
  LABELS "integration;scenarios" FIXTURES_SETUP replay_run)
add_test(NAME cli.html_report_in_headless_chromium
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/html_report_browser.py
          ${CMAKE_CURRENT_BINARY_DIR}/cli_replay ${CMAKE_CURRENT_BINARY_DIR}/cli_replay_screenshot.png
          --expect-video --expect-failed)
set_tests_properties(cli.html_report_in_headless_chromium PROPERTIES
  LABELS integration FIXTURES_REQUIRED replay_run)

# spatula slurm on a real one-node Slurm cluster (test/slurm/): the
# daemons started in a temporary folder, an array of 4 shards and the
# merge, the merged log against a local run. SKIP only when Slurm cannot
# start here.
add_executable(same_records slurm/same_records.cc)
target_link_libraries(same_records PRIVATE spatula::scenarios)
add_test(NAME slurm.array_of_shards_merges_into_the_local_run
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_test.sh ${PROJECT_BINARY_DIR} $<TARGET_FILE:same_records>
          ${CMAKE_CURRENT_SOURCE_DIR}/slurm/eight_trials.yaml ${CMAKE_CURRENT_BINARY_DIR}/slurm)
set_tests_properties(slurm.array_of_shards_merges_into_the_local_run PROPERTIES
  LABELS slurm TIMEOUT 420 SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)
spatula_test(taskspace_task_space_plan_test
  SOURCES taskspace/task_space_plan_test.cc
  LABELS unit LIBS spatula::taskspace spatula::trials)
spatula_test(taskspace_curve_nlp_test
  SOURCES taskspace/curve_nlp_test.cc
  LABELS unit LIBS spatula::taskspace)
spatula_test(taskspace_retiming_test
  SOURCES taskspace/retiming_test.cc
  LABELS unit LIBS spatula::taskspace spatula::trials)
spatula_test(taskspace_arm_clearance_test
  SOURCES taskspace/arm_clearance_test.cc
  LABELS unit LIBS spatula::taskspace spatula::trials)
