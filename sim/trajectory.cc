#include "sim/trajectory.h"

#include <algorithm>
#include <cmath>

#include "common/demand.h"

namespace spatula::sim {

void JointTrajectory::Append(const std::string& name, const NodeTrajectory& traj) {
  SPATULA_DEMAND(traj.num_nodes() >= 2);
  SPATULA_DEMAND(traj.T > 0 && std::isfinite(traj.T));
  SPATULA_DEMAND(traj.qd.rows() == traj.num_nodes() && traj.qdd.rows() == traj.num_nodes() &&
                 traj.u.rows() == traj.num_nodes());
  segments_.push_back({name, duration_s_, traj.T});
  nodes_.push_back(traj);
  duration_s_ += traj.T;
}

void JointTrajectory::HoldFrom(double t_s) { hold_from_s_ = std::max(0.0, t_s); }

int JointTrajectory::SegmentAt(double t_s) const {
  if (segments_.empty()) return -1;
  for (int k = 0; k < static_cast<int>(segments_.size()); ++k) {
    if (t_s < segments_[k].end_s()) return k;
  }
  return static_cast<int>(segments_.size()) - 1;
}

int JointTrajectory::FindSegment(const std::string& name) const {
  for (int k = 0; k < static_cast<int>(segments_.size()); ++k) {
    if (segments_[k].name == name) return k;
  }
  return -1;
}

TrajectorySample JointTrajectory::SampleInSegment(int k, double t_s) const {
  const NodeTrajectory& n = nodes_[k];
  const int intervals = n.num_nodes() - 1;
  const double h = n.T / intervals;
  const double tau = std::clamp(t_s - segments_[k].start_s, 0.0, n.T);
  // Interval i with local coordinate s in [0, 1]; the last node belongs to
  // the last interval.
  const int i = std::min(static_cast<int>(std::floor(tau / h)), intervals - 1);
  const double s = std::clamp(tau / h - i, 0.0, 1.0);
  const double s2 = s * s, s3 = s2 * s;

  // Cubic Hermite basis and its first two derivatives with respect to s.
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s, h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
  const double dd00 = 12 * s - 6, dd10 = 6 * s - 4, dd01 = -12 * s + 6, dd11 = 6 * s - 2;

  const JointVec<double> q0 = n.q.row(i).transpose(), q1 = n.q.row(i + 1).transpose();
  const JointVec<double> v0 = n.qd.row(i).transpose(), v1 = n.qd.row(i + 1).transpose();
  TrajectorySample out;
  out.q = h00 * q0 + h10 * h * v0 + h01 * q1 + h11 * h * v1;
  out.qd = (d00 * q0 + d01 * q1) / h + d10 * v0 + d11 * v1;
  out.qdd = (dd00 * q0 + dd01 * q1) / (h * h) + (dd10 * v0 + dd11 * v1) / h;
  out.u = (1 - s) * n.u.row(i).transpose() + s * n.u.row(i + 1).transpose();
  // Exactly the node values at the nodes (no round-off from the basis).
  if (s == 0.0) {
    out.q = q0;
    out.qd = v0;
  } else if (s == 1.0) {
    out.q = q1;
    out.qd = v1;
  }
  return out;
}

TrajectorySample JointTrajectory::Sample(double t_s) const {
  SPATULA_DEMAND(!segments_.empty());
  const double end = hold_from_s_ >= 0 ? std::min(hold_from_s_, duration_s_) : duration_s_;
  if (t_s < 0 || t_s >= end) {
    // Hold at rest: the first node before the start, the end state after it
    // (SegmentAt clamps the very end to the last segment).
    TrajectorySample held = t_s < 0 ? SampleInSegment(0, 0.0) : SampleInSegment(SegmentAt(end), end);
    held.qd.setZero();
    held.qdd.setZero();
    return held;
  }
  return SampleInSegment(SegmentAt(t_s), t_s);
}

}  // namespace spatula::sim
