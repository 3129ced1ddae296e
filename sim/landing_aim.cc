#include "sim/landing_aim.h"

#include <chrono>
#include <cmath>
#include <sstream>
#include <utility>

#include "planner/behaviors.h"
#include "sim/model_loader.h"
#include "sim/planner_world.h"
#include "sim/trajectory.h"
#include "sim/trial.h"

namespace spatula::sim {
namespace {

constexpr int kPickupIndex = 2, kFlipIndex = 3, kTurnBackIndex = 4;

// What one forward simulation of a flip predicts.
struct Prediction {
  Eigen::Vector2d miss_W = Eigen::Vector2d::Zero();
  bool flipped = false;
};

// Tracks `flip` from `after_pickup` (copied, not modified) and holds its end
// until the burger settles; the turn back is left out (it starts after the
// burger has landed, and is replanned only once the aim is final).
Prediction PredictLanding(const mjModel* model, const mjData* after_pickup, const KitchenLayout& layout,
                          const planner::NodeTrajectory& flip, const Eigen::Vector3d& p_b,
                          const TrackerOptions& tracker) {
  DataPtr data = MakeData(model);
  mj_copyData(data.get(), model, after_pickup);
  JointTrajectory trajectory;
  trajectory.Append(planner::kFlip, flip);
  JudgeOptions judge;
  judge.landing_target_xy_W = p_b.head<2>();
  const TrialResult r = TrackAndJudge(model, data.get(), layout, trajectory, tracker, judge);
  Prediction p;
  p.miss_W = Eigen::Vector2d(r.flip.offset_x_m, r.flip.offset_y_m);
  p.flipped = r.flip.top_face_z < judge.flip.max_top_face_z;
  return p;
}

double Worst(const Eigen::Vector2d& miss) { return miss.cwiseAbs().maxCoeff(); }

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

LandingAimReport AimLandingWithForwardModel(const mjModel* nominal_model, const KitchenLayout& layout,
                                            const planner::PlannerWorld& world,
                                            const planner::PlannerOptions& options,
                                            const planner::BurgerParams& burger, const Eigen::Vector3d& p_b,
                                            const TrackerOptions& tracker, const LandingAimOptions& aim,
                                            planner::Plan* plan) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point start = Clock::now();
  LandingAimReport report;
  report.aim_offset_W = options.flip_aim_offset_W;
  if (!aim.enabled || !plan->success || plan->segments.size() != 5 ||
      plan->segments[kFlipIndex].name != planner::kFlip) {
    report.message = aim.enabled ? "no pickup-and-flip plan to aim" : "off";
    return report;
  }
  report.ran = true;

  // The nominal world up to the end of the pickup, once: the arm at home,
  // the burger flat where the planner believes it is.
  DataPtr after_pickup = MakeData(nominal_model);
  mj_resetDataKeyframe(nominal_model, after_pickup.get(), layout.home_key_id);
  PlaceBurgerFlat(nominal_model, after_pickup.get(), layout, p_b, burger.thickness_m);
  mj_forward(nominal_model, after_pickup.get());
  {
    JointTrajectory prefix;
    for (int k = 0; k <= kPickupIndex; ++k) prefix.Append(plan->segments[k].name, plan->segments[k].result.trajectory);
    Tracker prefix_tracker(nominal_model, after_pickup.get(), layout, &prefix, tracker);
    prefix_tracker.RunUntil(prefix.duration_s());
  }
  Eigen::Vector3d p_WB, p_WS;
  Eigen::Matrix3d R_WS;
  ReadBurgerPose(after_pickup.get(), layout, &p_WB, nullptr);
  ReadSitePose(after_pickup.get(), layout, &p_WS, &R_WS);
  report.p_SB_after_pickup = BurgerInBlade(p_WB, p_WS, R_WS);
  const Eigen::Vector3d& seat = report.p_SB_after_pickup;
  constexpr double kOnBladeHeightM = 0.01;  // its centre sits 8 mm above the blade's mid-plane
  if (std::abs(seat.x()) > 0.5 * layout.blade_length_m || std::abs(seat.y()) > 0.5 * layout.blade_width_m ||
      seat.z() < 0 || seat.z() > kOnBladeHeightM + 0.5 * burger.thickness_m) {
    report.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
    report.message = "the nominal pickup does not hold the burger on the blade; the flip is left as planned";
    return report;
  }

