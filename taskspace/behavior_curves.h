#pragma once

// The task-space NLP of each sub-behaviour of Section II-D2: the blade's
// path between the same task poses the collocation behaviours aim at
// (planner::ComputeBurgerTargets: scoop-ready, under the burger, lifted),
// and the same task-space constraints where they are task-space ones: the
// scoop's tip-on-grill path (Constraints 11, 12), the lift (Constraint 13),
// the flip's roll, its friction cone until the release and its landing aim
// (Constraint 14), the cone on the blade's specific force (Constraint 8),
// and the site's limits (Constraint 1). Joint limits are not here: they are
// checked on the joint trajectory that inverse kinematics makes of the
// curve (taskspace/joint_limit_check.h).

#include <Eigen/Core>

#include "planner/behaviors.h"
#include "planner/world.h"
#include "taskspace/curve_nlp.h"

namespace spatula::taskspace {

/// A ball fixed in the blade's frame that bounds a part of the arm: a wrist
/// geom centred on joint 6's axis (taskspace/arm_clearance.h
/// ArmClearance::BladeFixedBalls).
struct BladeFixedBall {
  Eigen::Vector3d p_S = Eigen::Vector3d::Zero();  ///< centre, m, blade frame
  double radius_m = 0;
};

/// What every sub-behaviour's NLP is built from: the believed world, the
/// planner's options (mu, the cone, the flip's roll and aim, ...), the burger
/// and its location p_b (bottom centre, m, world); and the wrist's balls,
/// which the flip keeps wrist_margin_m above the grill (none: no such rows).
struct BehaviorContext {
  const planner::PlannerWorld* world = nullptr;
  const planner::PlannerOptions* options = nullptr;
  planner::BurgerParams burger;
  Eigen::Vector3d p_b_W = Eigen::Vector3d::Zero();
  std::vector<BladeFixedBall> wrist_balls_S = {};
  /// The arm check's margin (ArmClearanceOptions::margin_m) and 5 mm for
  /// the rows' sampling, m.
  double wrist_margin_m = 0.01;
};

/// The site's pose at joint angles q (rad).
BladePose SitePoseAt(const planner::PlannerWorld& world, const JointVec<double>& q);

/// go_to: from `start` to the scoop-ready pose (Constraint 10), the blade's
/// corners above the grill's edges (h_g + 5.5 cm) for the first three
/// quarters of the time. Variables: T in [0.3, 1.5] s and the path's rise
/// in [0, 0.3] m (StraightPath).
CurveNlp GoToCurve(const BehaviorContext& c, const BladePose& start);
/// scoop: the tip slides on the grill from scoop-ready to flat under the
/// burger (Constraints 11, 12): progress along the approach, the pitch
/// falling linearly with it from o*_y to 0, the height that keeps the tip
/// on the grill. T in [0.2, scoop_max_duration_s] s.
CurveNlp ScoopCurve(const BehaviorContext& c);
/// pickup: straight from under the burger to the lifted pose (Constraint
/// 13), the cone at the blade centre throughout. T in [0.2, 0.8] s.
CurveNlp PickupCurve(const BehaviorContext& c);
/// flip: from `start` (the lifted pose) the blade rolls by flip_roll_rad
/// about its own x axis, rigidly about a parallel axis h above the blade
/// (so that the roll presses the patty into the blade), the roll led or
/// lagged by b1, b2, while the blade moves by d (world), rises on an arc
/// (e, f) and swings across itself on another (g1, g2). Constraint 14, at
/// the collocation flip's nodes (PlannerOptions::num_nodes over T): the cone
/// at the patty (flip_burger_on_blade_S) up to the release node (the last of
/// the first flip_contact_fraction of them); there the blade barely presses
/// and the ballistic landing (planner/burger_flight.h) is upside down and
/// within the aim's margin of p_b + flip_aim_offset_W + `aim_offset_W`;
/// after it the blade falls away; the end height h_g + 0.1 to h_g + 0.4,
/// the height cap, the box over p_b, the blade's x axis. Variables (x): T in
/// [0.25, 1] s, h in [0, 0.3] m, d in [-0.1, 0.1]^2 x [-0.05, 0.3] m, b1 in
/// [-0.9, 0.9], b2 in [-2, 2], e in [-0.1, 0.3] m, f in [-1, 1] m, g1 in
/// [-0.3, 0.3] m, g2 in [-1, 1] m.
CurveNlp FlipCurve(const BehaviorContext& c, const BladePose& start, const Eigen::Vector2d& aim_offset_W);
/// turn_back: straight from `start` to the home pose (Constraint 15), the
/// blade's corners 1 cm above the grill. T in [0.3, 1.5] s.
CurveNlp TurnBackCurve(const planner::PlannerWorld& world, const planner::PlannerOptions& options,
                       const BladePose& start);
/// translate: straight from `start` to `goal`, the cone at the blade centre
/// throughout (Constraints 8, 9) when options.translate_cone. T in [0.3, 2] s.
CurveNlp TranslateCurve(const planner::PlannerWorld& world, const planner::PlannerOptions& options,
                        const BladePose& start, const BladePose& goal);

}  // namespace spatula::taskspace
