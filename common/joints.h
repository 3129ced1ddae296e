#pragma once

#include <Eigen/Core>

namespace spatula {

/// The arm has six revolute joints (paper, Section II-A: n = m = 6).
inline constexpr int kNumJoints = 6;

/// One value per joint (q in rad, qd in rad/s, qdd in rad/s^2, u in N m).
template <typename T>
using JointVec = Eigen::Matrix<T, kNumJoints, 1>;

}  // namespace spatula
