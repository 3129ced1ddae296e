#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "planner/world.h"
#include "taskspace/arm_clearance.h"
#include "taskspace/joint_tracking.h"
#include "taskspace/task_space_plan.h"
#include "trials/trial_planner.h"

namespace spatula::trials {

/// The task-space planner (taskspace/, the method of the paper's [8]):
/// optimal blade curves in SE(3), inverse kinematics at the tracking rate,
/// the joint trajectory checked against the arm's limits (retimed where the
/// task lets a segment's duration stretch) and, once set_arm_clearance is
/// given the believed model's arm, its links' clearance to the grill. Registered as
/// "task_space" (trials/planner_factory.h). It plans in `world` with
/// `options` (mu, the cone, the flip's roll, aim and release) for a burger
/// described by `burger`: all three are what the robot believes. A plan that
/// fails says which sub-behaviour, which sample and which joint or limit.
class TaskSpacePlanner : public TrialPlanner {
 public:
  TaskSpacePlanner(planner::PlannerWorld world, planner::PlannerOptions options, planner::BurgerParams burger,
                   taskspace::JointTrackingOptions tracking = {});

  /// Checks every segment's arm links against the grill with `clearance`
  /// (built from the believed model); without it they are not checked.
  /// The flip's curve then keeps the wrist's balls (ArmClearance::BladeFixedBalls) above the grill.
  void set_arm_clearance(taskspace::ArmClearance clearance);

  std::string name() const override { return "task_space"; }
  bool ValidateBurgerLocation(const Eigen::Vector3d& p_b_W, std::string* error) const override;
  PlannedMotion PlanPickupAndFlip(const FlipRequest& request) override;
  /// The flip alone from the end of `plan`'s pickup, aimed as `request` says.
  PlannedMotionSegment ReplanFlip(const FlipRequest& request, const PlannedMotion& plan) override;
  PlannedMotionSegment PlanTurnBack(const FlipRequest& request, const NodeTrajectory& after) override;
  PlannedMotionSegment PlanTranslate(const TranslateRequest& request) override;
  bool FlatBladeAt(const Eigen::Vector3d& p_WS, JointVec<double>* q, std::string* error) const override;

 private:
  planner::PlannerOptions OptionsFor(const FlipRequest& request) const;
  taskspace::SegmentChecks Checks() const;
  taskspace::BehaviorContext ContextFor(const FlipRequest& request, const planner::PlannerOptions& options) const;
  planner::PlannerWorld world_;
  planner::PlannerOptions options_;
  planner::BurgerParams burger_;
  taskspace::JointTrackingOptions tracking_;
  std::optional<taskspace::ArmClearance> clearance_;
  std::vector<taskspace::BladeFixedBall> wrist_balls_S_;
};

}  // namespace spatula::trials
