#include "trials/flip_trial.h"

#include <cmath>
#include <sstream>

#include "common/quantities.h"
#include "planner/sequence_planner.h"
#include "sim/model_loader.h"
#include "trials/collocation_planner.h"
#include "trials/planner_world.h"

namespace spatula::trials {
namespace {

std::vector<PlanningReport> Reports(const PlannedMotion& plan) {
  std::vector<PlanningReport> out;
  for (const PlannedMotionSegment& s : plan.segments) out.push_back(ReportOf(s));
  return out;
}

}  // namespace

PlanningReport ReportOf(const PlannedMotionSegment& s) {
  return {s.name,         s.status,         s.success,       s.iterations,   s.solve_time_s,
          s.trajectory.T, s.warm_started,   s.transcription, s.linear_solver};
}

bool FlipTrialOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  std::string sub;
  if (!perturbation.IsValid(&sub)) msg << "perturbation: " << sub;
  if (msg.str().empty() && !belief.IsValid(&sub)) msg << sub;
  if (msg.str().empty() && !planner.IsValid(&sub)) msg << "planner: " << sub;
  if (msg.str().empty() && !tracker.IsValid(&sub)) msg << sub;
  if (msg.str().empty() && !judge.IsValid(&sub)) msg << sub;
  if (msg.str().empty() && !landing_aim.IsValid(&sub)) msg << sub;
  if (error) *error = msg.str();
  return msg.str().empty();
}

FlipTrialResult RunFlipTrial(const std::string& model_path, const FlipTrialOptions& options) {
  FlipTrialResult out;
  out.burger_true_W = options.burger_p_W;
  std::string error;
  auto bad_input = [&](const std::string& why) {
    out.status = FlipTrialResult::Status::kBadInput;
    out.message = why;
    return out;
  };
  auto failed = [&](const std::string& why) {
    out.status = FlipTrialResult::Status::kPlanFailed;
    out.message = why;
    return out;
  };
  if (!options.IsValid(&error)) return bad_input(error);
  sim::ModelPtr model = sim::LoadModelFromFile(model_path, &error);
  if (!model) return bad_input(error);
  sim::KitchenLayout layout;
  if (!sim::ResolveKitchenLayout(model.get(), model_path, &layout, &error)) return bad_input(error);

  // The world as the robot believes it to be: the nominal model (its kitchen
  // as designed) changed by the belief alone, copied before anything of the
  // trial's truth is applied. The planner's world, its burger and cone, the
  // landing aim's forward model and the detector's camera come from it.
  sim::ModelPtr believed(mj_copyModel(nullptr, model.get()));
  Belief belief = options.belief;
  if (std::isnan(belief.grill_height_m)) belief.grill_height_m = options.burger_p_W.z();
  sim::KitchenLayout believed_layout;
  if (!MakeBelievedModel(believed.get(), model_path, belief, &believed_layout, &out.belief, &error)) {
    return bad_input(error);
  }
  planner::PlannerWorld world;
  if (!MakePlannerWorld(believed.get(), believed_layout, &world, &error)) return bad_input(error);
  const planner::BurgerParams burger = BurgerParamsFromModel(believed.get());

  // The truth the simulator runs, before anything is planned or simulated.
  if (!sim::ApplyWorldPerturbation(model.get(), layout, options.perturbation, &error)) return bad_input(error);
  if (!sim::ResolveKitchenLayout(model.get(), model_path, &layout, &error)) return bad_input(error);

  if (!planner::ValidateBurgerLocation(world, options.burger_p_W, &error)) return bad_input(error);
  planner::PlannerOptions planner_options = options.planner;
  planner_options.mu = out.belief.blade_friction;
  if (!planner_options.IsValid(&error)) return bad_input(error);
  CollocationPlanner planner(world, planner_options, burger);
  planner.set_plan_library(options.plan_library);

  // The arm at home, the burger flat at its true location, everything at rest.
  sim::DataPtr data = sim::MakeData(model.get());
  mj_resetDataKeyframe(model.get(), data.get(), layout.home_key_id);
  sim::PlaceBurgerFlat(model.get(), data.get(), layout, options.burger_p_W,
                       sim::BurgerFromModel(model.get()).thickness_m);
  mj_forward(model.get(), data.get());

  // What the planner gets: the truth, or what locate_burger (the camera) says,
  // in x-y; the believed grill height in z.
  Eigen::Vector3d p_b = options.burger_p_W;
  if (options.locate_burger) {
    out.located_by_camera = true;
    Eigen::Vector3d located;
    const bool found = options.locate_burger(model.get(), data.get(), believed.get(), believed_layout, &located,
                                             &out.locate_message);
    mj_forward(model.get(), data.get());
    if (!found) return failed("locating the burger failed: " + out.locate_message);
    if (!planner.ValidateBurgerLocation(located, &error)) {
      out.burger_planned_W = located;
      return failed("locating the burger failed: " + error);
    }
    p_b = located;
  }
  p_b.z() = out.belief.grill_height_m;
  out.burger_planned_W = p_b;

  FlipRequest request;
  request.p_b_W = p_b;
  for (int j = 0; j < sim::kNumArmJoints; ++j) request.q_start[j] = data->qpos[layout.qpos_adr[j]];
  PlannedMotion plan = planner.PlanPickupAndFlip(request);
  out.plan_solve_time_s = plan.solve_time_s();
  // The forward model rehearses the plan in the believed world, with the
  // controller as designed (exact sensing, no delay): the robot's model of
  // itself, not the servo the trial then runs.
  sim::TrackerOptions forward_tracker = options.tracker;
  forward_tracker.sensing = sim::JointSensing{};
  out.landing_aim = AimLandingWithForwardModel(believed.get(), believed_layout, &planner, request,
                                               out.belief.burger_thickness_m, forward_tracker, options.landing_aim,
                                               &plan);
  out.planning = Reports(plan);
  if (!plan.success) return failed("planning failed: " + plan.message);

  sim::JointTrajectory trajectory;
  for (const PlannedMotionSegment& s : plan.segments) trajectory.Append(s.name, s.trajectory);
  static_cast<sim::JudgedRun&>(out) = sim::TrackAndJudge(model.get(), data.get(), layout, trajectory, options.tracker,
                                                          options.judge, options.on_segment_end);
  out.status = FlipTrialResult::Status::kOk;
  out.message = out.tracking.message;
  return out;
}

}  // namespace spatula::trials
