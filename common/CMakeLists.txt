add_library(spatula_common INTERFACE)
add_library(spatula::common ALIAS spatula_common)
target_include_directories(spatula_common INTERFACE ${PROJECT_SOURCE_DIR})
target_compile_definitions(spatula_common INTERFACE
  SPATULA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
