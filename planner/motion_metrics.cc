#include "planner/motion_metrics.h"

#include <algorithm>
#include <cmath>

namespace spatula::planner {

void InterpolateNodeTrajectory(const NodeTrajectory& traj, double t_s, JointVec<double>* q, JointVec<double>* qd) {
  const int n = traj.num_nodes();
  if (n == 1 || traj.T <= 0) {
    *q = traj.q.row(0).transpose();
    *qd = traj.qd.row(0).transpose();
    return;
  }
  const double h = traj.T / (n - 1);
  const double t = std::clamp(t_s, 0.0, traj.T);
  const int k = std::min(n - 2, static_cast<int>(std::floor(t / h)));
  const double s = std::clamp((t - k * h) / h, 0.0, 1.0);
  const JointVec<double> q0 = traj.q.row(k).transpose(), q1 = traj.q.row(k + 1).transpose();
  const JointVec<double> v0 = traj.qd.row(k).transpose() * h, v1 = traj.qd.row(k + 1).transpose() * h;
  // Cubic Hermite basis and its derivative in s.
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
  *q = h00 * q0 + h10 * v0 + h01 * q1 + h11 * v1;
  *qd = (d00 * q0 + d10 * v0 + d01 * q1 + d11 * v1) / h;
}

SegmentMotion MeasureSegmentMotion(const RobotModel& robot, const NodeTrajectory& traj, int samples_per_interval) {
  SegmentMotion m;
  m.duration_s = traj.T;
  const int n = traj.num_nodes();
  if (n == 0) return m;
  const int samples = std::max(1, samples_per_interval) * std::max(1, n - 1);
  Vec3<double> p_prev = Vec3<double>::Zero(), p_first = Vec3<double>::Zero();
  Mat3<double> R;
  JointVec<double> q, qd, q_prev;
  for (int i = 0; i <= samples; ++i) {
    const double t = traj.T * i / samples;
    InterpolateNodeTrajectory(traj, t, &q, &qd);
    Vec3<double> p;
    robot.SitePose(q, &p, &R);
    if (i == 0) {
      p_first = p;
      m.blade_min_x_m = p.x();
      m.blade_max_z_m = p.z();
    } else {
      // Joint and blade paths as the sum of small chords: converges to the
      // integrals of |qd| and |v| as the samples get dense.
      m.joint_path_rad += (q - q_prev).cwiseAbs();
      m.blade_path_m += (p - p_prev).norm();
      m.blade_min_x_m = std::min(m.blade_min_x_m, p.x());
      m.blade_max_z_m = std::max(m.blade_max_z_m, p.z());
    }
    q_prev = q;
    p_prev = p;
  }
  m.joint_net_rad = (traj.q.row(n - 1) - traj.q.row(0)).transpose().cwiseAbs();
  m.blade_straight_m = (p_prev - p_first).norm();
  m.arm_path_rad = m.joint_path_rad.head<3>().sum();
  m.arm_net_rad = m.joint_net_rad.head<3>().sum();
  m.wrist_path_rad = m.joint_path_rad.tail<3>().sum();
  m.wrist_net_rad = m.joint_net_rad.tail<3>().sum();
  return m;
}

}  // namespace spatula::planner
