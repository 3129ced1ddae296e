add_library(spatula_planner
  robot_model.cc
  friction_cone.cc
  bezier.cc
  segment_nlp.cc
  condensed_nlp.cc
  ipopt_solver.cc
  dense_kkt.cc
  ipopt_clock.cc
  inverse_kinematics.cc
  constraints.cc
  initial_guess.cc
  behaviors/behavior_common.cc
  behaviors/translate.cc
  behaviors/go_to.cc
  behaviors/scoop.cc
  behaviors/pickup.cc
  behaviors/flip.cc
  behaviors/turn_back.cc
  behaviors/withdraw.cc
  world.cc
  sequence_planner.cc
  plan_library.cc
  plan_io.cc
  trajectory_json.cc
  motion_metrics.cc
  blas_threads.cc
)
spatula_library(spatula_planner planner EXPORT_NAME planner)
# mujoco appears in robot_model.h (built from an mjModel), Eigen everywhere.
target_link_libraries(spatula_planner PUBLIC Eigen3::Eigen mujoco::mujoco spatula::common)

# Ipopt 3.11 from Debian: its cflags carry -DHAVE_CSTDDEF, which its headers need.
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET GLOBAL ipopt)
# libnlopt-cxx-dev ships nlopt.hpp with libnlopt_cxx; its pkg-config file is the unambiguous way in
# (GLOBAL: taskspace/ links it too).
pkg_check_modules(NLOPT_CXX REQUIRED IMPORTED_TARGET GLOBAL nlopt_cxx)
target_link_libraries(spatula_planner PRIVATE PkgConfig::IPOPT PkgConfig::NLOPT_CXX)
# trajectory_json.h reads and writes nlohmann::json.
target_link_libraries(spatula_planner PUBLIC nlohmann_json::nlohmann_json PRIVATE ${CMAKE_DL_LIBS})

# The dense KKT solver needs Ipopt's AugSystemSolver interface, whose headers
# Debian does not install: third_party/ipopt-3.11.9 has them from that
# release, so it is built only against that release (planner/dense_kkt.h).
if(IPOPT_VERSION VERSION_EQUAL "3.11.9")
  set_source_files_properties(dense_kkt.cc PROPERTIES
    COMPILE_DEFINITIONS SPATULA_DENSE_KKT
    INCLUDE_DIRECTORIES "${PROJECT_SOURCE_DIR}/third_party/ipopt-3.11.9")
  message(STATUS "Ipopt ${IPOPT_VERSION}: dense KKT solver on")
  # Ipopt's task timers without a system call each (planner/ipopt_clock.h).
  # Nothing calls the definitions by name, so the linker is told to take
  # them from the archive: it does so before it reaches libipopt.
  set_source_files_properties(ipopt_clock.cc PROPERTIES COMPILE_DEFINITIONS SPATULA_IPOPT_CLOCK)
  target_link_options(spatula_planner INTERFACE "LINKER:--undefined=_ZN5Ipopt7CpuTimeEv")
else()
  message(STATUS "Ipopt ${IPOPT_VERSION}: no dense KKT solver (it needs 3.11.9's headers); MUMPS only")
endif()
