#pragma once

#include <cmath>
#include <string>

#include "planner/types.h"

namespace spatula::planner {

/// Which form of the no-slip condition of Section II-C / IV-B to impose.
enum class ConeModel {
  /// Default, physically right: the specific force the blade exerts on the
  /// burger, f/m = a - g (gravity included), has a non-negative component
  /// along the blade normal n and lies inside the circular cone of half-angle
  /// atan(mu) about n. Two smooth rows, both in m/s^2: n.f >= 0 and the
  /// second-order cone sqrt(1+mu^2) n.f - |f|_s >= 0, with |f|_s =
  /// sqrt(|f|^2 + s^2) and s = kConeApexSmoothing (which only cuts the apex:
  /// n.f >= s / sqrt(1+mu^2)). This row is concave in f, so its term in the
  /// Lagrangian adds positive curvature in f; the same cone written as
  /// (1+mu^2)(n.f)^2 - |f|^2 >= 0 adds -2 lambda mu^2 along n, and with the
  /// large multipliers of a flip's first nodes that made Ipopt regularise its
  /// Hessian by up to 1e6 for dozens of iterations.
  kPhysical,
  /// Eq. (5) as a four-sided pyramid in the blade frame: f_z >= 0,
  /// |f_x| <= mu f_z, |f_y| <= mu f_z, with f = R_WS^T (a - g). The paper prints
  /// Fn, Fx, Fy in terms of (a, o); for a flat blade they reduce to this (with x
  /// and y relabelled); for a tilted blade its printed terms drop single-angle
  /// factors, so we project onto the blade frame instead. The pyramid contains
  /// the circular cone (it allows up to sqrt(2) mu at its corners).
  kPyramid,
  /// Eqs. (19)-(20) literally: <n, a/|a|> >= cos(mu), with a the site
  /// acceleration without gravity. Undefined at a = 0 (here |a| is regularised
  /// by 1e-6 m/s^2, so a blade at rest violates it), and cos(mu) is not the
  /// cone's cos(atan mu) = 1/sqrt(1+mu^2). Offered to reproduce the paper.
  kPaperEq20,
};

/// kPhysical's rounding of the cone's apex, m/s^2 (and its square).
inline constexpr double kConeApexSmoothing = 1e-2;
inline constexpr double kConeApexSmoothing2 = kConeApexSmoothing * kConeApexSmoothing;

/// Rows of the cone constraint for each model; every row must be >= 0.
inline int ConeRowCount(ConeModel model) {
  switch (model) {
    case ConeModel::kPhysical: return 2;
    case ConeModel::kPyramid: return 5;
    case ConeModel::kPaperEq20: return 1;
  }
  return 0;
}

/// Parses "physical", "pyramid", "paper"; false if unknown.
bool ParseConeModel(const std::string& name, ConeModel* model);
const char* ConeModelName(ConeModel model);

/// Evaluates the cone rows (>= 0 inside) for a blade at orientation `R_WS`
/// (its z column is the blade normal) accelerating at `a_WS` (m/s^2, world,
/// without gravity) under gravity `g_W` (m/s^2). `rows` has ConeRowCount(model)
/// entries; units are m/s^2, or dimensionless for kPaperEq20.
template <typename T>
void FrictionConeRows(ConeModel model, double mu, const Mat3<T>& R_WS, const Vec3<T>& a_WS,
                      const Eigen::Vector3d& g_W, T* rows) {
  using std::cos;
  using std::sqrt;
  switch (model) {
    case ConeModel::kPhysical: {
      const Vec3<T> f = a_WS - g_W.template cast<T>();
      const T f_n = R_WS.col(2).dot(f);
      rows[0] = f_n;
      rows[1] = T(std::sqrt(1 + mu * mu)) * f_n - sqrt(f.squaredNorm() + T(kConeApexSmoothing2));
      return;
    }
    case ConeModel::kPyramid: {
      const Vec3<T> f_B = R_WS.transpose() * (a_WS - g_W.template cast<T>());
      const T mu_fz = T(mu) * f_B[2];
      rows[0] = f_B[2];
      rows[1] = mu_fz - f_B[0];
      rows[2] = mu_fz + f_B[0];
      rows[3] = mu_fz - f_B[1];
      rows[4] = mu_fz + f_B[1];
      return;
    }
    case ConeModel::kPaperEq20: {
      constexpr double kRegularisation = 1e-12;  // (1e-6 m/s^2)^2
      const T norm = sqrt(a_WS.squaredNorm() + T(kRegularisation));
      rows[0] = R_WS.col(2).dot(a_WS) / norm - T(cos(mu));
      return;
    }
  }
}

/// Angle between the required contact force a - g and the blade normal, rad
/// (pi when the force points out of the blade's face). The physical cone holds
/// iff this is at most atan(mu); judges and reports use it.
double ContactForceAngle(const Eigen::Matrix3d& R_WS, const Eigen::Vector3d& a_WS,
                         const Eigen::Vector3d& g_W);

/// True if every row of `model` is >= -tolerance.
bool InsideFrictionCone(ConeModel model, double mu, const Eigen::Matrix3d& R_WS,
                        const Eigen::Vector3d& a_WS, const Eigen::Vector3d& g_W,
                        double tolerance = 0);

}  // namespace spatula::planner
