#include "trials/collocation_planner.h"

#include <cmath>
#include <utility>

#include <Eigen/Geometry>

#include "planner/behaviors.h"
#include "planner/inverse_kinematics.h"
#include "planner/sequence_planner.h"

namespace spatula::trials {
namespace {

PlannedMotionSegment FromPlanner(const planner::PlannedSegment& s) {
  PlannedMotionSegment out;
  out.name = s.name;
  out.success = s.result.success;
  out.status = s.result.status_name;
  out.iterations = s.result.iterations;
  out.solve_time_s = s.result.solve_time_s;
  out.message = s.message.empty() ? s.result.message : s.message;
  out.trajectory = s.result.trajectory;
  return out;
}

PlannedMotion FromPlanner(const planner::Plan& plan) {
  PlannedMotion out;
  out.success = plan.success;
  out.message = plan.message;
  for (const planner::PlannedSegment& s : plan.segments) out.segments.push_back(FromPlanner(s));
  return out;
}

// The blade flat, its x axis pointing away from the robot's base.
planner::SitePoseTarget FlatAt(const Eigen::Vector3d& p_WS) {
  planner::SitePoseTarget goal;
  goal.p_WS = p_WS;
  goal.R_WS = Eigen::AngleAxisd(std::atan2(p_WS.y(), p_WS.x()), Eigen::Vector3d::UnitZ()).matrix();
  return goal;
}

}  // namespace

CollocationPlanner::CollocationPlanner(planner::PlannerWorld world, planner::PlannerOptions options,
                                       planner::BurgerParams burger)
    : world_(std::move(world)), options_(std::move(options)), burger_(burger) {}

planner::PlannerOptions CollocationPlanner::OptionsFor(const FlipRequest& request) const {
  planner::PlannerOptions o = options_;
  o.flip_aim_offset_W = options_.flip_aim_offset_W + request.aim_offset_W;
  return o;
}

bool CollocationPlanner::ValidateBurgerLocation(const Eigen::Vector3d& p_b_W, std::string* error) const {
  return planner::ValidateBurgerLocation(world_, p_b_W, error);
}

PlannedMotion CollocationPlanner::PlanPickupAndFlip(const FlipRequest& request) {
  planner::SegmentStart start;
  start.q = request.q_start;
  return FromPlanner(planner::PlanPickupAndFlip(world_, OptionsFor(request), burger_, request.p_b_W, start));
}

PlannedMotionSegment CollocationPlanner::ReplanFlip(const FlipRequest& request, const PlannedMotion& plan) {
  const int pickup = plan.Find(kPickup), flip = plan.Find(kFlip);
  if (pickup < 0) return TrialPlanner::ReplanFlip(request, plan);
  const planner::PlannerOptions options = OptionsFor(request);
  planner::SegmentProblem problem = planner::MakeFlipProblem(world_, options, burger_, request.p_b_W,
                                                             planner::EndOf(plan.segments[pickup].trajectory));
  if (problem.ok && flip >= 0) problem.guess = plan.segments[flip].trajectory;  // warm start
  return FromPlanner(planner::SolveProblem(world_, options, std::move(problem)));
}

PlannedMotionSegment CollocationPlanner::PlanTurnBack(const FlipRequest& request, const NodeTrajectory& after) {
  const planner::PlannerOptions options = OptionsFor(request);
  return FromPlanner(
      planner::SolveProblem(world_, options, planner::MakeTurnBackProblem(world_, options, planner::EndOf(after))));
}

PlannedMotionSegment CollocationPlanner::PlanTranslate(const TranslateRequest& request) {
  const planner::Plan plan =
      planner::PlanTranslate(world_, options_, {request.q_start, request.qd_start}, FlatAt(request.p_WS_goal));
  PlannedMotionSegment out;
  if (!plan.segments.empty()) out = FromPlanner(plan.segments.front());
  out.name = request.name;
  out.success = plan.success;
  if (!plan.success) out.message = plan.message;
  return out;
}

bool CollocationPlanner::FlatBladeAt(const Eigen::Vector3d& p_WS, JointVec<double>* q, std::string* error) const {
  const planner::IkResult ik = planner::SolveInverseKinematics(world_.robot, FlatAt(p_WS), world_.q_home);
  if (!ik.success) {
    *error = ik.message;
    return false;
  }
  *q = ik.q;
  return true;
}

}  // namespace spatula::trials
