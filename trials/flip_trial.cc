#include "trials/flip_trial.h"

#include <cmath>
#include <sstream>

#include "common/quantities.h"
#include "planner/sequence_planner.h"
#include "sim/model_loader.h"
#include "trials/aimed_flip.h"
#include "trials/planner_factory.h"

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

namespace {

// The arm at home, the burger flat at its true location `p_W`, everything
// at rest.
sim::DataPtr StartAtHome(const mjModel* model, const sim::KitchenLayout& layout, const Eigen::Vector3d& p_W) {
  sim::DataPtr data = sim::MakeData(model);
  mj_resetDataKeyframe(model, data.get(), layout.home_key_id);
  sim::PlaceBurgerFlat(model, data.get(), layout, p_W, sim::BurgerFromModel(model).thickness_m);
  mj_forward(model, data.get());
  return data;
}

// What the planner gets, into `*p_b`: the truth, or what locate_burger (the
// camera) says, in x-y; the believed grill height in z. False with the
// reason in `*error` when locating failed.
bool LocateBurger(const FlipTrialOptions& options, const mjModel* model, mjData* data, const BelievedWorld& believed,
                  const TrialPlanner& planner, FlipTrialResult* out, Eigen::Vector3d* p_b, std::string* error) {
  *p_b = options.burger_p_W;
  if (options.locate_burger) {
    out->located_by_camera = true;
    Eigen::Vector3d located;
    const bool found =
        options.locate_burger(model, data, believed.model.get(), believed.layout, &located, &out->locate_message);
    mj_forward(model, data);
    if (!found) {
      *error = "locating the burger failed: " + out->locate_message;
      return false;
    }
    if (!planner.ValidateBurgerLocation(located, error)) {
      out->burger_planned_W = located;
      *error = "locating the burger failed: " + *error;
      return false;
    }
    *p_b = located;
  }
  p_b->z() = believed.belief.grill_height_m;
  out->burger_planned_W = *p_b;
  return true;
}

}  // namespace

FlipTrialResult RunFlipTrial(const std::string& model_path, const FlipTrialOptions& options) {
  FlipTrialResult out;
  out.planner = options.planner_kind;
  out.burger_true_W = options.burger_p_W;
  std::string error;
  auto finish = [&](FlipTrialResult::Status status, const std::string& why) {
    out.status = status;
    out.message = why;
    return out;
  };
  constexpr auto kBadInput = FlipTrialResult::Status::kBadInput;
  constexpr auto kPlanFailed = FlipTrialResult::Status::kPlanFailed;
  if (!options.IsValid(&error)) return finish(kBadInput, error);
  // The world as the robot believes it to be (the planner's world, its
  // burger and cone, the landing aim's forward model, the detector's
  // camera), and the truth the simulator runs.
  sim::ModelPtr model;
  sim::KitchenLayout layout;
  std::optional<BelievedWorld> believed;
  if (!LoadTrialWorlds(model_path, options.perturbation, options.belief, options.burger_p_W.z(), options.tracker,
                       &model, &layout, &believed, &error)) {
    if (believed) out.belief = believed->belief;
    return finish(kBadInput, error);
  }
  out.belief = believed->belief;
  if (!planner::ValidateBurgerLocation(believed->planner_world, options.burger_p_W, &error)) {
    return finish(kBadInput, error);
  }
  PlannerChoice choice{options.planner_kind, options.planner, options.plan_library};
  choice.options.mu = out.belief.blade_friction;
  if (!choice.options.IsValid(&error)) return finish(kBadInput, error);
  const std::unique_ptr<TrialPlanner> planner = MakeTrialPlanner(choice, *believed, &error);
  if (!planner) return finish(kBadInput, error);

  sim::DataPtr data = StartAtHome(model.get(), layout, options.burger_p_W);
  FlipRequest request;
  if (!LocateBurger(options, model.get(), data.get(), *believed, *planner, &out, &request.p_b_W, &error)) {
    return finish(kPlanFailed, error);
  }
  for (int j = 0; j < sim::kNumArmJoints; ++j) request.q_start[j] = data->qpos[layout.qpos_adr[j]];
  AimedFlip aimed = PlanAimedFlip(planner.get(), *believed, request, request, options.landing_aim);
  out.plan_solve_time_s = aimed.plan_solve_time_s;
  out.landing_aim = aimed.landing_aim;
  const PlannedMotion& plan = aimed.motion;
  out.planning = Reports(plan);
  if (!plan.success) return finish(kPlanFailed, "planning failed: " + plan.message);

  sim::JointTrajectory trajectory;
  for (const PlannedMotionSegment& s : plan.segments) trajectory.Append(s.name, s.trajectory);
  // The controller compensates the latency the robot is told; the servo's
  // true delay is in the sensing it runs behind.
  static_cast<sim::JudgedRun&>(out) =
      sim::TrackAndJudge(model.get(), data.get(), layout, trajectory, CellController(options.tracker, out.belief),
                         options.judge, options.on_segment_end, {}, options.on_step_observed);
  return finish(FlipTrialResult::Status::kOk, out.tracking.message);
}

}  // namespace spatula::trials
