#include "taskspace/task_space_plan.h"

#include <chrono>

#include <fmt/format.h>

#include "taskspace/joint_limit_check.h"

namespace spatula::taskspace {

JointVec<double> EndAngles(const NodeTrajectory& traj) { return traj.q.row(traj.num_nodes() - 1).transpose(); }

TaskSegment PlanTaskSegment(const planner::PlannerWorld& world, const CurveNlp& nlp, const JointVec<double>& q_start,
                            const JointTrackingOptions& tracking) {
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&t0] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  TaskSegment out;
  out.name = nlp.name;
  // The optimal blade curve.
  const CurveSolution curve = SolveCurveNlp(nlp);
  out.evaluations = curve.evaluations;
  out.curve_time_s = curve.solve_time_s;
  out.T_s = curve.T_s;
  out.curve = curve.path;
  if (!curve.success) {
    out.status = kCurveInfeasible;
    out.message = fmt::format("task_space: {}: {}", nlp.name, curve.message);
    out.solve_time_s = elapsed();
    return out;
  }
  // Its joint trajectory at the tracking rate.
  out.tracking = TrackBladeCurve(world, curve.path, curve.T_s, q_start, nlp.name, tracking);
  if (!out.tracking.success) {
    out.status = kIkFailed;
    out.message = "task_space: " + out.tracking.message;
    out.solve_time_s = elapsed();
    return out;
  }
  // The limits the curve's NLP never saw.
  const LimitCheck check = CheckJointLimits(world, out.tracking.samples, nlp.name);
  out.trajectory = Decimate(out.tracking.samples, tracking.node_stride);
  out.solve_time_s = elapsed();
  if (!check.ok) {
    out.status = kLimitBroken;
    out.message = "task_space: " + check.message;
    return out;
  }
  out.success = true;
  out.status = kPlanned;
  out.message = fmt::format("{} planned in task space: T = {:.3f} s, {} IK samples ({} restarted)", nlp.name,
                            curve.T_s, out.tracking.num_samples, out.tracking.ik_restarts);
  return out;
}

TaskSpacePlan PlanPickupAndFlipInTaskSpace(const BehaviorContext& context, const JointVec<double>& q_start,
                                           const Eigen::Vector2d& aim_offset_W, const JointTrackingOptions& tracking,
                                           bool with_turn_back) {
  const planner::PlannerWorld& world = *context.world;
  TaskSpacePlan plan;
  JointVec<double> q = q_start;
  // Each sub-behaviour's curve starts at the pose the previous one ended in.
  auto run = [&](const CurveNlp& nlp) {
    TaskSegment s = PlanTaskSegment(world, nlp, q, tracking);
    plan.solve_time_s += s.solve_time_s;
    const bool ok = s.success;
    if (ok) q = EndAngles(s.tracking.samples);
    if (!ok) plan.message = s.message;
    plan.segments.push_back(std::move(s));
    return ok;
  };
  const bool ok = run(GoToCurve(context, SitePoseAt(world, q))) && run(ScoopCurve(context)) &&
                  run(PickupCurve(context)) && run(FlipCurve(context, SitePoseAt(world, q), aim_offset_W)) &&
                  (!with_turn_back || run(TurnBackCurve(world, *context.options, SitePoseAt(world, q))));
  plan.success = ok;
  if (ok) plan.message = fmt::format("pickup and flip planned in task space in {:.3f} s", plan.solve_time_s);
  return plan;
}

}  // namespace spatula::taskspace
