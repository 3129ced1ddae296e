# The task-space planner (the method of the paper's [8]): optimal blade
# curves in SE(3), inverse kinematics at the tracking rate, the joint
# trajectory checked against the arm's limits (and retimed), the arm's
# links checked against the grill. It uses planner/ for the robot's
# kinematics and dynamics, the IK and the task poses, and of MuJoCo only
# the model's geometry (mj_kinematics), never its simulation.
add_library(spatula_taskspace
  blade_curve.cc
  curve_nlp.cc
  behavior_curves.cc
  joint_tracking.cc
  joint_limit_check.cc
  retiming.cc
  arm_clearance.cc
  task_space_plan.cc
)
spatula_library(spatula_taskspace taskspace EXPORT_NAME taskspace)
target_link_libraries(spatula_taskspace PUBLIC spatula::planner spatula::common PRIVATE fmt::fmt)
# NLopt's C++ interface, as planner/CMakeLists.txt finds it.
target_link_libraries(spatula_taskspace PRIVATE PkgConfig::NLOPT_CXX)
