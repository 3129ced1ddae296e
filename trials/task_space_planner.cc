#include "trials/task_space_planner.h"

#include <cmath>
#include <utility>

#include <Eigen/Geometry>

#include "planner/inverse_kinematics.h"
#include "planner/sequence_planner.h"
#include "taskspace/behavior_curves.h"
#include "taskspace/task_space_plan.h"

namespace spatula::trials {
namespace {

PlannedMotionSegment FromTaskSpace(const taskspace::TaskSegment& s) {
  PlannedMotionSegment out;
  out.name = s.name;
  out.success = s.success;
  out.status = s.status;
  out.iterations = s.evaluations;
  out.solve_time_s = s.solve_time_s;
  out.message = s.message;
  out.trajectory = s.trajectory;
  return out;
}

}  // namespace

TaskSpacePlanner::TaskSpacePlanner(planner::PlannerWorld world, planner::PlannerOptions options,
                                   planner::BurgerParams burger, taskspace::JointTrackingOptions tracking)
    : world_(std::move(world)), options_(std::move(options)), burger_(burger), tracking_(tracking) {}

planner::PlannerOptions TaskSpacePlanner::OptionsFor(const FlipRequest& request) const {
  planner::PlannerOptions o = options_;
  o.approach_yaw_rad = options_.approach_yaw_rad + request.approach_yaw_rad;
  return o;
}

void TaskSpacePlanner::set_arm_clearance(taskspace::ArmClearance clearance) {
  wrist_balls_S_ = clearance.BladeFixedBalls(world_.robot);
  clearance_ = std::move(clearance);
}

taskspace::BehaviorContext TaskSpacePlanner::ContextFor(const FlipRequest& request,
                                                        const planner::PlannerOptions& options) const {
  taskspace::BehaviorContext context{&world_, &options, burger_, request.p_b_W};
  context.wrist_balls_S = wrist_balls_S_;
  return context;
}

taskspace::SegmentChecks TaskSpacePlanner::Checks() const {
  taskspace::SegmentChecks checks;
  checks.clearance = clearance_ ? &*clearance_ : nullptr;
  return checks;
}

bool TaskSpacePlanner::ValidateBurgerLocation(const Eigen::Vector3d& p_b_W, std::string* error) const {
  return planner::ValidateBurgerLocation(world_, p_b_W, error);
}

PlannedMotion TaskSpacePlanner::PlanPickupAndFlip(const FlipRequest& request) {
  PlannedMotion out;
  if (!ValidateBurgerLocation(request.p_b_W, &out.message)) return out;
  const planner::PlannerOptions options = OptionsFor(request);
  const taskspace::BehaviorContext context = ContextFor(request, options);
  const taskspace::TaskSpacePlan plan =
      taskspace::PlanPickupAndFlipInTaskSpace(context, request.q_start, request.aim_offset_W, tracking_, true, Checks());
  out.success = plan.success;
  out.message = plan.message;
  for (const taskspace::TaskSegment& s : plan.segments) out.segments.push_back(FromTaskSpace(s));
  return out;
}

PlannedMotionSegment TaskSpacePlanner::ReplanFlip(const FlipRequest& request, const PlannedMotion& plan) {
  const int pickup = plan.Find(kPickup);
  if (pickup < 0 || !plan.segments[pickup].success) return TrialPlanner::ReplanFlip(request, plan);
  const planner::PlannerOptions options = OptionsFor(request);
  const taskspace::BehaviorContext context = ContextFor(request, options);
  const JointVec<double> q = taskspace::EndAngles(plan.segments[pickup].trajectory);
  return FromTaskSpace(taskspace::PlanTaskSegment(
      world_, taskspace::FlipCurve(context, taskspace::SitePoseAt(world_, q), request.aim_offset_W), q, tracking_,
      Checks()));
}

PlannedMotionSegment TaskSpacePlanner::PlanTurnBack(const FlipRequest& request, const NodeTrajectory& after) {
  const planner::PlannerOptions options = OptionsFor(request);
  const JointVec<double> q = taskspace::EndAngles(after);
  return FromTaskSpace(taskspace::PlanTaskSegment(
      world_, taskspace::TurnBackCurve(world_, options, taskspace::SitePoseAt(world_, q)), q, tracking_, Checks()));
}

PlannedMotionSegment TaskSpacePlanner::PlanTranslate(const TranslateRequest& request) {
  PlannedMotionSegment out;
  out.name = request.name;
  if (!request.qd_start.isZero()) {
    out.message = "task_space: a translate starts at rest (its blade curve does)";
    return out;
  }
  taskspace::CurveNlp nlp = taskspace::TranslateCurve(world_, options_, taskspace::SitePoseAt(world_, request.q_start),
                                                      planner::FlatFacingAway(request.p_WS_goal));
  nlp.name = request.name;
  out = FromTaskSpace(taskspace::PlanTaskSegment(world_, nlp, request.q_start, tracking_, Checks()));
  return out;
}

bool TaskSpacePlanner::FlatBladeAt(const Eigen::Vector3d& p_WS, JointVec<double>* q, std::string* error) const {
  const taskspace::BladePose pose = planner::FlatFacingAway(p_WS);
  const planner::IkResult ik = planner::SolveInverseKinematics(world_.robot, {pose.p_WS, pose.R_WS}, world_.q_home);
  if (!ik.success) {
    *error = ik.message;
    return false;
  }
  *q = ik.q;
  return true;
}

}  // namespace spatula::trials