  planner::PlannerOptions replan_options = options;
  const planner::SegmentStart flip_start = planner::EndOf(plan->segments[kPickupIndex].result.trajectory);
  Prediction best = PredictLanding(nominal_model, after_pickup.get(), layout,
                                   plan->segments[kFlipIndex].result.trajectory, p_b, tracker);
  report.predicted_miss_W.push_back(best.miss_W);
  report.predicted_flipped.push_back(best.flipped);
  const planner::PlannedSegment original_flip = plan->segments[kFlipIndex];
  planner::PlannedSegment best_flip = original_flip;
  Eigen::Vector2d best_offset = options.flip_aim_offset_W;
  Prediction last = best;
  std::ostringstream msg;
  while (report.replans < aim.max_replans && Worst(last.miss_W) > aim.tolerance_m) {
    // The landing moves with the aim almost one for one: shift the aim by
    // minus the miss of the last simulated flip.
    replan_options.flip_aim_offset_W -= last.miss_W;
    planner::SegmentProblem problem = planner::MakeFlipProblem(world, replan_options, burger, p_b, flip_start);
    if (problem.ok) problem.guess = plan->segments[kFlipIndex].result.trajectory;  // warm start
    planner::PlannedSegment flip = planner::SolveProblem(world, replan_options, std::move(problem));
    ++report.replans;
    if (!flip.result.success) {
      msg << "replan " << report.replans << " failed (" << flip.message << "); ";
      break;
    }
    last = PredictLanding(nominal_model, after_pickup.get(), layout, flip.result.trajectory, p_b, tracker);
    report.predicted_miss_W.push_back(last.miss_W);
    report.predicted_flipped.push_back(last.flipped);
    plan->segments[kFlipIndex] = flip;  // the next warm start
    // Keep the best prediction: flipped first, then the smaller miss.
    if ((last.flipped && !best.flipped) || (last.flipped == best.flipped && Worst(last.miss_W) < Worst(best.miss_W))) {
      best = last;
      best_flip = std::move(flip);
      best_offset = replan_options.flip_aim_offset_W;
    }
  }
  const bool changed = best_offset != options.flip_aim_offset_W;
  plan->segments[kFlipIndex] = best_flip;
  report.aim_offset_W = best_offset;

  // The turn back from the end of the flip kept, if it changed.
  if (changed) {
    planner::SegmentProblem problem =
        planner::MakeTurnBackProblem(world, options, planner::EndOf(best_flip.result.trajectory));
    planner::PlannedSegment back = planner::SolveProblem(world, options, std::move(problem));
    if (back.result.success) {
      plan->segments[kTurnBackIndex] = std::move(back);
    } else {
      // Fall back to the original plan's flip and turn back.
      msg << "turn_back after the aimed flip failed (" << back.message << "); kept the original flip; ";
      plan->segments[kFlipIndex] = original_flip;
      report.aim_offset_W = options.flip_aim_offset_W;
      best = Prediction{report.predicted_miss_W.front(), report.predicted_flipped.front()};
    }
  }
  plan->total_solve_time_s = 0;
  for (const planner::PlannedSegment& s : plan->segments) plan->total_solve_time_s += s.result.solve_time_s;

  report.wall_time_s = std::chrono::duration<double>(Clock::now() - start).count();
  msg << report.replans << " replan(s); predicted miss (" << best.miss_W.x() << ", " << best.miss_W.y()
      << ") m" << (best.flipped ? "" : ", not flipped") << "; aim offset (" << report.aim_offset_W.x() << ", "
      << report.aim_offset_W.y() << ") m";
  report.message = msg.str();
  return report;
}

}  // namespace spatula::sim
