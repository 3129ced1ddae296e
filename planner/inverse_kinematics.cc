#include "planner/inverse_kinematics.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>
#include <vector>

#include <Eigen/Geometry>
#include <nlopt.hpp>

namespace spatula::planner {

SitePoseTarget FlatFacingAway(const Eigen::Vector3d& p_WS) {
  SitePoseTarget goal;
  goal.p_WS = p_WS;
  goal.R_WS = Eigen::AngleAxisd(std::atan2(p_WS.y(), p_WS.x()), Eigen::Vector3d::UnitZ()).matrix();
  return goal;
}

namespace {

// Weight of the orientation term 3 - tr(R*^T R) ~ theta^2 against the squared
// position error: 1 mrad counts like 0.1 mm.
constexpr double kOrientationWeight = 0.01;
// A faint pull toward the seed picks the nearest branch among exact solutions.
constexpr double kSeedWeight = 1e-7;

struct Problem {
  const RobotModel* robot;
  const SitePoseTarget* target;
  JointVec<double> seed;
};

double Objective(unsigned n, const double* x, double* grad, void* data) {
  const Problem& p = *static_cast<const Problem*>(data);
  const JointVec<double> q = Eigen::Map<const JointVec<double>>(x);
  Vec3<double> p_WS;
  Mat3<double> R_WS;
  p.robot->SitePose<double>(q, &p_WS, &R_WS);
  const Eigen::Vector3d dp = p_WS - p.target->p_WS;
  const Eigen::Matrix3d M = R_WS * p.target->R_WS.transpose();
  const double f = dp.squaredNorm() + kOrientationWeight * (3.0 - M.trace()) +
                   kSeedWeight * (q - p.seed).squaredNorm();
  if (grad != nullptr) {
    const Eigen::Matrix<double, 6, kNumJoints> J = p.robot->SiteJacobian(q);
    const Eigen::Vector3d w(M(1, 2) - M(2, 1), M(2, 0) - M(0, 2), M(0, 1) - M(1, 0));
    for (int j = 0; j < kNumJoints; ++j) {
      grad[j] = 2 * dp.dot(J.block<3, 1>(0, j)) - kOrientationWeight * w.dot(J.block<3, 1>(3, j)) +
                2 * kSeedWeight * (q[j] - p.seed[j]);
    }
  }
  return f;
}

}  // namespace

IkResult SolveInverseKinematics(const RobotModel& robot, const SitePoseTarget& target,
                                const JointVec<double>& q_seed, const IkOptions& options) {
  IkResult best;
  best.position_error_m = INFINITY;
  JointVec<double> lo = robot.q_min().array() + options.joint_margin_rad;
  JointVec<double> hi = robot.q_max().array() - options.joint_margin_rad;
  Problem problem{&robot, &target, q_seed.cwiseMax(lo).cwiseMin(hi)};
  std::mt19937 rng(options.random_seed);
  std::uniform_real_distribution<double> spread(-options.seed_spread_rad, options.seed_spread_rad);
  double best_distance = INFINITY;
  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    JointVec<double> start = problem.seed;
    if (attempt > 0) {
      for (int j = 0; j < kNumJoints; ++j) start[j] += spread(rng) * (1 + attempt / 4);
      start = start.cwiseMax(lo).cwiseMin(hi);
    }
    nlopt::opt opt(nlopt::LD_LBFGS, kNumJoints);
    opt.set_lower_bounds(std::vector<double>(lo.data(), lo.data() + kNumJoints));
    opt.set_upper_bounds(std::vector<double>(hi.data(), hi.data() + kNumJoints));
    opt.set_min_objective(Objective, &problem);
    opt.set_ftol_abs(1e-16);
    opt.set_xtol_rel(1e-12);
    opt.set_maxeval(1000);
    std::vector<double> x(start.data(), start.data() + kNumJoints);
    double f = 0;
    try {
      opt.optimize(x, f);
    } catch (const std::exception&) {
      // NLopt throws on round-off near convergence; the point is still usable.
    }
    const JointVec<double> q = Eigen::Map<const JointVec<double>>(x.data());
    Vec3<double> p_WS;
    Mat3<double> R_WS;
    robot.SitePose<double>(q, &p_WS, &R_WS);
    const double pos_err = (p_WS - target.p_WS).norm();
    const double cos_angle = std::clamp(((R_WS * target.R_WS.transpose()).trace() - 1) / 2, -1.0, 1.0);
    const double rot_err = std::acos(cos_angle);
    const bool ok = pos_err <= options.position_tolerance_m && rot_err <= options.orientation_tolerance_rad;
    const double distance = (q - problem.seed).norm();
    // Prefer a valid solution; among valid ones, the closest to the seed.
    const bool better = ok ? (!best.success || distance < best_distance)
                           : (!best.success && pos_err + 0.1 * rot_err <
                                                   best.position_error_m + 0.1 * best.orientation_error_rad);
    if (better) {
      best.success = ok;
      best.q = q;
      best.position_error_m = pos_err;
      best.orientation_error_rad = rot_err;
      best_distance = distance;
    }
    if (best.success && attempt >= 1) break;
  }
  std::ostringstream msg;
  msg << (best.success ? "reached" : "unreachable") << " (position error " << best.position_error_m * 1e3
      << " mm, orientation error " << best.orientation_error_rad * 1e3 << " mrad)";
  best.message = msg.str();
  return best;
}

}  // namespace spatula::planner
