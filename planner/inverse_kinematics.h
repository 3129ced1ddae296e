#pragma once

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "planner/robot_model.h"

namespace spatula::planner {

/// A pose of the spatula site S to reach: position (m) and orientation, world.
struct SitePoseTarget {
  Eigen::Vector3d p_WS = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_WS = Eigen::Matrix3d::Identity();
};

/// The blade flat at `p_WS` (m, world), its x axis pointing away from the
/// robot's base (the base's z axis is the world's, through the origin): the
/// pose of every flat carry, set-down and IK seed.
SitePoseTarget FlatFacingAway(const Eigen::Vector3d& p_WS);

struct IkOptions {
  double position_tolerance_m = 1e-4;
  double orientation_tolerance_rad = 1e-3;
  int max_attempts = 12;      ///< the seed first, then perturbed seeds
  double seed_spread_rad = 0.6;  ///< uniform perturbation of later attempts
  uint32_t random_seed = 1;   ///< fixed: the same target gives the same answer
  /// Keep this far inside the joint limits, rad.
  double joint_margin_rad = 0.02;
};

struct IkResult {
  bool success = false;
  JointVec<double> q = JointVec<double>::Zero();  ///< rad
  double position_error_m = 0;
  double orientation_error_rad = 0;
  std::string message;
};

/// Joint angles that put the site at `target`, closest to `q_seed` among the
/// local solutions found (NLopt L-BFGS with bounds on an exact gradient).
IkResult SolveInverseKinematics(const RobotModel& robot, const SitePoseTarget& target,
                                const JointVec<double>& q_seed, const IkOptions& options = {});

}  // namespace spatula::planner
