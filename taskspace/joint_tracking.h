#pragma once

// Inverse kinematics along a blade curve at the tracking rate: the joint
// trajectory that puts the site on the SE(3) curve at every servo step,
// each sample solved from the one before it (continuity), a sample that
// fails from there tried again from several perturbed starts, and a
// solution that jumps further in one step than the joint's speed limit
// allows refused. Where no sample solution is found the tracking fails at
// that sample: the finding the paper reports for [8]'s method.

#include <string>

#include "common/node_trajectory.h"
#include "planner/world.h"
#include "taskspace/blade_curve.h"

namespace spatula::taskspace {

struct JointTrackingOptions {
  /// The servo period the trials track at, s: the simulator's 1 ms step
  /// (sim/models/kitchen.xml's timestep, a 1 kHz loop).
  double step_s = 0.001;
  /// Tolerances a sample's IK must meet: the seeding IK's (planner::IkOptions).
  double position_tolerance_m = 1e-4;
  double orientation_tolerance_rad = 1e-3;
  /// Starts a failing sample is retried from (the previous sample's
  /// solution, then perturbed by up to seed_spread_rad).
  int restarts = 8;
  double seed_spread_rad = 0.6;
  /// A sample may move a joint by at most this many times what its speed
  /// limit allows in one step; beyond it the solution is another branch.
  double max_jump_factor = 2.0;
  /// Every how many samples a node of the output trajectory is kept (the
  /// servo interpolates between them; each is exact on the curve).
  int node_stride = 5;
  bool IsValid(std::string* error) const;
};

/// The joint trajectory of one curve, or where it could not be made.
struct JointTracking {
  bool success = false;
  std::string message;  ///< on failure: the sample, its time, what failed
  int failed_sample = -1;
  int num_samples = 0;  ///< samples on the curve, both ends included
  double step_s = 0;    ///< the samples' spacing, s (T / (num_samples - 1))
  /// Every sample: q (rad), qd and qdd by central differences (rad/s,
  /// rad/s^2; zero speed at both ends, where the curve is at rest), u by
  /// inverse dynamics (N m). Rows = num_samples.
  NodeTrajectory samples;
  int ik_restarts = 0;  ///< samples that needed more than the continuation start
};

/// Tracks `path` walked in `T_s` from `q_start` (rad; its pose must be the
/// curve's start, which is not checked). `name` labels the messages.
JointTracking TrackBladeCurve(const planner::PlannerWorld& world, const BladePath& path, double T_s,
                              const JointVec<double>& q_start, const std::string& name,
                              const JointTrackingOptions& options = {});

/// Every `stride`-th row of `samples` (the last row always), with T kept.
NodeTrajectory Decimate(const NodeTrajectory& samples, int stride);

}  // namespace spatula::taskspace
