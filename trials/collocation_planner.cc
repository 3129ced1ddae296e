#include "trials/collocation_planner.h"

#include <cmath>
#include <string>
#include <vector>
#include <utility>

#include <Eigen/Geometry>

#include "planner/behaviors.h"
#include "planner/constraints.h"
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
  out.warm_started = s.result.warm_started;
  out.transcription = planner::TranscriptionName(s.transcription);
  out.linear_solver = s.result.kkt_solver_name();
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

// The transfer's geometry (TransferRequest): how high the carry crosses the
// side wall, and how far the withdraw pulls the blade back.
// The blade's bottom face this far above the wall's top as it crosses, m: the
// carry legs end at rest there, but the torque-optimal path between two rest
// points sags a little, and the patty's rim hangs 5 cm beyond its centre.
constexpr double kWallClearanceM = 0.05;
// Beyond half the blade and the patty's radius the blade tip stops this far
// behind the patty's centre line, m, so that the turn back starts clear of it.
constexpr double kWithdrawMarginM = 0.02;
// The set-down's lead when the request leaves it NaN, m. The withdraw (0.15 s)
// drags the patty back 14-16 mm along the blade, consistently (10 mm on a
// 0.35 blade), measured at (0.75, 0), (0.62, -0.40), (0.85, 0.05) and
// (0.70, -0.15) to the tray's centre. But by the set-down the patty also
// sits 9-18 mm further ahead on the blade than the 3 cm the planner assumes
// (flip_burger_on_blade_S): 0-5 mm more after the pickup, then it creeps
// forward 3-5 mm per carry leg under the 85 % cone. The two cancel: with no
// lead the patty rests 4.5-8 mm from the spot, with the drag's 15 mm lead it
// rested as far ahead as the creep (10-21 mm). Hence 0.
constexpr double kDefaultSetDownLeadM = 0.0;

// The blade's targets of a transfer's carry legs, set-down and withdraw,
// and the tray surface the withdraw slides on (m, world).
struct TransferTargets {
  planner::SitePoseTarget over_wall, over_spot, set_down, withdrawn;
  double surface_m = 0;
};

TransferTargets TransferTargetsFor(const planner::PlannerWorld& world, const planner::PlannerOptions& options,
                                   const planner::BurgerParams& burger, const TransferRequest& request) {
  // Where the blade sets the patty down: the patty rides
  // flip_burger_on_blade_S ahead of the blade centre (where the scoop and
  // pickup seat it), so the blade centre stops that far short of the spot
  // (and the lead less), flat, its x axis pointing away from the base. The
  // yaw depends on where the blade is; three fixed-point steps settle it.
  const double lead_m = std::isnan(request.set_down_lead_m) ? kDefaultSetDownLeadM : request.set_down_lead_m;
  const double seat_m = options.flip_burger_on_blade_S.x() + lead_m;
  const double surface_m = request.p_tray_W.z() - options.scoop_press_m;  // pressed as the scoop presses
  const double z_blade_m = surface_m + 0.5 * world.blade_thickness_m;
  Eigen::Vector3d p_set_W(request.p_tray_W.x(), request.p_tray_W.y(), z_blade_m);
  for (int k = 0; k < 3; ++k) {
    p_set_W.head<2>() = request.p_tray_W.head<2>() - seat_m * planner::FlatFacingAway(p_set_W).R_WS.col(0).head<2>();
  }
  TransferTargets out;
  out.surface_m = surface_m;
  out.set_down = planner::FlatFacingAway(p_set_W);
  const planner::SitePoseTarget& set_down = out.set_down;
  // The carry crosses the wall midway between the pickup and the set-down
  // in x, flat, the blade's bottom kWallClearanceM above the wall's top.
  const double z_clear_m = request.wall_top_z_m + kWallClearanceM + 0.5 * world.blade_thickness_m;
  out.over_wall = planner::FlatFacingAway(Eigen::Vector3d(0.5 * (request.p_b_W.x() + p_set_W.x()), request.wall_y_m, z_clear_m));
  out.over_spot = planner::FlatFacingAway(Eigen::Vector3d(p_set_W.x(), p_set_W.y(), z_clear_m));
  // The withdraw: straight back along the blade's -x until its tip is past
  // the patty's centre by its radius and a margin.
  out.withdrawn = set_down;
  out.withdrawn.p_WS -= (0.5 * world.blade_length_m + 0.5 * burger.diameter_m + kWithdrawMarginM) *
                        set_down.R_WS.col(0);
  return out;
}

}  // namespace

