# The layering, checked by compiling: one translation unit per case, a
# single #include built against one library's targets. Allowed cases must
# compile and forbidden ones must fail for want of the header (the README's
# layout table: each library sees only those before it).
#   NAME LIBRARY HEADER ALLOWED
set(spatula_layer_cases
  planner_includes_common     spatula::planner "common/joints.h"           1
  planner_includes_sim        spatula::planner "sim/kitchen.h"             0
  planner_includes_vision     spatula::planner "vision/camera_model.h"     0
  planner_includes_trials     spatula::planner "trials/belief.h"           0
  taskspace_includes_planner  spatula::taskspace "planner/world.h"        1
  taskspace_includes_sim      spatula::taskspace "sim/kitchen.h"          0
  taskspace_includes_trials   spatula::taskspace "trials/belief.h"        0
  planner_includes_taskspace  spatula::planner "taskspace/blade_curve.h"   0
  vision_includes_common      spatula::vision  "common/stats.h"            1
  vision_includes_sim         spatula::vision  "sim/kitchen.h"             0
  vision_includes_planner     spatula::vision  "planner/world.h"           0
  sim_includes_camera         spatula::sim     "vision/camera_model.h"     1
  sim_includes_detector       spatula::sim     "vision/burger_detector.h"  0
  sim_includes_planner        spatula::sim     "planner/world.h"           0
  common_includes_planner     spatula::common  "planner/world.h"           0
  trials_includes_all_below   spatula::trials  "vision/burger_detector.h"  1
  trials_includes_scenarios   spatula::trials  "scenarios/scenario.h"      0
  scenarios_includes_cli      spatula::scenarios "cli/commands.h"          0
  bench_includes_sim          spatula::bench   "sim/kitchen.h"             0
)
set(layer_dir "${CMAKE_CURRENT_BINARY_DIR}/layers")
set(layer_targets "")
list(LENGTH spatula_layer_cases n)
math(EXPR last "${n} - 1")
foreach(i RANGE 0 ${last} 4)
  math(EXPR i1 "${i} + 1")
  math(EXPR i2 "${i} + 2")
  math(EXPR i3 "${i} + 3")
  list(GET spatula_layer_cases ${i} name)
  list(GET spatula_layer_cases ${i1} library)
  list(GET spatula_layer_cases ${i2} header)
  list(GET spatula_layer_cases ${i3} allowed)
  file(WRITE "${layer_dir}/${name}.cc" "#include \"${header}\"\n")
  add_library(layer_${name} OBJECT EXCLUDE_FROM_ALL "${layer_dir}/${name}.cc")
  target_link_libraries(layer_${name} PRIVATE ${library})
  list(APPEND layer_targets "layer_${name}|${header}|${allowed}")
endforeach()
string(REPLACE ";" "," layer_targets_arg "${layer_targets}")
add_test(NAME layers.forbidden_includes_fail_to_compile
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} "-DCASES=${layer_targets_arg}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/layers/check_layers.cmake)
# It runs the build tool in the build tree: never beside another such test.
set_tests_properties(layers.forbidden_includes_fail_to_compile PROPERTIES
  LABELS unit RESOURCE_LOCK build_tree TIMEOUT 600)
