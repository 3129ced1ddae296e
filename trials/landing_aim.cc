#include "trials/landing_aim.h"

#include <chrono>
#include <cmath>
#include <sstream>
#include <utility>

#include "sim/judges.h"
#include "sim/model_loader.h"
#include "sim/track_and_judge.h"
#include "sim/trajectory.h"

namespace spatula::trials {
namespace {

using Clock = std::chrono::steady_clock;

double SecondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// What one forward simulation of a flip predicts.
struct Prediction {
  Eigen::Vector2d miss_W = Eigen::Vector2d::Zero();
  bool flipped = false;
};

// Tracks `flip` from `after_pickup` (copied, not modified) and holds its end
// until the burger settles; the turn back is left out (it starts after the
// burger has landed, and is replanned only once the aim is final).
Prediction PredictLanding(const mjModel* model, const mjData* after_pickup, const sim::KitchenLayout& layout,
                          const NodeTrajectory& flip, const Eigen::Vector3d& p_b, const sim::TrackerOptions& tracker) {
  sim::DataPtr data = sim::MakeData(model);
  mj_copyData(data.get(), model, after_pickup);
  sim::JointTrajectory trajectory;
  trajectory.Append(kFlip, flip);
  sim::JudgeOptions judge;
  judge.landing_target_xy_W = p_b.head<2>();
  const sim::JudgedRun r = sim::TrackAndJudge(model, data.get(), layout, trajectory, tracker, judge);
  Prediction p;
  p.miss_W = Eigen::Vector2d(r.flip.offset_x_m, r.flip.offset_y_m);
  p.flipped = r.flip.top_face_z < judge.flip.max_top_face_z;
  return p;
}

double Worst(const Eigen::Vector2d& miss) { return miss.cwiseAbs().maxCoeff(); }

bool IsPickupAndFlip(const PlannedMotion& plan) {
  return plan.success && plan.Find(kPickup) >= 0 && plan.Find(kFlip) == plan.Find(kPickup) + 1 &&
         plan.Find(kTurnBack) == plan.Find(kFlip) + 1;
}

}  // namespace

bool LandingAimOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  if (max_replans < 0 || max_replans > 5) {
    msg << "landing aim max_replans = " << max_replans << " must be in [0, 5]";
  } else if (!(tolerance_m > 0 && tolerance_m < 0.05)) {
    msg << "landing aim tolerance_m = " << tolerance_m << " m must be in (0, 0.05)";
  }
  if (error) *error = msg.str();
  return msg.str().empty();
}

