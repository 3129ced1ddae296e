#include "trials/service_task_plan.h"

#include <algorithm>
#include <chrono>
#include <limits>

#include "common/quantities.h"
#include "trials/aimed_flip.h"
#include "trials/tray_spots.h"

namespace spatula::trials {

ApproachGeometry Geometry(const ServicePlanning& planning) {
  ApproachGeometry approach;
  approach.blade_length_m = planning.world->planner_world.blade_length_m;
  approach.blade_width_m = planning.world->planner_world.blade_width_m;
  approach.burger_radius_m = 0.5 * planning.world->belief.burger_diameter_m;
  approach.approach_gap_m = planning.planner_options.scoop_approach_m;
  approach.max_yaw_rad = planning.max_approach_yaw_rad;
  approach.reach_yaw_rad = std::max(approach.max_yaw_rad, kApproachYawRad.hi);
  approach.descent_band_m = planning.planner_options.approach_line_band_m;
  return approach;
}

ApproachChoice ServiceApproach(const ServicePlanning& planning, const Eigen::Vector2d& p_xy_W,
                               const std::vector<Eigen::Vector2d>& others_xy_W) {
  return ChooseApproach(p_xy_W, others_xy_W, Geometry(planning));
}

Eigen::Vector2d LandAway(const Eigen::Vector2d& p_xy_W, const std::vector<Eigen::Vector2d>& others_xy_W) {
  constexpr double kNearM = 0.20, kAwayM = 0.02;
  Eigen::Vector2d push = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& other : others_xy_W) {
    const Eigen::Vector2d d = p_xy_W - other;
    if (d.norm() < kNearM && d.norm() > 1e-6) push += d.normalized() / d.norm();
  }
  return push.norm() > 1e-9 ? Eigen::Vector2d(kAwayM * push.normalized()) : Eigen::Vector2d::Zero();
}

namespace {

// One plan of the task with the blade coming in as `approach` says.
ServiceTaskPlan PlanWithApproach(const ServicePlanning& planning, ServiceTaskKind kind, int burger,
                                 const Eigen::Vector3d& located_W, const std::vector<Eigen::Vector2d>& others_xy_W,
                                 const JointVec<double>& q_start, int spot, const ApproachChoice& approach) {
  ServiceTaskPlan plan;
  plan.kind = kind;
  plan.burger = burger;
  plan.located_W = located_W;
  plan.spot = spot;
  plan.approach = approach;
  const Eigen::Vector2d offset_W = plan.approach.offset_W();
  const Eigen::Vector3d p_b_W = located_W + Eigen::Vector3d(offset_W.x(), offset_W.y(), 0);
  if (kind == ServiceTaskKind::kFlip) {
    FlipRequest request;
    request.p_b_W = p_b_W;
    request.q_start = q_start;
    request.approach_yaw_rad = plan.approach.yaw_rad;
    // Land a little away from the other patties: a flip lands 1-4 cm off
    // its aim under the paper profile, and a patty landed against its
    // neighbour blocks the neighbour's scoop (the transfer's too).
    plan.land_offset_W = LandAway(located_W.head<2>(), others_xy_W);
    request.land_offset_W = plan.land_offset_W;
    request.aim_offset_W = plan.land_offset_W - offset_W;
    // The forward model lays the patty where the camera saw it, not under
    // the blade's shifted centre, and aims the landing there: off the
    // blade's centre line by 1 cm, the patty rolled off 4-5 cm further in
    // -y than the plan meant (10 shifts of service.yaml).
    FlipRequest aim = request;
    aim.p_b_W = located_W;
    aim.aim_offset_W = plan.land_offset_W;
    plan.motion = PlanAimedFlip(planning.planner, *planning.world, request, aim, planning.landing_aim).motion;
  } else {
    TransferRequest request = planning.transfer_template;
    request.p_b_W = p_b_W;
    request.approach_yaw_rad = plan.approach.yaw_rad;
    plan.tray_spot_W = request.p_tray_W = TraySpot(planning.tray_W, spot);
    request.q_start = q_start;
    plan.motion = planning.planner->PlanTransfer(request);
  }
  return plan;
}

}  // namespace

SweptClearance PlannedSweep(const ServicePlanning& planning, const PlannedMotion& motion,
                            const std::vector<Eigen::Vector2d>& others_xy_W) {
  const BelievedWorld& w = *planning.world;
  const double low_z_m = w.belief.grill_height_m + w.belief.burger_thickness_m + kSweptLowMarginM;
  return SweptBladeClearance(w.model.get(), w.layout, motion, others_xy_W, 0.5 * w.belief.burger_diameter_m, low_z_m);
}

ServiceTaskPlan PlanServiceTask(const ServicePlanning& planning, ServiceTaskKind kind, int burger,
                                const Eigen::Vector3d& located_W, const std::vector<Eigen::Vector2d>& others_xy_W,
                                const JointVec<double>& q_start, int spot) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point wall0 = Clock::now();
  // The approaches in rank order, each planned and its swept blade checked,
  // until one clears; else the one that came closest to clearing.
  const std::vector<ApproachChoice> ranked = RankApproaches(located_W.head<2>(), others_xy_W, Geometry(planning));
  ServiceTaskPlan best;
  bool have = false;
  int tried = 0;
  for (const ApproachChoice& approach : ranked) {
    if (tried >= std::max(1, planning.max_approach_tries)) break;
    // Past the first, only approaches whose footprint clears at all.
    if (tried > 0 && approach.clearance_m < 0) break;
    ++tried;
    ServiceTaskPlan plan =
        PlanWithApproach(planning, kind, burger, located_W, others_xy_W, q_start, spot, approach);
    if (plan.motion.success) plan.swept = PlannedSweep(planning, plan.motion, others_xy_W);
    const auto score = [](const ServiceTaskPlan& p) {
      return p.motion.success ? p.swept.clearance_m : -std::numeric_limits<double>::infinity();
    };
    if (!have || score(plan) > score(best)) best = std::move(plan), have = true;
    if (best.motion.success && best.swept.clearance_m >= kSweptEnoughM) break;
  }
  best.approaches_tried = tried;
  best.planning_s = std::chrono::duration<double>(Clock::now() - wall0).count();
  return best;
}

void LeadAndDuration(const PlannedMotion& motion, double* lead_s, double* duration_s) {
  *lead_s = *duration_s = 0;
  for (const PlannedMotionSegment& s : motion.segments) {
    if (s.name == kGoTo || s.name == kScoop) *lead_s += s.trajectory.T;
    *duration_s += s.trajectory.T;
  }
}

}  // namespace spatula::trials
