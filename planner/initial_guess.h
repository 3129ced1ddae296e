#pragma once

#include <vector>

#include <Eigen/Core>

#include "planner/bezier.h"
#include "planner/robot_model.h"
#include "planner/segment_nlp.h"

namespace spatula::planner {

using BezierCoeffs = Eigen::Matrix<double, kBezierCoeffs, kNumJoints>;

/// Control points of a smooth move from (q_start, qd_start) to q_goal at rest:
/// alpha_0 = q_start, alpha_1 = q_start + T qd_start / 6 (the output initial
/// conditions of eq. 18), then a symmetric blend ending with zero velocity and
/// acceleration (alpha_4 = alpha_5 = alpha_6 = q_goal).
BezierCoeffs BlendControlPoints(const JointVec<double>& q_start, const JointVec<double>& qd_start,
                                const JointVec<double>& q_goal, double T);

/// Least-squares control points through `waypoints` at normalised times `s`
/// (each in [0, 1]) with alpha_0, alpha_1 fixed by the start state and, if
/// `end_at_rest`, alpha_5 = alpha_6.
BezierCoeffs FitControlPoints(const JointVec<double>& q_start, const JointVec<double>& qd_start,
                              const std::vector<double>& s, const std::vector<JointVec<double>>& waypoints,
                              double T, bool end_at_rest);

/// The node trajectory that follows P(t) exactly (y = 0), with torques from
/// inverse dynamics: consistent with Constraints 2 and 7, nearly with 3.
NodeTrajectory TrajectoryFromControlPoints(const RobotModel& robot, int num_nodes,
                                           const BezierCoeffs& alpha, double T);

/// A duration within [t_min, t_max] that keeps the blend's peak joint speed
/// (1.9 |dq| / T for this blend) under `speed_fraction` of each limit.
double GuessDuration(const JointVec<double>& q_start, const JointVec<double>& q_goal,
                     const JointVec<double>& qd_limit, double speed_fraction, double t_min,
                     double t_max);

}  // namespace spatula::planner
