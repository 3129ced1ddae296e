#pragma once

#include <string>

#include <Eigen/Core>

#include "planner/inverse_kinematics.h"
#include "planner/segment_nlp.h"
#include "planner/world.h"

namespace spatula::planner {

/// Names of the sub-behaviours, as plan files and reports spell them.
inline constexpr const char* kGoTo = "go_to";
inline constexpr const char* kScoop = "scoop";
inline constexpr const char* kPickup = "pickup";
inline constexpr const char* kFlip = "flip";
inline constexpr const char* kTurnBack = "turn_back";
inline constexpr const char* kTranslate = "translate";
inline constexpr const char* kWithdraw = "withdraw";

/// Where a segment starts (Constraint 16: the previous segment's end state).
struct SegmentStart {
  JointVec<double> q = JointVec<double>::Zero();   ///< rad
  JointVec<double> qd = JointVec<double>::Zero();  ///< rad/s
};

/// One sub-behaviour's NLP with its initial guess, or why it could not be
/// built (an unreachable goal pose).
struct SegmentProblem {
  bool ok = false;
  std::string message;
  SegmentSpec spec;
  NodeTrajectory guess;
  JointVec<double> q_goal = JointVec<double>::Zero();  ///< IK solution of the end pose
};

/// The spatula poses the pickup-and-flip behaviour aims at for a burger whose
/// bottom centre is at p_b (m, world; p_b.z is the grill surface under it).
struct BurgerTargets {
  SitePoseTarget scoop_ready;  ///< Constraint 10 / 11 start
  SitePoseTarget under_burger;  ///< Constraint 11 end: blade flat at p_b
  SitePoseTarget lifted;        ///< Constraint 13
  double grill_height_m = 0;    ///< h_g used by Constraint 12 (= p_b.z)
};
BurgerTargets ComputeBurgerTargets(const PlannerWorld& world, const PlannerOptions& options,
                                   const BurgerParams& burger, const Eigen::Vector3d& p_b);

/// Translate (Constraint 9, with the cone of Constraint 8 at every node).
SegmentProblem MakeTranslateProblem(const PlannerWorld& world, const PlannerOptions& options,
                                    const SegmentStart& start, const SitePoseTarget& goal);
/// Go to burger (Constraint 10).
SegmentProblem MakeGoToProblem(const PlannerWorld& world, const PlannerOptions& options,
                               const BurgerParams& burger, const Eigen::Vector3d& p_b,
                               const SegmentStart& start);
/// Scoop (Constraints 11, 12).
SegmentProblem MakeScoopProblem(const PlannerWorld& world, const PlannerOptions& options,
                                const BurgerParams& burger, const Eigen::Vector3d& p_b,
                                const SegmentStart& start);
/// Pickup (Constraint 13, the cone at every node).
SegmentProblem MakePickupProblem(const PlannerWorld& world, const PlannerOptions& options,
                                 const BurgerParams& burger, const Eigen::Vector3d& p_b,
                                 const SegmentStart& start);
/// Flip (Constraint 14).
SegmentProblem MakeFlipProblem(const PlannerWorld& world, const PlannerOptions& options,
                               const BurgerParams& burger, const Eigen::Vector3d& p_b,
                               const SegmentStart& start);
/// Withdraw: a free move of the bare blade (no burger, no cone) from `start`
/// to `goal`, ending at rest, in a narrow corridor around the straight line,
/// the blade within 5 degrees of flat, its four corners (mid-thickness) at
/// least `floor_height_m` high (m, world). The transfer pulls the blade from
/// under a patty set down on the tray with it, the floor at the tray's top.
SegmentProblem MakeWithdrawProblem(const PlannerWorld& world, const PlannerOptions& options,
                                   const SegmentStart& start, const SitePoseTarget& goal, double floor_height_m);
/// Turn back (Constraint 15).
SegmentProblem MakeTurnBackProblem(const PlannerWorld& world, const PlannerOptions& options,
                                   const SegmentStart& start);

}  // namespace spatula::planner
