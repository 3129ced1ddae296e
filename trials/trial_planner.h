#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "common/joints.h"
#include "common/node_trajectory.h"

namespace spatula::trials {

/// The names of a pickup-and-flip's sub-behaviours, in order.
inline constexpr const char* kGoTo = "go_to";
inline constexpr const char* kScoop = "scoop";
inline constexpr const char* kPickup = "pickup";
inline constexpr const char* kFlip = "flip";
inline constexpr const char* kTurnBack = "turn_back";
/// The names of a transfer's own sub-behaviours (after go_to, scoop, pickup
/// and before turn_back): the carry legs on the flat blade ("carry1",
/// "carry2", ...), the set-down onto the tray and the blade's withdrawal from
/// under the patty.
inline constexpr const char* kCarry = "carry";
inline constexpr const char* kSetDown = "set_down";
inline constexpr const char* kWithdraw = "withdraw";

/// One planned (or failed) sub-behaviour: a timed joint trajectory and how
/// the planner got it.
struct PlannedMotionSegment {
  std::string name;    ///< go_to, scoop, pickup, flip, turn_back, or a translate leg
  bool success = false;
  std::string status;  ///< the solver's status name
  int iterations = 0;
  double solve_time_s = 0;  ///< wall time of every attempt at this segment, s
  bool warm_started = false;  ///< solved warm: from a plan library's seed, or a flip replan from the flip before it
  std::string transcription;  ///< the NLP it was solved in ("paper", "condensed"); empty for other planners
  std::string linear_solver;  ///< of its KKT systems ("dense", "mumps"); empty for other planners
  std::string message;
  NodeTrajectory trajectory;  ///< its duration T is the segment's, s
};

/// A chain of sub-behaviours, each starting where the previous one ends.
struct PlannedMotion {
  bool success = false;
  std::string message;
  std::vector<PlannedMotionSegment> segments;
  /// Sum of the segments' solve times, s.
  double solve_time_s() const;
  /// Index of the segment named `name`, -1 if none.
  int Find(const std::string& name) const;
};

/// What a pickup-and-flip is planned for: what the robot believes, never the
/// simulated truth.
struct FlipRequest {
  /// The burger's bottom centre as located (p_b of the paper), m, world.
  Eigen::Vector3d p_b_W = Eigen::Vector3d::Zero();
  /// The arm's joint angles at the start, rad (at rest).
  JointVec<double> q_start = JointVec<double>::Zero();
  /// Where the flip aims the landing relative to p_b, m, world (x, y): zero,
  /// or a forward model's correction.
  Eigen::Vector2d aim_offset_W = Eigen::Vector2d::Zero();
  /// Where the patty should come to rest relative to p_b, m, world (x, y):
  /// zero (where it lay), or a spot clear of other patties. The landing
  /// aim's forward model measures its misses from there.
  Eigen::Vector2d land_offset_W = Eigen::Vector2d::Zero();
  /// The scoop's approach direction off world +x, rad
  /// (planner::PlannerOptions::approach_yaw_rad, added to the planner's own):
  /// zero, or turned to clear a neighbouring patty.
  double approach_yaw_rad = 0;
};

/// What a translate (a carry on the flat blade) is planned for.
struct TranslateRequest {
  JointVec<double> q_start = JointVec<double>::Zero();   ///< rad
  JointVec<double> qd_start = JointVec<double>::Zero();  ///< rad/s
  Eigen::Vector3d p_WS_goal = Eigen::Vector3d::Zero();   ///< blade centre at the goal, m, world (blade flat)
  std::string name = "translate";                        ///< the segment's name
};

/// What a transfer (a patty from the grill to the tray: go to, scoop,
/// pickup, carry on the flat blade over the grill's side wall, set down,
/// withdraw the blade, turn back) is planned for.
struct TransferRequest {
  /// The burger's bottom centre as located, m, world.
  Eigen::Vector3d p_b_W = Eigen::Vector3d::Zero();
  /// Where its bottom centre is to rest: a spot on the tray's top face, m, world.
  Eigen::Vector3d p_tray_W = Eigen::Vector3d::Zero();
  /// The arm's joint angles at the start, rad (at rest).
  JointVec<double> q_start = JointVec<double>::Zero();
  /// The low side wall the carry crosses on its way to the tray: the world y
  /// of its middle and the world z of its top, m (sim/models/kitchen.xml's
  /// wall_right; a trial reads them from its believed model).
  double wall_y_m = 0.36;
  double wall_top_z_m = 0.122;
  /// The carry legs' cone uses this share of the planner's mu (the pickup
  /// keeps all of it, as the pickup-and-flip does): at the friction itself a
  /// carry rides the cone's boundary and MuJoCo's soft contact lets the
  /// patty creep (trials/translate_trial.h: 17 mm over a carry; a few mm at 85 %).
  double carry_friction_safety = 0.85;
  /// How far ahead of p_tray_W (along the blade's x axis at the set-down,
  /// away from the robot's base) the set-down puts the patty's centre, m,
  /// to make up for the withdraw dragging it back (CollocationPlanner says
  /// what was measured).
  double set_down_lead_m = std::numeric_limits<double>::quiet_NaN();
  /// The scoop's approach direction off world +x, rad (FlipRequest's).
  double approach_yaw_rad = 0;
};

/// The planner a trial uses, behind a small interface so that another one
/// (for example a task-space baseline) runs in the same harness and is judged
/// the same way. Every call returns a result with a reason; none throws.
class TrialPlanner {
 public:
  virtual ~TrialPlanner() = default;
  /// A short name for records ("collocation").
  virtual std::string name() const = 0;
  /// Whether `p_b_W` is a burger location this planner can plan for; false
  /// with a message naming the value and the bound.
  virtual bool ValidateBurgerLocation(const Eigen::Vector3d& p_b_W, std::string* error) const = 0;
  /// Go to, scoop, pickup, flip, turn back (Section III).
  virtual PlannedMotion PlanPickupAndFlip(const FlipRequest& request) = 0;
  /// The flip again from the end of `plan`'s pickup, aimed as `request`
  /// says, without its turn back (a landing aim tries several). The default
  /// plans the whole pickup-and-flip again and returns its flip.
  virtual PlannedMotionSegment ReplanFlip(const FlipRequest& request, const PlannedMotion& plan);
  /// The turn back from the end state of `after` (a flip).
  virtual PlannedMotionSegment PlanTurnBack(const FlipRequest& request, const NodeTrajectory& after) = 0;
  /// One carry on the flat blade.
  virtual PlannedMotionSegment PlanTranslate(const TranslateRequest& request) = 0;
  /// A patty from the grill to a spot on the tray (TransferRequest). The
  /// default fails, naming the planner: not every planner can.
  virtual PlannedMotion PlanTransfer(const TransferRequest& request);
  /// Joint angles that put the blade centre flat at `p_WS` (m, world), from
  /// the robot's home posture; false with a message when there are none.
  virtual bool FlatBladeAt(const Eigen::Vector3d& p_WS, JointVec<double>* q, std::string* error) const = 0;
};

}  // namespace spatula::trials
