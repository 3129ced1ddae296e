#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <unsupported/Eigen/AutoDiff>

namespace spatula::planner {

/// The arm has six revolute joints (paper, Section II-A: n = m = 6).
inline constexpr int kNumJoints = 6;

template <typename T>
using Vec3 = Eigen::Matrix<T, 3, 1>;
template <typename T>
using Mat3 = Eigen::Matrix<T, 3, 3>;
/// One value per joint (q in rad, qd in rad/s, qdd in rad/s^2, u in N m).
template <typename T>
using JointVec = Eigen::Matrix<T, kNumJoints, 1>;

/// Forward-mode automatic differentiation with N directional derivatives,
/// fixed size so that nothing is allocated on the heap.
template <int N>
using AutoDiff = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;

/// The scalar the planner differentiates its node functions with: derivatives
/// with respect to (q, qd, qdd) of one node, 18 directions.
using NodeAutoDiff = AutoDiff<3 * kNumJoints>;

/// Value of a scalar, for double or AutoDiff.
inline double ValueOf(double x) { return x; }
template <typename D>
double ValueOf(const Eigen::AutoDiffScalar<D>& x) { return x.value(); }

}  // namespace spatula::planner
