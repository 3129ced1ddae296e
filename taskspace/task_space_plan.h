#pragma once

// The task-space planner (the method of the paper's [8], as Section I
// describes it): for each sub-behaviour an optimal curve of the blade's
// pose in SE(3) (taskspace/behavior_curves.h, a small NLP each), then
// inverse kinematics at the tracking rate (taskspace/joint_tracking.h),
// then the joint trajectory checked against the arm's limits
// (taskspace/joint_limit_check.h). A segment that breaks a speed,
// acceleration or torque limit is walked slower on the same curve where the
// task lets its duration stretch (taskspace/retiming.h), and the arm's links
// are checked for clearance to the grill (taskspace/arm_clearance.h). A plan
// fails at the first sub-behaviour whose curve cannot be found, whose IK
// fails, whose joint trajectory breaks a limit no allowed retiming mends, or
// whose arm comes into the grill, with that reason.

#include <string>
#include <vector>

#include "common/node_trajectory.h"
#include "planner/world.h"
#include "taskspace/arm_clearance.h"
#include "taskspace/behavior_curves.h"
#include "taskspace/joint_tracking.h"
#include "taskspace/retiming.h"

namespace spatula::taskspace {

/// Names a plan's sub-behaviour result gives as its status.
inline constexpr const char* kPlanned = "planned";
inline constexpr const char* kCurveInfeasible = "curve_infeasible";
inline constexpr const char* kIkFailed = "ik_failed";
inline constexpr const char* kLimitBroken = "limit_broken";
inline constexpr const char* kArmInGrill = "arm_in_grill";

/// What a segment's joint trajectory is retimed and checked with beyond the
/// joint limits.
struct SegmentChecks {
  RetimingOptions retiming;
  /// The arm's clearance to the grill (not owned); null: not checked.
  const ArmClearance* clearance = nullptr;
};

/// One sub-behaviour planned in task space.
struct TaskSegment {
  std::string name;
  bool success = false;
  std::string status;   ///< kPlanned, kCurveInfeasible, kIkFailed, kLimitBroken or kArmInGrill
  std::string message;  ///< "task_space: ..." on failure
  int evaluations = 0;  ///< of the curve's NLP
  double curve_time_s = 0;  ///< the NLP's wall time, s
  double solve_time_s = 0;  ///< NLP, IK and limit check, s
  double T_s = 0;           ///< the duration walked, s: the curve's, times every retiming's stretch
  double curve_T_s = 0;     ///< the duration the curve's NLP chose, s
  int retimings = 0;        ///< how many times the duration was stretched
  BladePath curve;             ///< the optimal blade curve, walked by MinJerk over T_s
  JointTracking tracking;      ///< every servo-step sample
  NodeTrajectory trajectory;   ///< every node_stride-th sample: what the servo tracks
};

/// A chain of sub-behaviours, each starting where the previous one ended.
struct TaskSpacePlan {
  bool success = false;
  std::string message;
  std::vector<TaskSegment> segments;
  double solve_time_s = 0;  ///< sum over the segments, s
};

/// One sub-behaviour: solves `nlp`, tracks its curve from `q_start` (rad;
/// at the curve's start pose), checks the joint trajectory's limits,
/// retiming it up to checks.retiming.max_tries times where nlp allows, and
/// then the arm's clearance when checks.clearance is set.
TaskSegment PlanTaskSegment(const planner::PlannerWorld& world, const CurveNlp& nlp, const JointVec<double>& q_start,
                            const JointTrackingOptions& tracking, const SegmentChecks& checks = {});

/// Go to, scoop, pickup, flip (aimed at p_b + options.flip_aim_offset_W +
/// aim_offset_W), and turn back unless `with_turn_back` is false; stops at
/// the first failure.
TaskSpacePlan PlanPickupAndFlipInTaskSpace(const BehaviorContext& context, const JointVec<double>& q_start,
                                           const Eigen::Vector2d& aim_offset_W, const JointTrackingOptions& tracking,
                                           bool with_turn_back = true, const SegmentChecks& checks = {});

/// The last sample's joint angles of a trajectory, rad.
JointVec<double> EndAngles(const NodeTrajectory& traj);

}  // namespace spatula::taskspace
