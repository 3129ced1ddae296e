#pragma once

#include <Eigen/Core>

#include "common/joints.h"

namespace spatula {

/// Degree of the Bezier polynomials of the outputs (paper, eq. 15: M = 6).
inline constexpr int kBezierDegree = 6;
inline constexpr int kBezierCoeffs = kBezierDegree + 1;

/// A timed joint trajectory sampled at the collocation nodes, row i = node i
/// (uniform in time from 0 to T): what a planner hands the simulator. Plain
/// data, so that the simulator needs nothing of the planner.
struct NodeTrajectory {
  Eigen::Matrix<double, Eigen::Dynamic, kNumJoints> q, qd, qdd, u;  ///< rad, rad/s, rad/s^2, N m
  Eigen::Matrix<double, kBezierCoeffs, kNumJoints> alpha;  ///< Bezier coefficients, rad (eq. 15)
  double T = 0;  ///< duration, s
  int num_nodes() const { return static_cast<int>(q.rows()); }
};

}  // namespace spatula
