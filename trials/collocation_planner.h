#pragma once

#include <memory>
#include <string>
#include <vector>

#include "planner/plan_library.h"
#include "planner/sequence_planner.h"
#include "planner/world.h"
#include "trials/trial_planner.h"

namespace spatula::trials {

/// The paper's planner (planner/): direct collocation, one NLP per
/// sub-behaviour, chained by end-point continuity. It plans in `world` with
/// `options` (its friction cone uses options.mu) for a burger described by
/// `burger`: all three are what the robot believes.
class CollocationPlanner : public TrialPlanner {
 public:
  CollocationPlanner(planner::PlannerWorld world, planner::PlannerOptions options, planner::BurgerParams burger);

  std::string name() const override { return "collocation"; }
  bool ValidateBurgerLocation(const Eigen::Vector3d& p_b_W, std::string* error) const override;
  PlannedMotion PlanPickupAndFlip(const FlipRequest& request) override;
  /// Warm-started from `plan`'s flip: from its solution and, when it is the
  /// last flip this planner solved, its multipliers too.
  PlannedMotionSegment ReplanFlip(const FlipRequest& request, const PlannedMotion& plan) override;
  PlannedMotionSegment PlanTurnBack(const FlipRequest& request, const NodeTrajectory& after) override;
  PlannedMotionSegment PlanTranslate(const TranslateRequest& request) override;
  /// go_to, scoop, pickup as PlanPickupAndFlip plans them; carry1 to above
  /// the side wall, carry2 to above the spot (translates, the blade flat,
  /// the cone at carry_friction_safety mu); set_down (a translate down onto
  /// the tray, pressed scoop_press_m into it); withdraw (the blade pulled
  /// back along its -x from under the patty, planner MakeWithdrawProblem);
  /// turn_back home.
  PlannedMotion PlanTransfer(const TransferRequest& request) override;
  bool FlatBladeAt(const Eigen::Vector3d& p_WS, JointVec<double>* q, std::string* error) const override;

  /// Pickup-and-flips from the library's start warm-start from its nearest
  /// plan (planner::PlanPickupAndFlipFromLibrary); null: always cold.
  void set_plan_library(std::shared_ptr<const planner::PlanLibrary> library) { library_ = std::move(library); }

  const planner::PlannerWorld& world() const { return world_; }
  const planner::PlannerOptions& options() const { return options_; }

 private:
  planner::PlannerOptions OptionsFor(const FlipRequest& request) const;
  planner::PlannerWorld world_;
  planner::PlannerOptions options_;
  planner::BurgerParams burger_;
  std::shared_ptr<const planner::PlanLibrary> library_;
  // The flips solved for the current pickup-and-flip (PlanPickupAndFlip,
  // then each ReplanFlip): a replan from one of them for a shifted aim
  // starts from its solution and multipliers.
  std::vector<planner::SegmentSeed> flip_seeds_;
  void RememberFlip(const planner::PlannedSegment& flip);
  const planner::SegmentSeed* FlipSeedOf(const NodeTrajectory& flip) const;
};

}  // namespace spatula::trials
