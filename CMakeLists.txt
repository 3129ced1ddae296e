cmake_minimum_required(VERSION 3.22)
project(spatula LANGUAGES CXX VERSION 0.1.0)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(SPATULA_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SPATULA_BUILD_BENCH "Build the Google Benchmark micro-benchmarks (bench/)" ON)

# Debian 12 packages, found the standard way (see scripts/install_deps.sh).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(mujoco 2.2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d aruco)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(SpatulaLibrary)

# The repository root, so that tools find sim/models/ when run from anywhere.
set(SPATULA_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")

add_subdirectory(common)
add_subdirectory(sim)
add_subdirectory(vision)
add_subdirectory(planner)
add_subdirectory(taskspace)
add_subdirectory(bench)
add_subdirectory(trials)
add_subdirectory(scenarios)
add_subdirectory(cli)

if(SPATULA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()

# cmake --install build/release --prefix P: P/bin/spatula, and the data it
# reads under P/share/spatula/ (found there through common/resources.h, so
# the installed tool runs with the source tree gone); the libraries, their
# headers under P/include/spatula/ and the CMake package
# (find_package(spatula): spatula::planner, spatula::sim, ...).
install(TARGETS spatula RUNTIME DESTINATION bin)
install(DIRECTORY sim/models/ DESTINATION share/spatula/sim/models)
install(DIRECTORY scenarios/ DESTINATION share/spatula/scenarios
  FILES_MATCHING PATTERN "*.yaml" PATTERN "*.py" PATTERN "*.md")

include(CMakePackageConfigHelpers)
install(EXPORT spatulaTargets NAMESPACE spatula:: DESTINATION lib/cmake/spatula)
configure_package_config_file(cmake/spatulaConfig.cmake.in "${PROJECT_BINARY_DIR}/spatulaConfig.cmake"
  INSTALL_DESTINATION lib/cmake/spatula)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/spatulaConfigVersion.cmake" COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/spatulaConfig.cmake" "${PROJECT_BINARY_DIR}/spatulaConfigVersion.cmake"
  DESTINATION lib/cmake/spatula)
