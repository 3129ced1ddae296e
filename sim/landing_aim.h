#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "planner/sequence_planner.h"
#include "planner/world.h"
#include "sim/judges.h"
#include "sim/kitchen.h"
#include "sim/tracker.h"

namespace spatula::sim {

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
  /// The aim offset (PlannerOptions::flip_aim_offset_W) of the final plan, m.
  Eigen::Vector2d aim_offset_W = Eigen::Vector2d::Zero();
  double wall_time_s = 0;  ///< simulations and replans, s
  std::string message;
};

/// Simulates `*plan` (go_to, scoop, pickup, flip, turn_back from the home
/// keyframe) in `nominal_model`, the world as the planner believes it to be,
/// with the burger flat at `p_b` (m, world, bottom centre); judges where the
/// flip lands against p_b; while the miss exceeds the tolerance, replans flip
/// and turn_back (from the pickup's end, warm-started from the previous
/// solution) with the aim shifted by minus the accumulated miss, and
/// simulates again. Does nothing more if the nominal pickup does not hold
/// the burger on the blade (there is no flip to predict). Leaves `*plan` with the flip whose prediction misses
/// least (unchanged if no replan helps or a replan fails). `options` are the
/// planner options the plan was made with. `nominal_model` is not modified.
LandingAimReport AimLandingWithForwardModel(const mjModel* nominal_model, const KitchenLayout& layout,
                                            const planner::PlannerWorld& world,
                                            const planner::PlannerOptions& options,
                                            const planner::BurgerParams& burger, const Eigen::Vector3d& p_b,
                                            const TrackerOptions& tracker, const LandingAimOptions& aim,
                                            planner::Plan* plan);

}  // namespace spatula::sim
