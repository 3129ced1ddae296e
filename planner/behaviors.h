#pragma once

#include <functional>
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

/// When a Make*Problem makes its problem's initial guess (inverse
/// kinematics to the end pose, and for the scoop along its path): at once,
/// or when a cold solve asks for it (EnsureGuess). The sequence planner asks
/// for kOnDemand where it has a warm seed, which needs no guess: the IK was
/// 17 % of a warm plan.
enum class GuessTiming { kNow, kOnDemand };

/// One sub-behaviour's NLP with its initial guess, or why it could not be
/// built (an unreachable goal pose).
struct SegmentProblem {
  /// The problem, and its guess once made, are good to solve; false with
  /// `message` otherwise.
  bool ok = false;
  std::string message;
  SegmentSpec spec;
  NodeTrajectory guess;                                ///< once has_guess
  JointVec<double> q_goal = JointVec<double>::Zero();  ///< IK solution of the end pose, once has_guess
  /// Makes guess and q_goal from spec (which a caller may amend first);
  /// false with `message` when the end pose has no IK solution.
  std::function<bool(SegmentProblem*)> make_guess;
  bool has_guess = false;
};

/// Makes `problem`'s guess if it has none yet (make_guess, once); ok ends
/// false, with the message, if it cannot be made. Returns ok.
bool EnsureGuess(SegmentProblem* problem);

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
                                    const SegmentStart& start, const SitePoseTarget& goal,
                                    GuessTiming timing = GuessTiming::kNow);
/// Go to burger (Constraint 10).
SegmentProblem MakeGoToProblem(const PlannerWorld& world, const PlannerOptions& options,
                               const BurgerParams& burger, const Eigen::Vector3d& p_b,
                               const SegmentStart& start,
                               GuessTiming timing = GuessTiming::kNow);
/// Scoop (Constraints 11, 12).
SegmentProblem MakeScoopProblem(const PlannerWorld& world, const PlannerOptions& options,
                                const BurgerParams& burger, const Eigen::Vector3d& p_b,
                                const SegmentStart& start,
                                GuessTiming timing = GuessTiming::kNow);
/// Pickup (Constraint 13, the cone at every node).
SegmentProblem MakePickupProblem(const PlannerWorld& world, const PlannerOptions& options,
                                 const BurgerParams& burger, const Eigen::Vector3d& p_b,
                                 const SegmentStart& start,
                                 GuessTiming timing = GuessTiming::kNow);
/// Flip (Constraint 14).
SegmentProblem MakeFlipProblem(const PlannerWorld& world, const PlannerOptions& options,
                               const BurgerParams& burger, const Eigen::Vector3d& p_b,
                               const SegmentStart& start,
                               GuessTiming timing = GuessTiming::kNow);
/// Withdraw: a free move of the bare blade (no burger, no cone) from `start`
/// to `goal`, ending at rest, in a narrow corridor around the straight line,
/// the blade within 5 degrees of flat, its four corners (mid-thickness) at
/// least `floor_height_m` high (m, world). The transfer pulls the blade from
/// under a patty set down on the tray with it, the floor at the tray's top.
SegmentProblem MakeWithdrawProblem(const PlannerWorld& world, const PlannerOptions& options,
                                   const SegmentStart& start, const SitePoseTarget& goal, double floor_height_m,
                                   GuessTiming timing = GuessTiming::kNow);
/// Turn back (Constraint 15).
SegmentProblem MakeTurnBackProblem(const PlannerWorld& world, const PlannerOptions& options,
                                   const SegmentStart& start,
                                   GuessTiming timing = GuessTiming::kNow);

}  // namespace spatula::planner
