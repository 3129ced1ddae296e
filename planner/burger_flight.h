#pragma once

#include <cmath>

#include <Eigen/Core>

#include "planner/robot_model.h"
#include "planner/types.h"

namespace spatula::planner {

/// The burger's free flight from the instant it leaves the blade to the
/// instant its centre comes down to `z_land_m` (Section II-D2: "the take-off
/// angular velocity from the spatula is crucial for a perfect landing").
/// World frame W; burger frame B with z the top-face normal.
template <typename T>
struct BurgerFlight {
  Vec3<T> p_W;       ///< burger centre at take-off, m
  Vec3<T> v_W;       ///< its velocity, m/s
  Vec3<T> w_W;       ///< angular velocity, rad/s (constant in flight)
  T flight_s;        ///< time to touchdown, s
  Vec3<T> p_land_W;  ///< centre at touchdown, m
  Vec3<T> n_land_W;  ///< top-face normal at touchdown (unit)
};

/// Release model: the burger rides flat on the blade at `p_SB` (blade frame,
/// m: its centre, including the half thicknesses along the normal) and leaves
/// with the velocity of that point of the blade and the blade's angular
/// velocity; then it flies ballistically under gravity `g_W` (m/s^2, along
/// -z) and turns at constant angular velocity (a thin disc spun about a
/// diameter, a principal axis). Touchdown is when the centre reaches
/// `z_land_m` (world z, m; a flat landing: grill plus half the thickness).
template <typename T>
BurgerFlight<T> PredictBurgerFlight(const SiteMotion<T>& site, const Eigen::Vector3d& p_SB, double z_land_m,
                                    const Eigen::Vector3d& g_W) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  BurgerFlight<T> f;
  const Vec3<T> r_W = site.R_WS * p_SB.template cast<T>();
  f.p_W = site.p_WS + r_W;
  f.v_W = site.v_WS + site.w_WS.cross(r_W);
  f.w_W = site.w_WS;
  // Fall from p_z to z_land: p_z + v_z t - g t^2 / 2 = z_land, the later root.
  // Below the landing height (never at a sound release) the root is clamped
  // to the apex so that the rows stay defined.
  const double g = -g_W.z();
  const T drop = f.p_W.z() - z_land_m;
  T disc = f.v_W.z() * f.v_W.z() + 2.0 * g * drop;
  if (ValueOf(disc) < 1e-8) disc = T(1e-8);
  f.flight_s = (f.v_W.z() + sqrt(disc)) / g;
  const T& t = f.flight_s;
  f.p_land_W = f.p_W + f.v_W * t;
  f.p_land_W.z() = T(z_land_m);
  // Rodrigues' rotation of the normal by w t, written with sin(x)/x and
  // (1 - cos x)/x^2 factors times t so that it stays smooth as |w| -> 0
  // (regularised by 1e-12 (rad/s)^2).
  const Vec3<T> n = site.R_WS.col(2);
  const T w2 = site.w_WS.squaredNorm() + 1e-12;
  const T w = sqrt(w2);
  const T angle = w * t;
  const T c = cos(angle), s = sin(angle);
  f.n_land_W = n * c + site.w_WS.cross(n) * (s / w) + site.w_WS * (site.w_WS.dot(n) * (1.0 - c) / w2);
  return f;
}

}  // namespace spatula::planner
