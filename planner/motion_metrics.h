#pragma once

#include <string>
#include <vector>

#include "common/node_trajectory.h"
#include "planner/robot_model.h"

namespace spatula::planner {

/// How direct one planned segment moves: what issue-level review of a motion
/// looks at (does the wrist wander, does the blade take a detour, how high
/// does the flip go, how long is it). Measured on the state trajectory
/// between the collocation nodes, each interval a cubic Hermite in (q, qd)
/// (the Hermite-Simpson transcription's own interpolant), sampled densely.
struct SegmentMotion {
  std::string name;
  double duration_s = 0;
  JointVec<double> joint_path_rad = JointVec<double>::Zero();  ///< integral of |qd_j| dt, per joint
  JointVec<double> joint_net_rad = JointVec<double>::Zero();   ///< |q_j(T) - q_j(0)|
  double arm_path_rad = 0, arm_net_rad = 0;      ///< joints 1-3 together (sums)
  double wrist_path_rad = 0, wrist_net_rad = 0;  ///< joints 4-6 together (sums)
  double blade_path_m = 0;      ///< length of the blade centre's (site's) path, world
  double blade_straight_m = 0;  ///< straight line from its start to its end
  double blade_min_x_m = 0;     ///< nearest the blade comes to the robot's base plane x = 0
  double blade_max_z_m = 0;     ///< highest the blade centre rises, world z
  /// Issue 12's review limits, as margins (<= 0 meets them): wrist path -
  /// (1.5 net + 0.5 rad), blade path - (1.5 straight + 0.1 m).
  double WristExcessRad() const { return wrist_path_rad - (1.5 * wrist_net_rad + 0.5); }
  double BladeExcessM() const { return blade_path_m - (1.5 * blade_straight_m + 0.1); }
};

/// Measures `traj` with `samples_per_interval` samples between nodes (>= 1).
SegmentMotion MeasureSegmentMotion(const RobotModel& robot, const NodeTrajectory& traj,
                                   int samples_per_interval = 16);

/// q and qd at time t in [0, T] on the node trajectory's cubic Hermite
/// interpolant (clamped to the ends).
void InterpolateNodeTrajectory(const NodeTrajectory& traj, double t_s, JointVec<double>* q,
                               JointVec<double>* qd);

}  // namespace spatula::planner
