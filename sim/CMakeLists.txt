add_library(spatula_sim
  model_loader.cc
  kitchen.cc
)
add_library(spatula::sim ALIAS spatula_sim)
target_include_directories(spatula_sim PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(spatula_sim PUBLIC mujoco::mujoco spatula::common)