CollocationPlanner::CollocationPlanner(planner::PlannerWorld world, planner::PlannerOptions options,
                                       planner::BurgerParams burger)
    : world_(std::move(world)), options_(std::move(options)), burger_(burger) {}

planner::PlannerOptions CollocationPlanner::OptionsFor(const FlipRequest& request) const {
  planner::PlannerOptions o = options_;
  o.flip_aim_offset_W = options_.flip_aim_offset_W + request.aim_offset_W;
  o.approach_yaw_rad = options_.approach_yaw_rad + request.approach_yaw_rad;
  return o;
}

bool CollocationPlanner::ValidateBurgerLocation(const Eigen::Vector3d& p_b_W, std::string* error) const {
  return planner::ValidateBurgerLocation(world_, p_b_W, error);
}

void CollocationPlanner::RememberFlip(const planner::PlannedSegment& flip) {
  constexpr size_t kMaxSeeds = 8;  // the landing aim replans a few times per trial
  if (!flip.result.success || flip.result.multipliers.empty()) return;
  if (flip_seeds_.size() == kMaxSeeds) flip_seeds_.erase(flip_seeds_.begin());
  flip_seeds_.push_back({flip.name, flip.result.trajectory, flip.result.multipliers});
}

const planner::SegmentSeed* CollocationPlanner::FlipSeedOf(const NodeTrajectory& flip) const {
  for (const planner::SegmentSeed& seed : flip_seeds_) {
    if (seed.trajectory.T == flip.T && seed.trajectory.q == flip.q && seed.trajectory.qd == flip.qd) return &seed;
  }
  return nullptr;
}

PlannedMotion CollocationPlanner::PlanPickupAndFlip(const FlipRequest& request) {
  planner::SegmentStart start;
  start.q = request.q_start;
  const planner::Plan plan =
      planner::PlanPickupAndFlipFromLibrary(world_, OptionsFor(request), burger_, request.p_b_W, start, library_.get());
  flip_seeds_.clear();
  for (const planner::PlannedSegment& s : plan.segments) {
    if (s.name == planner::kFlip) RememberFlip(s);
  }
  return FromPlanner(plan);
}

PlannedMotionSegment CollocationPlanner::ReplanFlip(const FlipRequest& request, const PlannedMotion& plan) {
  const int pickup = plan.Find(kPickup), flip = plan.Find(kFlip);
  if (pickup < 0) return TrialPlanner::ReplanFlip(request, plan);
  const planner::PlannerOptions options = OptionsFor(request);
  // From the flip planned before when there is one (no IK guess needed).
  planner::SegmentProblem problem = planner::MakeFlipProblem(
      world_, options, burger_, request.p_b_W, planner::EndOf(plan.segments[pickup].trajectory),
      flip >= 0 ? planner::GuessTiming::kOnDemand : planner::GuessTiming::kNow);
  if (problem.ok && flip >= 0) {
    problem.guess = plan.segments[flip].trajectory;  // warm start
    problem.has_guess = true;
  }
  // With the multipliers too when `plan`'s flip is the one solved last here
  // (the same trajectory): a shifted aim moves the optimum a little, and a
  // start from the old one's multipliers skips the cold barrier schedule.
  const planner::SegmentSeed* seed = flip >= 0 ? FlipSeedOf(plan.segments[flip].trajectory) : nullptr;
  const planner::PlannedSegment solved = planner::SolveProblem(world_, options, std::move(problem), seed);
  RememberFlip(solved);
  return FromPlanner(solved);
}

PlannedMotionSegment CollocationPlanner::PlanTurnBack(const FlipRequest& request, const NodeTrajectory& after) {
  const planner::PlannerOptions options = OptionsFor(request);
  return FromPlanner(
      planner::SolveProblem(world_, options, planner::MakeTurnBackProblem(world_, options, planner::EndOf(after))));
}

PlannedMotionSegment CollocationPlanner::PlanTranslate(const TranslateRequest& request) {
  const planner::Plan plan =
      planner::PlanTranslate(world_, options_, {request.q_start, request.qd_start}, planner::FlatFacingAway(request.p_WS_goal));
  PlannedMotionSegment out;
  if (!plan.segments.empty()) out = FromPlanner(plan.segments.front());
  out.name = request.name;
  out.success = plan.success;
  if (!plan.success) out.message = plan.message;
  return out;
}

