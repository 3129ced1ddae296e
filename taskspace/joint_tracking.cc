#include "taskspace/joint_tracking.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "planner/inverse_kinematics.h"

namespace spatula::taskspace {
namespace {

// The largest joint move between two samples over what the speed limit allows.
double JumpRatio(const planner::PlannerWorld& world, const JointVec<double>& a, const JointVec<double>& b,
                 double dt, int* joint) {
  const JointVec<double> ratio = ((b - a).cwiseAbs().array() / (world.qd_limit_rad_s.array() * dt)).matrix();
  return ratio.maxCoeff(joint);
}

// Why a sample has no solution in the joint ranges: the same IK with the
// ranges lifted, from the previous sample. When it reaches the pose, the
// joint it takes furthest out of its range (less the IK's margin inside it)
// is the limit that blocks it.
std::string BeyondRange(const planner::PlannerWorld& world, const planner::SitePoseTarget& target,
                        const JointVec<double>& previous, planner::IkOptions options) {
  constexpr double kLiftedRangeRad = 2 * 3.14159265358979;
  const double margin = options.joint_margin_rad;
  options.joint_margin_rad = -kLiftedRangeRad;
  const planner::IkResult free = planner::SolveInverseKinematics(world.robot, target, previous, options);
  if (!free.success) return "; unreachable even without the joint ranges";
  const JointVec<double> q_min = world.robot.q_min(), q_max = world.robot.q_max();
  int worst = -1;
  double worst_out = 0;
  for (int j = 0; j < kNumJoints; ++j) {
    const double out = std::max(q_min[j] + margin - free.q[j], free.q[j] - (q_max[j] - margin));
    if (out > worst_out) {
      worst_out = out;
      worst = j;
    }
  }
  if (worst < 0) return "";
  return fmt::format("; the pose needs joint {} at {:.3f} rad, outside its range [{:.3f}, {:.3f}] rad (less the IK's "
                     "{:g} rad margin)",
                     worst + 1, free.q[worst], q_min[worst], q_max[worst], margin);
}

// Central differences of q for qd and qdd, at rest at both ends.
void Differentiate(double dt, NodeTrajectory* traj) {
  const int n = traj->num_nodes();
  traj->qd.setZero(n, kNumJoints);
  traj->qdd.setZero(n, kNumJoints);
  for (int k = 1; k + 1 < n; ++k) {
    traj->qd.row(k) = (traj->q.row(k + 1) - traj->q.row(k - 1)) / (2 * dt);
    traj->qdd.row(k) = (traj->q.row(k + 1) - 2 * traj->q.row(k) + traj->q.row(k - 1)) / (dt * dt);
  }
  // One-sided second differences at the ends (the speed there is zero).
  if (n >= 4) {
    traj->qdd.row(0) = (2 * traj->q.row(0) - 5 * traj->q.row(1) + 4 * traj->q.row(2) - traj->q.row(3)) / (dt * dt);
    traj->qdd.row(n - 1) =
        (2 * traj->q.row(n - 1) - 5 * traj->q.row(n - 2) + 4 * traj->q.row(n - 3) - traj->q.row(n - 4)) / (dt * dt);
  }
}

}  // namespace

bool JointTrackingOptions::IsValid(std::string* error) const {
  auto fail = [&](const std::string& why) {
    if (error != nullptr) *error = why;
    return false;
  };
  if (!(step_s > 0 && step_s <= 0.05)) return fail(fmt::format("step_s = {:g} s must be in (0, 0.05]", step_s));
  if (!(position_tolerance_m > 0) || !(orientation_tolerance_rad > 0)) return fail("IK tolerances must be > 0");
  if (restarts < 1) return fail(fmt::format("restarts = {} must be >= 1", restarts));
  if (!(max_jump_factor >= 1)) return fail(fmt::format("max_jump_factor = {:g} must be >= 1", max_jump_factor));
  if (node_stride < 1) return fail(fmt::format("node_stride = {} must be >= 1", node_stride));
  return true;
}

JointTracking TrackBladeCurve(const planner::PlannerWorld& world, const BladePath& path, double T_s,
                              const JointVec<double>& q_start, const std::string& name,
                              const JointTrackingOptions& options) {
  JointTracking out;
  // A whole number of strides of about step_s each.
  const int stride = options.node_stride;
  const int intervals = stride * std::max(1, static_cast<int>(std::ceil(T_s / (options.step_s * stride) - 1e-9)));
  const double dt = T_s / intervals;
  out.num_samples = intervals + 1;
  out.step_s = dt;
  NodeTrajectory& traj = out.samples;
  traj.T = T_s;
  traj.alpha.setZero();
  traj.q.resize(out.num_samples, kNumJoints);
  traj.q.row(0) = q_start.transpose();
  planner::IkOptions continuation;
  continuation.position_tolerance_m = options.position_tolerance_m;
  continuation.orientation_tolerance_rad = options.orientation_tolerance_rad;
  continuation.max_attempts = 1;
  planner::IkOptions restart = continuation;
  restart.max_attempts = options.restarts;
  restart.seed_spread_rad = options.seed_spread_rad;
  for (int k = 1; k < out.num_samples; ++k) {
    const double t = k * dt;
    const BladePose target = path(MinJerk(t, T_s).s);
    const JointVec<double> previous = traj.q.row(k - 1).transpose();
    // From the previous sample, extrapolated by its step: continuity.
    JointVec<double> seed = previous;
    if (k >= 2) seed += previous - traj.q.row(k - 2).transpose();
    int joint = 0;
    planner::IkResult ik = planner::SolveInverseKinematics(world.robot, target, seed, continuation);
    if (!ik.success || JumpRatio(world, previous, ik.q, dt, &joint) > options.max_jump_factor) {
      ++out.ik_restarts;
      ik = planner::SolveInverseKinematics(world.robot, target, previous, restart);
    }
    const std::string where = fmt::format("at sample {} of {} (t={:.3f} s, {})", k, out.num_samples - 1, t, name);
    if (!ik.success) {
      out.failed_sample = k;
      out.message = fmt::format("IK failed {}: no solution within {:g} m / {:g} rad after {} starts (closest: {:.2f} mm, {:.2f} mrad){}",
                                where, options.position_tolerance_m, options.orientation_tolerance_rad,
                                1 + options.restarts, ik.position_error_m * 1e3, ik.orientation_error_rad * 1e3,
                                BeyondRange(world, target, previous, continuation));
      return out;
    }
    const double jump = JumpRatio(world, previous, ik.q, dt, &joint);
    if (jump > options.max_jump_factor) {
      out.failed_sample = k;
      out.message = fmt::format("IK jumped {}: joint {} moved {:.3f} rad in one {:.2f} ms step, {:.1f} times what its "
                                "speed limit {:.2f} rad/s allows (the only solutions are on another branch)",
                                where, joint + 1, std::abs(ik.q[joint] - previous[joint]), dt * 1e3, jump,
                                world.qd_limit_rad_s[joint]);
      return out;
    }
    traj.q.row(k) = ik.q.transpose();
  }
  Differentiate(dt, &traj);
  traj.u.resize(out.num_samples, kNumJoints);
  for (int k = 0; k < out.num_samples; ++k) {
    traj.u.row(k) = world.robot
                        .InverseDynamics<double>(traj.q.row(k).transpose(), traj.qd.row(k).transpose(),
                                                 traj.qdd.row(k).transpose())
                        .transpose();
  }
  out.success = true;
  return out;
}

NodeTrajectory Decimate(const NodeTrajectory& samples, int stride) {
  const int n = samples.num_nodes();
  std::vector<int> rows;
  for (int k = 0; k < n - 1; k += stride) rows.push_back(k);
  rows.push_back(n - 1);
  NodeTrajectory out;
  out.T = samples.T;
  out.alpha = samples.alpha;
  const int m = static_cast<int>(rows.size());
  out.q.resize(m, kNumJoints);
  out.qd.resize(m, kNumJoints);
  out.qdd.resize(m, kNumJoints);
  out.u.resize(m, kNumJoints);
  for (int i = 0; i < m; ++i) {
    out.q.row(i) = samples.q.row(rows[i]);
    out.qd.row(i) = samples.qd.row(rows[i]);
    out.qdd.row(i) = samples.qdd.row(rows[i]);
    out.u.row(i) = samples.u.row(rows[i]);
  }
  return out;
}

}  // namespace spatula::taskspace
