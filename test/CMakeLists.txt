find_package(GTest REQUIRED)
include(GoogleTest)

add_library(spatula_test_support INTERFACE)
target_include_directories(spatula_test_support INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(spatula_test_support INTERFACE GTest::gtest GTest::gtest_main GTest::gmock)

# spatula_test(NAME SOURCES... LABELS ... LIBS ...): one GoogleTest binary,
# each TEST registered with ctest and labelled.
function(spatula_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LABELS;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE spatula_test_support ${ARG_LIBS})
  gtest_discover_tests(${name} PROPERTIES LABELS "${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()

spatula_test(planner_robot_model_test
  SOURCES planner/robot_model_test.cc
  LABELS unit LIBS spatula::planner spatula::sim)
spatula_test(planner_friction_cone_test
  SOURCES planner/friction_cone_test.cc
  LABELS unit LIBS spatula::planner)
spatula_test(sim_model_loader_test
  SOURCES sim/model_loader_test.cc
  LABELS unit LIBS spatula::sim)

# The command-line tool, as a user runs it.
set(expect ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh)
add_test(NAME cli.model_missing_file
  COMMAND bash ${expect} 2 "no such file" $<TARGET_FILE:spatula> model --model no/such/world.xml)
add_test(NAME cli.model_not_a_kitchen
  COMMAND bash ${expect} 2 "missing or wrong" $<TARGET_FILE:spatula> model
          --model ${CMAKE_CURRENT_SOURCE_DIR}/cli/empty_world.xml)
set_tests_properties(cli.model_missing_file cli.model_not_a_kitchen PROPERTIES LABELS unit)