LandingAimReport AimLandingWithForwardModel(const mjModel* nominal_model, const sim::KitchenLayout& layout,
                                            TrialPlanner* planner, const FlipRequest& request,
                                            double burger_thickness_m, const sim::TrackerOptions& tracker,
                                            const LandingAimOptions& aim, PlannedMotion* plan) {
  const Clock::time_point start = Clock::now();
  LandingAimReport report;
  report.aim_offset_W = request.aim_offset_W;
  if (!aim.enabled || !IsPickupAndFlip(*plan)) {
    report.message = aim.enabled ? "no pickup-and-flip plan to aim" : "off";
    return report;
  }
  report.ran = true;
  const int k_pickup = plan->Find(kPickup), k_flip = plan->Find(kFlip), k_back = plan->Find(kTurnBack);
  const Eigen::Vector3d& p_b = request.p_b_W;

  // The nominal world up to the end of the pickup, once: the arm at home,
  // the burger flat where the planner believes it is.
  sim::DataPtr after_pickup = sim::MakeData(nominal_model);
  mj_resetDataKeyframe(nominal_model, after_pickup.get(), layout.home_key_id);
  sim::PlaceBurgerFlat(nominal_model, after_pickup.get(), layout, p_b, burger_thickness_m);
  mj_forward(nominal_model, after_pickup.get());
  {
    sim::JointTrajectory prefix;
    for (int k = 0; k <= k_pickup; ++k) prefix.Append(plan->segments[k].name, plan->segments[k].trajectory);
    sim::Tracker prefix_tracker(nominal_model, after_pickup.get(), layout, &prefix, tracker);
    prefix_tracker.RunUntil(prefix.duration_s());
  }
  Eigen::Vector3d p_WB, p_WS;
  Eigen::Matrix3d R_WS;
  sim::ReadBurgerPose(after_pickup.get(), layout, &p_WB, nullptr);
  sim::ReadSitePose(after_pickup.get(), layout, &p_WS, &R_WS);
  report.p_SB_after_pickup = sim::BurgerInBlade(p_WB, p_WS, R_WS);
  const Eigen::Vector3d& seat = report.p_SB_after_pickup;
  constexpr double kOnBladeHeightM = 0.01;  // its centre sits 8 mm above the blade's mid-plane
  if (std::abs(seat.x()) > 0.5 * layout.blade_length_m || std::abs(seat.y()) > 0.5 * layout.blade_width_m ||
      seat.z() < 0 || seat.z() > kOnBladeHeightM + 0.5 * burger_thickness_m) {
    report.wall_time_s = report.forward_model_s = SecondsSince(start);
    report.message = "the nominal pickup does not hold the burger on the blade; the flip is left as planned";
    return report;
  }

  FlipRequest replan = request;
  Prediction best = PredictLanding(nominal_model, after_pickup.get(), layout, plan->segments[k_flip].trajectory, p_b,
                                   tracker);
  report.predicted_miss_W.push_back(best.miss_W);
  report.predicted_flipped.push_back(best.flipped);
  const PlannedMotionSegment original_flip = plan->segments[k_flip];
  PlannedMotionSegment best_flip = original_flip;
  Eigen::Vector2d best_offset = request.aim_offset_W;
  Prediction last = best;
  std::ostringstream msg;
  while (report.replans < aim.max_replans && Worst(last.miss_W) > aim.tolerance_m) {
    // The landing moves with the aim almost one for one: shift the aim by
    // minus the miss of the last simulated flip.
    replan.aim_offset_W -= last.miss_W;
    PlannedMotionSegment flip = planner->ReplanFlip(replan, *plan);
    report.solve_time_s += flip.solve_time_s;
    ++report.replans;
    if (!flip.success) {
      msg << "replan " << report.replans << " failed (" << flip.message << "); ";
      break;
    }
    last = PredictLanding(nominal_model, after_pickup.get(), layout, flip.trajectory, p_b, tracker);
    report.predicted_miss_W.push_back(last.miss_W);
    report.predicted_flipped.push_back(last.flipped);
    plan->segments[k_flip] = flip;  // the next warm start
    // Keep the best prediction: flipped first, then the smaller miss.
    if ((last.flipped && !best.flipped) || (last.flipped == best.flipped && Worst(last.miss_W) < Worst(best.miss_W))) {
      best = last;
      best_flip = std::move(flip);
      best_offset = replan.aim_offset_W;
    }
  }
  const bool changed = best_offset != request.aim_offset_W;
  plan->segments[k_flip] = best_flip;
  report.aim_offset_W = best_offset;

  // The turn back from the end of the flip kept, if it changed.
  if (changed) {
    PlannedMotionSegment back = planner->PlanTurnBack(request, best_flip.trajectory);
    report.solve_time_s += back.solve_time_s;
    if (back.success) {
      plan->segments[k_back] = std::move(back);
    } else {
      // Fall back to the original plan's flip and turn back.
      msg << "turn_back after the aimed flip failed (" << back.message << "); kept the original flip; ";
      plan->segments[k_flip] = original_flip;
      report.aim_offset_W = request.aim_offset_W;
      best = Prediction{report.predicted_miss_W.front(), report.predicted_flipped.front()};
    }
  }

  report.wall_time_s = SecondsSince(start);
  report.forward_model_s = report.wall_time_s - report.solve_time_s;
  msg << report.replans << " replan(s); predicted miss (" << best.miss_W.x() << ", " << best.miss_W.y() << ") m"
      << (best.flipped ? "" : ", not flipped") << "; aim offset (" << report.aim_offset_W.x() << ", "
      << report.aim_offset_W.y() << ") m";
  report.message = msg.str();
  return report;
}

}  // namespace spatula::trials
