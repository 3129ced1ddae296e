#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "sim/kitchen.h"
#include "sim/tracker.h"
#include "trials/trial_planner.h"

namespace spatula::trials {

/// Closing the flip's landing aim with a forward model. The planner aims a
/// ballistic landing from the release (planner/burger_flight.h), but its
/// release model leaves a few centimetres out: the blade still pushes the
/// burger for 10-70 ms after the release node, the burger slides a little on
/// the blade during the roll, and the scoop does not always seat it where
/// the planner assumes (at (0.64, -0.33, 0.072) it sits 2 cm further out,
/// half over the tip, and tips over the edge in the roll). The forward model
/// simulates the plan in the world as the planner believes it to be, measures
/// where the burger lands, and replans the flip with its aim shifted by minus
/// that miss (the miss moves with the aim almost one for one), then the turn
/// back from the new flip's end.
struct LandingAimOptions {
  bool enabled = true;
  /// At most this many flip replans, each followed by a forward simulation.
  int max_replans = 2;
  /// Stop once the predicted miss is at most this in x and y, m.
  double tolerance_m = 0.01;
  /// Each forward simulation judges the landing this long after the flip
  /// ends, or up to as long again while the burger still moves faster than
  /// 1 cm/s, s. The burger lands at about the flip's end and comes to rest
  /// within about 0.2 s; the trial's judge waits 1 s and looks again 1 s
  /// later, which would only add simulated rest to every prediction.
  double settle_s = 0.3;
  bool IsValid(std::string* error) const;
};

/// What the forward model did.
struct LandingAimReport {
  bool ran = false;  ///< false: disabled, or the plan had no flip to aim
  int replans = 0;   ///< flip replans (each also replans turn_back)
  /// Predicted landing miss (burger centre minus target, m, world x-y) of
  /// each simulated plan: the original one first, then one per replan.
  std::vector<Eigen::Vector2d> predicted_miss_W;
  /// Whether each simulated flip turned the burger over (top face z < -0.9).
  std::vector<bool> predicted_flipped;
  /// Where the nominal scoop and pickup left the burger: its centre in the
  /// blade frame at the end of the pickup, m (the planner assumes
  /// PlannerOptions::flip_burger_on_blade_S, raised by the half thicknesses).
  Eigen::Vector3d p_SB_after_pickup = Eigen::Vector3d::Zero();
  /// The aim offset (FlipRequest::aim_offset_W) of the final plan, m.
  Eigen::Vector2d aim_offset_W = Eigen::Vector2d::Zero();
  double wall_time_s = 0;     ///< simulations and replans, s
  double solve_time_s = 0;    ///< of the replans alone (flip and turn back), s
  double forward_model_s = 0; ///< of the forward simulations alone, s
  std::string message;
};

/// Simulates `*plan` (go_to, scoop, pickup, flip, turn_back from the home
/// keyframe) in `nominal_model`, the world as the planner believes it to be,
/// with the burger flat at request.p_b_W (m, world, bottom centre); judges
/// where the flip lands against p_b; while the miss exceeds the tolerance,
/// replans the flip through `planner` (from the pickup's end) with the aim
/// shifted by minus the accumulated miss, and simulates again. Does nothing
/// more if the nominal pickup does not hold the burger on the blade (there
/// is no flip to predict). Leaves `*plan` with the flip whose prediction
/// misses least and a turn back planned from its end (unchanged if no
/// replan helps or a replan fails). `burger_thickness_m` is the believed
/// burger's. `nominal_model` is not modified.
LandingAimReport AimLandingWithForwardModel(const mjModel* nominal_model, const sim::KitchenLayout& layout,
                                            TrialPlanner* planner, const FlipRequest& request,
                                            double burger_thickness_m, const sim::TrackerOptions& tracker,
                                            const LandingAimOptions& aim, PlannedMotion* plan);

}  // namespace spatula::trials
