#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "trials/service.h"

namespace spatula::trials {

/// A task the robot knows it must do: the patty's side is done at due_s
/// (shift time, s); the patty leaves the grill lead_s after the motion
/// starts (go_to and scoop), and the arm is busy duration_s (the whole
/// motion, back at home, plus the pause to look again).
struct PendingTask {
  ServiceTaskKind kind = ServiceTaskKind::kFlip;
  int burger = -1;
  double due_s = 0;
  double lead_s = 0;
  double duration_s = 0;
};

/// A pending task with its start.
struct ScheduledTask : PendingTask {
  double start_s = 0;  ///< motion start, shift time, s
  /// (start_s + lead_s) - due_s: > 0 the side cooks too long, < 0 too short, s.
  double error_s() const { return start_s + lead_s - due_s; }
};

/// One arm, tasks in due order (earliest deadline first), each started so
/// that its patty leaves the grill at its due time unless that would make
/// the arm late for the next one. Then, where tasks are packed back to back
/// (due closer together than the arm can serve), the packed block is moved
/// later by half its largest earliness, so that its errors are split evenly
/// between the first (early) and the last (late) instead of all falling on
/// the first: two flips due at once, 4 s of arm apart, come out -2 and +2 s
/// instead of -4 and 0 (as far as the slack before the next block allows).
/// No task starts before `now_s`. `gap_s` is the arm's pause between tasks.
std::vector<ScheduledTask> ScheduleTasks(std::vector<PendingTask> tasks, double now_s, double gap_s);

/// Clearing the other patties on the grill. The blade comes in along its
/// approach direction (world +x, the paper's scoop, turned by a yaw), so the
/// grill it sweeps lower than a patty's top is a rectangle one blade wide
/// along that direction: from the tilted blade's low front part at the
/// scoop-ready pose (its tip at the patty's edge) to the flat blade under
/// the patty and the pickup's 2 cm forward. The robot may turn the approach
/// by up to max_yaw_rad and shift the blade sideways (across the approach)
/// under its patty by up to max_offset_m to clear the others: the patty then
/// sits off the blade's centre line by as much (the blade is 2 cm wider than
/// a patty, so at 2 cm its rim overhangs the blade's side by 1 cm), which the
/// landing aim's forward model takes into account.
struct ApproachGeometry {
  double blade_length_m = 0.14;
  double blade_width_m = 0.12;
  double burger_radius_m = 0.05;
  double approach_gap_m = 0.01;  ///< PlannerOptions::scoop_approach_m
  /// How far back from its tip the blade tilted for the scoop is lower than
  /// a patty's top and 5 mm, m: 2 cm / sin(0.3 rad), the scoop's pitch.
  double low_behind_tip_m = 0.07;
  double ahead_m = 0.03;         ///< the pickup's 2 cm forward, and a margin
  double max_offset_m = 0.02;
  double step_m = 0.0025;
  /// The approach may turn this far off world +x either way, rad (0: never).
  double max_yaw_rad = 0.35;
  /// Past max_yaw_rad the approach may turn up to this far either way, rad
  /// (the planner's range, kApproachYawRad: planned at the near, middle and
  /// far rows of the grill, test/planner/plan_verification_test.cc), tried
  /// only where nothing within max_yaw_rad clears the others at all.
  double reach_yaw_rad = 0.6;
  double yaw_step_rad = 0.05;
  /// Turned this far or more, the blade is shifted at most
  /// max_offset_when_turned_m sideways. Over 40 shifts on two layouts the
  /// flips turned >= 0.3 rad and shifted >= 1 cm landed 5-7.5 cm off their
  /// aim in 5 of 10 (off the 5 cm margin), those turned as far and shifted
  /// less in none of 25, those shifted as far and turned less in none of 19.
  double turned_yaw_rad = 0.3;
  double max_offset_when_turned_m = 0.0075;
  /// How far the blade centre may stray across the approach line as go_to
  /// brings it down (planner::PlannerOptions::approach_line_band_m, which
  /// the service sets to this), m: the footprint is that much wider.
  double descent_band_m = 0.005;
  /// A clearance this large is enough, m: the camera's error, the
  /// tracking's, the blade's thickness. In 10 shifts of
  /// scenarios/service.yaml, straight in, the blade touched a neighbour
  /// whose rim the rectangle cleared by 8 mm. Turned, but with the go_to
  /// free to come down along its own path (no descent band), it touched one
  /// the rectangle cleared by 16 mm: the planned blade came down 14 mm to
  /// the side of the approach line, 0.1 s before the end of go_to.
  double enough_m = 0.015;
};
/// Smallest distance from the blade's low footprint, for a patty at
/// `p_b_xy` (m, world), the approach turned by `yaw_rad` off world +x and a
/// sideways blade offset `offset_m` across it, to the rims of the patties at
/// `others_xy` (their radius as the geometry's); negative: they overlap.
/// Infinite without others.
double ApproachClearance(const Eigen::Vector2d& p_b_xy, double offset_m, const std::vector<Eigen::Vector2d>& others_xy,
                         const ApproachGeometry& g, double yaw_rad = 0);
/// How the blade comes in to a patty.
struct ApproachChoice {
  double yaw_rad = 0;      ///< off world +x, rad
  double offset_m = 0;     ///< across the approach direction (+: to its left), m
  double clearance_m = 0;  ///< ApproachClearance there, m (infinite: no others)
  /// The offset as a world (x, y) displacement of the blade under the patty.
  Eigen::Vector2d offset_W() const;
};
/// The approach that clears the others by enough_m with the least turn and
/// shift (|yaw| / max_yaw_rad + |offset| / max_offset_m smallest; straight
/// in, when it clears), else the one with the largest clearance.
ApproachChoice ChooseApproach(const Eigen::Vector2d& p_b_xy, const std::vector<Eigen::Vector2d>& others_xy,
                              const ApproachGeometry& g);
/// Every approach the geometry allows, best first: within max_yaw_rad,
/// those that clear the others by enough_m with the least turn and shift
/// first (ChooseApproach's choice is the front), then those that clear at
/// all by clearance, largest first; then the same two of the approaches
/// turned past max_yaw_rad up to reach_yaw_rad; last every one that does
/// not clear, by clearance.
std::vector<ApproachChoice> RankApproaches(const Eigen::Vector2d& p_b_xy, const std::vector<Eigen::Vector2d>& others_xy,
                                           const ApproachGeometry& g);

}  // namespace spatula::trials
