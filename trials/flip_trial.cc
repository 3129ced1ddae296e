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

// NaN (keep the model's value) or within the quantity's range.
bool NanOrInRange(const Quantity& quantity, double value, std::string* error) {
  return std::isnan(value) || CheckInRange(quantity, value, error);
}

std::vector<PlanningReport> Reports(const PlannedMotion& plan) {
  std::vector<PlanningReport> out;
  for (const PlannedMotionSegment& s : plan.segments) {
    out.push_back({s.name, s.status, s.success, s.iterations, s.solve_time_s, s.trajectory.T});
  }
  return out;
}

}  // namespace

bool FlipTrialOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  std::string sub;
  if (!NanOrInRange(kBladeFriction, blade_friction, &sub) || !NanOrInRange(kGrillFriction, grill_friction, &sub)) {
    msg << sub;
  }
  if (msg.str().empty() && !perturbation.IsValid(&sub)) msg << "perturbation: " << sub;
  if (msg.str().empty() && !(std::isnan(planner_grill_height_m) || std::isfinite(planner_grill_height_m))) {
    msg << "planner_grill_height_m = " << planner_grill_height_m << " must be finite (or NaN)";
  }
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
  // The world as the planner believes it to be, for the landing aim's
  // forward model: copied before anything of the trial's is changed.
  sim::ModelPtr nominal(mj_copyModel(nullptr, model.get()));

  // The planner's world and burger come from the nominal model: the robot
  // knows its kitchen as designed, not this trial's variation of it.
  planner::PlannerWorld world;
  if (!MakePlannerWorld(model.get(), layout, &world, &error)) return bad_input(error);
  const sim::KitchenLayout nominal_layout = layout;
  const planner::BurgerParams burger = BurgerParamsFromModel(model.get());
  // The truth the simulator runs, before anything is planned or simulated.
  sim::WorldPerturbation truth = options.perturbation;
  if (!std::isnan(options.blade_friction)) truth.blade_friction = options.blade_friction;
  if (!std::isnan(options.grill_friction)) truth.grill_friction = options.grill_friction;
  if (!sim::ApplyWorldPerturbation(model.get(), layout, truth, &error)) return bad_input(error);
  if (!sim::ResolveKitchenLayout(model.get(), model_path, &layout, &error)) return bad_input(error);

  if (!planner::ValidateBurgerLocation(world, options.burger_p_W, &error)) return bad_input(error);
  planner::PlannerOptions planner_options = options.planner;
  planner_options.mu = model->geom_friction[3 * layout.blade_geom_id];
  if (!planner_options.IsValid(&error)) return bad_input(error);
  CollocationPlanner planner(world, planner_options, burger);

  // The arm at home, the burger flat at its true location, everything at rest.
  sim::DataPtr data = sim::MakeData(model.get());
  mj_resetDataKeyframe(model.get(), data.get(), layout.home_key_id);
  sim::PlaceBurgerFlat(model.get(), data.get(), layout, options.burger_p_W,
                       sim::BurgerFromModel(model.get()).thickness_m);
  mj_forward(model.get(), data.get());

  // What the planner gets: the truth, or what locate_burger (the camera) says,
  // in x-y; the grill height it is told in z.
  Eigen::Vector3d p_b = options.burger_p_W;
  if (options.locate_burger) {
    out.located_by_camera = true;
    Eigen::Vector3d located;
    const bool found = options.locate_burger(model.get(), data.get(), nominal_layout, &located, &out.locate_message);
    mj_forward(model.get(), data.get());
    if (!found) return failed("locating the burger failed: " + out.locate_message);
    if (!planner.ValidateBurgerLocation(located, &error)) {
      out.burger_planned_W = located;
      return failed("locating the burger failed: " + error);
    }
    p_b = located;
  }
  if (!std::isnan(options.planner_grill_height_m)) p_b.z() = options.planner_grill_height_m;
  out.burger_planned_W = p_b;

  FlipRequest request;
  request.p_b_W = p_b;
  for (int j = 0; j < sim::kNumArmJoints; ++j) request.q_start[j] = data->qpos[layout.qpos_adr[j]];
  PlannedMotion plan = planner.PlanPickupAndFlip(request);
  out.plan_solve_time_s = plan.solve_time_s();
  // The planner is told the blade's friction (its cone uses it); the rest of
  // the nominal world is the model's own.
  nominal->geom_friction[3 * layout.blade_geom_id] = planner_options.mu;
  out.landing_aim = AimLandingWithForwardModel(nominal.get(), nominal_layout, &planner, request, burger.thickness_m,
                                               options.tracker, options.landing_aim, &plan);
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