PlannedMotion CollocationPlanner::PlanTransfer(const TransferRequest& request) {
  PlannedMotion out;
  std::string error;
  if (!ValidateBurgerLocation(request.p_b_W, &error)) {
    out.message = error;
    return out;
  }
  if (!request.p_tray_W.allFinite() || !request.q_start.allFinite() || !std::isfinite(request.wall_y_m) ||
      !std::isfinite(request.wall_top_z_m)) {
    out.message = "transfer: the tray spot, the start configuration and the wall must be finite";
    return out;
  }
  if (!(request.carry_friction_safety > 0 && request.carry_friction_safety <= 1)) {
    out.message = "transfer: carry_friction_safety = " + std::to_string(request.carry_friction_safety) +
                  " must be in (0, 1]";
    return out;
  }
  // The go_to, scoop and pickup approach as the request turns them.
  planner::PlannerOptions approach = options_;
  approach.approach_yaw_rad = options_.approach_yaw_rad + request.approach_yaw_rad;
  if (!approach.IsValid(&error)) {
    out.message = "planner options: " + error;
    return out;
  }
  const Eigen::Vector3d& p_b = request.p_b_W;
  // The carry legs' cone keeps a share of mu (TransferRequest).
  planner::PlannerOptions carry = options_;
  carry.mu = request.carry_friction_safety * options_.mu;

  const TransferTargets targets = TransferTargetsFor(world_, options_, burger_, request);
  const planner::SitePoseTarget &over_wall = targets.over_wall, &over_spot = targets.over_spot;
  const planner::SitePoseTarget &set_down = targets.set_down, &withdrawn = targets.withdrawn;
  const double surface_m = targets.surface_m;

  // go_to, scoop and pickup as the pickup-and-flip plans them; then the
  // carry legs, the set-down and the withdraw, each named as the transfer
  // names it; then home.
  auto translate = [&](const char* name, const planner::SitePoseTarget& goal) -> planner::SegmentBuilder {
    return [this, &carry, name, goal](const planner::SegmentStart& s, planner::GuessTiming t) {
      planner::SegmentProblem problem = planner::MakeTranslateProblem(world_, carry, s, goal, t);
      problem.spec.name = name;
      return problem;
    };
  };
  const std::string carry1 = std::string(kCarry) + "1", carry2 = std::string(kCarry) + "2";
  std::vector<planner::SegmentBuilder> builders = planner::PickupBuilders(world_, approach, burger_, p_b);
  builders.push_back(translate(carry1.c_str(), over_wall));
  builders.push_back(translate(carry2.c_str(), over_spot));
  builders.push_back(translate(kSetDown, set_down));
  builders.push_back([&](const planner::SegmentStart& s, planner::GuessTiming t) {
    return planner::MakeWithdrawProblem(world_, options_, s, withdrawn, surface_m, t);
  });
  builders.push_back([&](const planner::SegmentStart& s, planner::GuessTiming t) {
    planner::SegmentProblem problem = planner::MakeTurnBackProblem(world_, options_, s, t);
    // Over the side wall on the way home: from the withdrawn blade on the
    // tray, home's straight line crosses the wall's near end low. From a
    // third of the way on, the blade's corners stay 2 cm above its top.
    const int last = problem.spec.num_nodes - 1;
    problem.spec.constraints.push_back(planner::BladeCornersAbove(
        "blade over the side wall", planner::NodeRange(last / 3, last), request.wall_top_z_m + 0.02,
        world_.blade_length_m, world_.blade_width_m));
    return problem;
  });
  planner::Plan plan;
  planner::SegmentStart s;
  s.q = request.q_start;
  if (planner::SolveChain(world_, options_, builders, &s, &plan)) {
    plan.message = "transfer planned in " + std::to_string(plan.total_solve_time_s) + " s";
  }
  return FromPlanner(plan);
}

bool CollocationPlanner::FlatBladeAt(const Eigen::Vector3d& p_WS, JointVec<double>* q, std::string* error) const {
  const planner::IkResult ik = planner::SolveInverseKinematics(world_.robot, planner::FlatFacingAway(p_WS), world_.q_home);
  if (!ik.success) {
    *error = ik.message;
    return false;
  }
  *q = ik.q;
  return true;
}

}  // namespace spatula::trials
