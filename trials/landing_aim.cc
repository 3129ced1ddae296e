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
                          const NodeTrajectory& flip, const Eigen::Vector2d& target_xy_W,
                          const sim::TrackerOptions& tracker, double settle_s) {
  sim::DataPtr data = sim::MakeData(model);
  mj_copyData(data.get(), model, after_pickup);
  sim::JointTrajectory trajectory;
  trajectory.Append(kFlip, flip);
  sim::JudgeOptions judge;
  judge.landing_target_xy_W = target_xy_W;
  judge.flip_settle_s = settle_s;
  // Only where it lands matters here, not whether it stays: skip the
  // re-check a second later.
  judge.flip.still_there_after_s = 0.001;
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

// The nominal world tracked to the end of the pickup (segment `k_pickup`):
// the arm at home, the burger flat where the planner believes it is.
sim::DataPtr SimulateThroughPickup(const mjModel* nominal_model, const sim::KitchenLayout& layout,
                                   const PlannedMotion& plan, int k_pickup, const Eigen::Vector3d& p_b,
                                   double burger_thickness_m, const sim::TrackerOptions& tracker) {
  sim::DataPtr after_pickup = sim::MakeData(nominal_model);
  mj_resetDataKeyframe(nominal_model, after_pickup.get(), layout.home_key_id);
  sim::PlaceBurgerFlat(nominal_model, after_pickup.get(), layout, p_b, burger_thickness_m);
  mj_forward(nominal_model, after_pickup.get());
  {
    sim::JointTrajectory prefix;
    for (int k = 0; k <= k_pickup; ++k) prefix.Append(plan.segments[k].name, plan.segments[k].trajectory);
    sim::Tracker prefix_tracker(nominal_model, after_pickup.get(), layout, &prefix, tracker);
    prefix_tracker.RunUntil(prefix.duration_s());
  }
  return after_pickup;
}

// The burger's centre in the blade frame, m.
Eigen::Vector3d BurgerOnBlade(const mjData* data, const sim::KitchenLayout& layout) {
  Eigen::Vector3d p_WB, p_WS;
  Eigen::Matrix3d R_WS;
  sim::ReadBurgerPose(data, layout, &p_WB, nullptr);
  sim::ReadSitePose(data, layout, &p_WS, &R_WS);
  return sim::BurgerInBlade(p_WB, p_WS, R_WS);
}

// True if a burger whose centre is at `seat` (blade frame, m) lies on the blade.
bool HeldOnBlade(const Eigen::Vector3d& seat, const sim::KitchenLayout& layout, double burger_thickness_m) {
  constexpr double kOnBladeHeightM = 0.01;  // its centre sits 8 mm above the blade's mid-plane
  return !(std::abs(seat.x()) > 0.5 * layout.blade_length_m || std::abs(seat.y()) > 0.5 * layout.blade_width_m ||
           seat.z() < 0 || seat.z() > kOnBladeHeightM + 0.5 * burger_thickness_m);
}

// Where a flip lands, simulated from the end of the nominal pickup.
struct ForwardModel {
  const mjModel* model;
  const mjData* after_pickup;
  const sim::KitchenLayout& layout;
  const Eigen::Vector2d target_xy_W;  // where the patty should come to rest, m, world
  const sim::TrackerOptions& tracker;
  double settle_s;
  Prediction Predict(const NodeTrajectory& flip) const {
    return PredictLanding(model, after_pickup, layout, flip, target_xy_W, tracker, settle_s);
  }
};

// The best aim found: its prediction, its flip and its aim offset, m.
struct Aim {
  Prediction prediction;
  PlannedMotionSegment flip;
  Eigen::Vector2d offset_W = Eigen::Vector2d::Zero();
};

// Predicts the plan's flip (segment `k_flip`), then replans it with the aim
// shifted by minus the last predicted miss while the miss exceeds the
// tolerance and replans are left; records each prediction in `*report`.
// Returns the best (flipped first, then the smaller miss); `*plan` keeps
// the last replanned flip, the next replan's warm start.
Aim SearchAim(const ForwardModel& forward, TrialPlanner* planner, const FlipRequest& request,
              const LandingAimOptions& aim, int k_flip, PlannedMotion* plan, LandingAimReport* report,
              std::ostringstream* msg) {
  FlipRequest replan = request;
  Aim best;
  best.prediction = forward.Predict(plan->segments[k_flip].trajectory);
  report->predicted_miss_W.push_back(best.prediction.miss_W);
  report->predicted_flipped.push_back(best.prediction.flipped);
  best.flip = plan->segments[k_flip];
  best.offset_W = request.aim_offset_W;
  Prediction last = best.prediction;
  while (report->replans < aim.max_replans && Worst(last.miss_W) > aim.tolerance_m) {
    // The landing moves with the aim almost one for one: shift the aim by
    // minus the miss of the last simulated flip.
    replan.aim_offset_W -= last.miss_W;
    PlannedMotionSegment flip = planner->ReplanFlip(replan, *plan);
    report->solve_time_s += flip.solve_time_s;
    ++report->replans;
    if (!flip.success) {
      *msg << "replan " << report->replans << " failed (" << flip.message << "); ";
      break;
    }
    last = forward.Predict(flip.trajectory);
    report->predicted_miss_W.push_back(last.miss_W);
    report->predicted_flipped.push_back(last.flipped);
    plan->segments[k_flip] = flip;  // the next warm start
    // Keep the best prediction: flipped first, then the smaller miss.
    if ((last.flipped && !best.prediction.flipped) ||
        (last.flipped == best.prediction.flipped && Worst(last.miss_W) < Worst(best.prediction.miss_W))) {
      best.prediction = last;
      best.flip = std::move(flip);
      best.offset_W = replan.aim_offset_W;
    }
  }
  return best;
}

// The turn back replanned from the end of the aimed flip (segment
// `k_back`); if that fails, the original flip and turn back come back, and
// `*best` predicts the original flip again.
void ReplanTurnBack(TrialPlanner* planner, const FlipRequest& request, const PlannedMotionSegment& original_flip,
                    int k_flip, int k_back, Aim* best, PlannedMotion* plan, LandingAimReport* report,
                    std::ostringstream* msg) {
  PlannedMotionSegment back = planner->PlanTurnBack(request, best->flip.trajectory);
  report->solve_time_s += back.solve_time_s;
  if (back.success) {
    plan->segments[k_back] = std::move(back);
  } else {
    // Fall back to the original plan's flip and turn back.
    *msg << "turn_back after the aimed flip failed (" << back.message << "); kept the original flip; ";
    plan->segments[k_flip] = original_flip;
    report->aim_offset_W = request.aim_offset_W;
    best->prediction = Prediction{report->predicted_miss_W.front(), report->predicted_flipped.front()};
  }
}

}  // namespace

