# An outside project that uses an installed spatula: find_package(spatula),
# link its libraries, plan one go_to (test/CMakeLists.txt, package.*).
cmake_minimum_required(VERSION 3.22)
project(spatula_package_user LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(spatula 0.1 REQUIRED)
add_executable(plan_go_to plan_go_to.cc)
target_link_libraries(plan_go_to PRIVATE spatula::planner spatula::sim spatula::trials)
