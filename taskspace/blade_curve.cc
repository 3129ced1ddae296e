#include "taskspace/blade_curve.h"

#include <algorithm>
#include <cmath>

namespace spatula::taskspace {
namespace {

// Steps of the central differences in s: the position's second difference
// loses about eps / h^2 ~ 1e-8 of its value at 1e-4; the angular
// acceleration is a difference of differences, so its step is larger.
constexpr double kPositionStep = 1e-4;
constexpr double kAngularStep = 1e-3;

// d/ds of the orientation at s, as the world-frame angular rate per unit s.
Eigen::Vector3d AngularRateInS(const BladePath& path, double s) {
  const Eigen::Matrix3d R_plus = path(s + kAngularStep).R_WS, R_minus = path(s - kAngularStep).R_WS;
  return RotationVector(R_plus * R_minus.transpose()) / (2 * kAngularStep);
}

}  // namespace

TimeScaling MinJerk(double t_s, double T_s) {
  const double r = std::clamp(t_s / T_s, 0.0, 1.0);
  const double r2 = r * r, r3 = r2 * r;
  TimeScaling out;
  out.s = r3 * (10 - 15 * r + 6 * r2);
  out.sd = 30 * r2 * (1 - 2 * r + r2) / T_s;
  out.sdd = 60 * r * (1 - 3 * r + 2 * r2) / (T_s * T_s);
  return out;
}

Eigen::Vector3d RotationVector(const Eigen::Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.axis() * aa.angle();
}

Eigen::Matrix3d GeodesicRotation(const Eigen::Matrix3d& R0, const Eigen::Matrix3d& R1, double s) {
  const Eigen::AngleAxisd rel(R0.transpose() * R1);
  return R0 * Eigen::AngleAxisd(s * rel.angle(), rel.axis()).toRotationMatrix();
}

planner::SiteMotion<double> BladeMotionAt(const BladePath& path, double T_s, double t_s) {
  const TimeScaling ts = MinJerk(t_s, T_s);
  const double s = ts.s, h = kPositionStep;
  const BladePose mid = path(s), plus = path(s + h), minus = path(s - h);
  // Chain rule: v = p' sd, a = p'' sd^2 + p' sdd, with ' = d/ds.
  const Eigen::Vector3d dp = (plus.p_WS - minus.p_WS) / (2 * h);
  const Eigen::Vector3d ddp = (plus.p_WS - 2 * mid.p_WS + minus.p_WS) / (h * h);
  const Eigen::Vector3d w_s = AngularRateInS(path, s);
  const Eigen::Vector3d dw_s = (AngularRateInS(path, s + kAngularStep) - AngularRateInS(path, s - kAngularStep)) /
                               (2 * kAngularStep);
  planner::SiteMotion<double> m;
  m.p_WS = mid.p_WS;
  m.R_WS = mid.R_WS;
  m.v_WS = dp * ts.sd;
  m.a_WS = ddp * ts.sd * ts.sd + dp * ts.sdd;
  m.w_WS = w_s * ts.sd;
  m.alpha_WS = dw_s * ts.sd * ts.sd + w_s * ts.sdd;
  return m;
}

BladePath StraightPath(const BladePose& from, const BladePose& to, double rise_m) {
  return [from, to, rise_m](double s) {
    BladePose pose;
    pose.p_WS = from.p_WS + s * (to.p_WS - from.p_WS);
    pose.p_WS.z() += rise_m * 6.75 * s * s * (1 - s);
    pose.R_WS = GeodesicRotation(from.R_WS, to.R_WS, s);
    return pose;
  };
}

}  // namespace spatula::taskspace