bool LandingAimOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  if (max_replans < 0 || max_replans > 5) {
    msg << "landing aim max_replans = " << max_replans << " must be in [0, 5]";
  } else if (!(tolerance_m > 0 && tolerance_m < 0.05)) {
    msg << "landing aim tolerance_m = " << tolerance_m << " m must be in (0, 0.05)";
  } else if (!(settle_s >= 0.05 && settle_s <= 2)) {
    msg << "landing aim settle_s = " << settle_s << " s must be in [0.05, 2]";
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

  // The nominal world up to the end of the pickup, once: every forward
  // simulation of a flip starts there.
  const sim::DataPtr after_pickup =
      SimulateThroughPickup(nominal_model, layout, *plan, k_pickup, p_b, burger_thickness_m, tracker);
  // A pickup that does not hold the burger leaves no flip to predict.
  report.p_SB_after_pickup = BurgerOnBlade(after_pickup.get(), layout);
  if (!HeldOnBlade(report.p_SB_after_pickup, layout, burger_thickness_m)) {
    report.wall_time_s = report.forward_model_s = SecondsSince(start);
    report.message = "the nominal pickup does not hold the burger on the blade; the flip is left as planned";
    return report;
  }

  // Aim by the forward model's misses, and keep the flip that misses least.
  const ForwardModel forward{nominal_model, after_pickup.get(), layout,
                             Eigen::Vector2d(p_b.head<2>() + request.land_offset_W), tracker, aim.settle_s};
  const PlannedMotionSegment original_flip = plan->segments[k_flip];
  std::ostringstream msg;
  Aim best = SearchAim(forward, planner, request, aim, k_flip, plan, &report, &msg);
  const bool changed = best.offset_W != request.aim_offset_W;
  plan->segments[k_flip] = best.flip;
  report.aim_offset_W = best.offset_W;

  // The turn back from the end of the flip kept, if it changed.
  if (changed) ReplanTurnBack(planner, request, original_flip, k_flip, k_back, &best, plan, &report, &msg);

  report.wall_time_s = SecondsSince(start);
  report.forward_model_s = report.wall_time_s - report.solve_time_s;
  msg << report.replans << " replan(s); predicted miss (" << best.prediction.miss_W.x() << ", "
      << best.prediction.miss_W.y() << ") m" << (best.prediction.flipped ? "" : ", not flipped") << "; aim offset ("
      << report.aim_offset_W.x() << ", " << report.aim_offset_W.y() << ") m";
  report.message = msg.str();
  return report;
}

}  // namespace spatula::trials
