add_library(spatula_planner
  robot_model.cc
  friction_cone.cc
)
add_library(spatula::planner ALIAS spatula_planner)
target_include_directories(spatula_planner PUBLIC ${PROJECT_SOURCE_DIR})
# mujoco appears in robot_model.h (built from an mjModel), Eigen everywhere.
target_link_libraries(spatula_planner PUBLIC Eigen3::Eigen mujoco::mujoco spatula::common)
