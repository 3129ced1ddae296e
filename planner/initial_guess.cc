#include "planner/initial_guess.h"

#include <algorithm>

#include <Eigen/Dense>

#include "common/demand.h"

namespace spatula::planner {

BezierCoeffs BlendControlPoints(const JointVec<double>& q_start, const JointVec<double>& qd_start,
                                const JointVec<double>& q_goal, double T) {
  BezierCoeffs alpha;
  const JointVec<double> a1 = q_start + T * qd_start / kBezierDegree;
  alpha.row(0) = q_start.transpose();
  alpha.row(1) = a1.transpose();
  alpha.row(2) = a1.transpose();
  alpha.row(3) = (0.5 * (a1 + q_goal)).transpose();
  alpha.row(4) = q_goal.transpose();
  alpha.row(5) = q_goal.transpose();
  alpha.row(6) = q_goal.transpose();
  return alpha;
}

BezierCoeffs FitControlPoints(const JointVec<double>& q_start, const JointVec<double>& qd_start,
                              const std::vector<double>& s, const std::vector<JointVec<double>>& waypoints,
                              double T, bool end_at_rest) {
  SPATULA_DEMAND(s.size() == waypoints.size() && !s.empty());
  BezierCoeffs alpha = BezierCoeffs::Zero();
  alpha.row(0) = q_start.transpose();
  alpha.row(1) = (q_start + T * qd_start / kBezierDegree).transpose();
  // Unknowns alpha_2..alpha_6; at rest alpha_5 and alpha_6 are one unknown.
  const int free = end_at_rest ? 4 : 5;
  auto column = [end_at_rest](int k) { return (end_at_rest && k == 6) ? 3 : k - 2; };
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(s.size(), free);
  Eigen::MatrixXd b(s.size(), kNumJoints);
  for (size_t r = 0; r < s.size(); ++r) {
    const BernsteinBasis B = EvaluateBernstein(s[r]);
    for (int k = 2; k < kBezierCoeffs; ++k) A(r, column(k)) += B.b[k];
    b.row(r) = waypoints[r].transpose() - B.b[0] * alpha.row(0) - B.b[1] * alpha.row(1);
  }
  // A tiny ridge keeps the fit determined with few waypoints.
  const Eigen::MatrixXd AtA = A.transpose() * A + 1e-9 * Eigen::MatrixXd::Identity(free, free);
  const Eigen::MatrixXd x = AtA.ldlt().solve(A.transpose() * b);
  for (int k = 2; k < kBezierCoeffs; ++k) alpha.row(k) = x.row(column(k));
  return alpha;
}

NodeTrajectory TrajectoryFromControlPoints(const RobotModel& robot, int num_nodes,
                                           const BezierCoeffs& alpha, double T) {
  NodeTrajectory traj;
  traj.q.resize(num_nodes, kNumJoints);
  traj.qd.resize(num_nodes, kNumJoints);
  traj.qdd.resize(num_nodes, kNumJoints);
  traj.u.resize(num_nodes, kNumJoints);
  traj.alpha = alpha;
  traj.T = T;
  for (int i = 0; i < num_nodes; ++i) {
    const BernsteinBasis B = EvaluateBernstein(static_cast<double>(i) / (num_nodes - 1));
    JointVec<double> q = JointVec<double>::Zero(), qd = q, qdd = q;
    for (int k = 0; k < kBezierCoeffs; ++k) {
      q += B.b[k] * alpha.row(k).transpose();
      qd += B.db[k] / T * alpha.row(k).transpose();
      qdd += B.ddb[k] / (T * T) * alpha.row(k).transpose();
    }
    traj.q.row(i) = q.transpose();
    traj.qd.row(i) = qd.transpose();
    traj.qdd.row(i) = qdd.transpose();
    traj.u.row(i) = robot.InverseDynamics<double>(q, qd, qdd).transpose();
  }
  return traj;
}

double GuessDuration(const JointVec<double>& q_start, const JointVec<double>& q_goal,
                     const JointVec<double>& qd_limit, double speed_fraction, double t_min,
                     double t_max) {
  constexpr double kPeakSpeedFactor = 1.9;
  double T = t_min;
  for (int j = 0; j < kNumJoints; ++j) {
    T = std::max(T, kPeakSpeedFactor * std::abs(q_goal[j] - q_start[j]) / (speed_fraction * qd_limit[j]));
  }
  return std::min(T, t_max);
}

}  // namespace spatula::planner
