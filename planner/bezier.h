#pragma once

#include <array>

#include "common/node_trajectory.h"

namespace spatula::planner {

/// Degree of the desired-trajectory polynomials (eq. 15).
using spatula::kBezierCoeffs;
using spatula::kBezierDegree;

/// Bernstein basis of degree 6 and its first two derivatives with respect to
/// the normalised time s = t / T in [0, 1]. Eq. (15) in its standard form:
/// P_j(t) = sum_k alpha_kj C(6,k) s^k (1-s)^(6-k); then dP/dt = P'(s) / T and
/// d2P/dt2 = P''(s) / T^2.
struct BernsteinBasis {
  std::array<double, kBezierCoeffs> b{};    ///< B_k(s)
  std::array<double, kBezierCoeffs> db{};   ///< dB_k/ds
  std::array<double, kBezierCoeffs> ddb{};  ///< d2B_k/ds2
};

BernsteinBasis EvaluateBernstein(double s);

}  // namespace spatula::planner
