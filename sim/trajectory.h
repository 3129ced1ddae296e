#pragma once

#include <string>
#include <vector>

#include "common/node_trajectory.h"
#include "common/joints.h"

namespace spatula::sim {

/// The arm's desired state at one time.
struct TrajectorySample {
  JointVec<double> q = JointVec<double>::Zero();    ///< joint angles, size 6, rad
  JointVec<double> qd = JointVec<double>::Zero();   ///< joint speeds, size 6, rad/s
  JointVec<double> qdd = JointVec<double>::Zero();  ///< joint accelerations, size 6, rad/s^2
  JointVec<double> u = JointVec<double>::Zero();    ///< planned torques, size 6, N m
};

/// Where one segment lies on the trajectory's time axis.
struct TrajectorySegment {
  std::string name;     ///< the planner's segment name (go_to, scoop, ...)
  double start_s = 0;   ///< start time on the whole trajectory, s
  double duration_s = 0;
  double end_s() const { return start_s + duration_s; }
};

/// A joint trajectory made of collocation segments laid end to end in time.
/// Between two nodes q is the cubic Hermite interpolant of (q, qd) at the
/// nodes, the same cubic the Hermite-Simpson transcription (eqs. 8-9) assumes;
/// qd and qdd are its derivatives and u is linear between nodes. Before the
/// start it holds the first node, after the end (or after HoldFrom) the last
/// state, both with qd = qdd = 0 and the torque u of the held node.
class JointTrajectory {
 public:
  /// Appends `traj` (at least 2 nodes, T > 0) after the current end.
  void Append(const std::string& name, const NodeTrajectory& traj);

  /// From then on the trajectory holds its state at `t_s` (at rest). Used to
  /// stop a motion short, e.g. a scoop truncated at 30 %.
  void HoldFrom(double t_s);

  /// Desired state at time `t_s` (s, from the start of the first segment).
  TrajectorySample Sample(double t_s) const;

  /// Total duration of the segments, s (HoldFrom does not change it).
  double duration_s() const { return duration_s_; }
  const std::vector<TrajectorySegment>& segments() const { return segments_; }
  /// Index of the segment whose [start, end) holds `t_s` (clamped), -1 if empty.
  int SegmentAt(double t_s) const;
  /// Index of the segment named `name`, -1 if none.
  int FindSegment(const std::string& name) const;
  bool empty() const { return segments_.empty(); }

 private:
  TrajectorySample SampleInSegment(int k, double t_s) const;
  std::vector<TrajectorySegment> segments_;
  std::vector<NodeTrajectory> nodes_;
  double duration_s_ = 0;
  double hold_from_s_ = -1;  ///< < 0: no hold
};

}  // namespace spatula::sim
