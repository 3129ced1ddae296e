#include "taskspace/task_space_plan.h"

#include <chrono>
#include <utility>

#include <fmt/format.h>

#include "taskspace/joint_limit_check.h"

namespace spatula::taskspace {
namespace {

// Walks the same curve slower while the joint trajectory in `*segment`
// breaks a speed, acceleration or torque limit and the task lets the
// segment's duration stretch (taskspace/retiming.h). A broken range is not
// a matter of time. Returns the last limit check; on failure its message
// says why the segment was not (or no further) retimed.
LimitCheck RetimeWhileLimitsBreak(const planner::PlannerWorld& world, const CurveNlp& nlp, const CurveSolution& curve,
                                  const JointVec<double>& q_start, const JointTrackingOptions& tracking,
                                  const RetimingOptions& retiming, TaskSegment* segment) {
  LimitCheck check = CheckJointLimits(world, segment->tracking.samples, nlp.name);
  while (!check.ok && check.limit != "range") {
    if (segment->retimings >= retiming.max_tries) {
      check.message += fmt::format("; still after {} retimings to T = {:.3f} s", segment->retimings, segment->T_s);
      return check;
    }
    const double k = RetimingFactor(WorstLimitRatios(world, segment->tracking.samples), retiming.safety_factor);
    const double T_s = k * segment->T_s;
    std::string why;
    if (!MayRetime(nlp, curve.x, curve.path, T_s, &why)) {
      check.message += "; not retimed: " + why;
      return check;
    }
    JointTracking retimed = TrackBladeCurve(world, curve.path, T_s, q_start, nlp.name, tracking);
    if (!retimed.success) {
      check.message += fmt::format("; retimed to T = {:.3f} s its IK fails: {}", T_s, retimed.message);
      return check;
    }
    segment->tracking = std::move(retimed);
    segment->T_s = T_s;
    ++segment->retimings;
    check = CheckJointLimits(world, segment->tracking.samples, nlp.name);
  }
  return check;
}

}  // namespace

JointVec<double> EndAngles(const NodeTrajectory& traj) { return traj.q.row(traj.num_nodes() - 1).transpose(); }

TaskSegment PlanTaskSegment(const planner::PlannerWorld& world, const CurveNlp& nlp, const JointVec<double>& q_start,
                            const JointTrackingOptions& tracking, const SegmentChecks& checks) {
  const auto t0 = std::chrono::steady_clock::now();
  auto elapsed = [&t0] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  TaskSegment out;
  out.name = nlp.name;
  // The optimal blade curve.
  const CurveSolution curve = SolveCurveNlp(nlp);
  out.evaluations = curve.evaluations;
  out.curve_time_s = curve.solve_time_s;
  out.T_s = curve.T_s;
  out.curve_T_s = curve.T_s;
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
  // The limits the curve's NLP never saw, mended by retiming where the task
  // allows it.
  const LimitCheck check = RetimeWhileLimitsBreak(world, nlp, curve, q_start, tracking, checks.retiming, &out);
  out.trajectory = Decimate(out.tracking.samples, tracking.node_stride);
  if (!check.ok) {
    out.status = kLimitBroken;
    out.message = "task_space: " + check.message;
    out.solve_time_s = elapsed();
    return out;
  }
  // The arm's links, which the blade's curve says nothing of.
  if (checks.clearance) {
    const ArmClearanceCheck clear = checks.clearance->Check(out.tracking.samples, nlp.name);
    if (!clear.ok) {
      out.status = kArmInGrill;
      out.message = "task_space: " + clear.message;
      out.solve_time_s = elapsed();
      return out;
    }
  }
  out.solve_time_s = elapsed();
  out.success = true;
  out.status = kPlanned;
  out.message = fmt::format("{} planned in task space: T = {:.3f} s, {} IK samples ({} restarted)", nlp.name, out.T_s,
                            out.tracking.num_samples, out.tracking.ik_restarts);
  if (out.retimings > 0) {
    out.message += fmt::format(", retimed {} time(s) from the curve's {:.3f} s", out.retimings, out.curve_T_s);
  }
  return out;
}

TaskSpacePlan PlanPickupAndFlipInTaskSpace(const BehaviorContext& context, const JointVec<double>& q_start,
                                           const Eigen::Vector2d& aim_offset_W, const JointTrackingOptions& tracking,
                                           bool with_turn_back, const SegmentChecks& checks) {
  const planner::PlannerWorld& world = *context.world;
  TaskSpacePlan plan;
  JointVec<double> q = q_start;
  // Each sub-behaviour's curve starts at the pose the previous one ended in.
  auto run = [&](const CurveNlp& nlp) {
    TaskSegment s = PlanTaskSegment(world, nlp, q, tracking, checks);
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
