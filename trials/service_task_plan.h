#pragma once

#include <vector>

#include <Eigen/Core>

#include "common/joints.h"
#include "planner/world.h"
#include "trials/believed_world.h"
#include "trials/landing_aim.h"
#include "trials/service.h"
#include "trials/service_scheduler.h"
#include "trials/swept_blade.h"
#include "trials/trial_planner.h"

namespace spatula::trials {

/// What every task of a shift is planned with: the robot's planner and its
/// world, and what the tasks share.
struct ServicePlanning {
  TrialPlanner* planner = nullptr;
  const BelievedWorld* world = nullptr;
  planner::PlannerOptions planner_options;  ///< as the planner was made (its scoop approach and descent band)
  TransferRequest transfer_template;        ///< the side wall of the believed kitchen, which every transfer crosses
  LandingAimOptions landing_aim;
  double max_approach_yaw_rad = 0.35;  ///< ServiceOptions'
  /// Approaches planned at most per task until one's swept blade clears
  /// (PlanServiceTask).
  int max_approach_tries = 3;
  Eigen::Vector3d tray_W = Eigen::Vector3d::Zero();  ///< ServiceOptions'
};

/// A task's plan: what it was planned for and what it cost.
struct ServiceTaskPlan {
  ServiceTaskKind kind = ServiceTaskKind::kFlip;
  int burger = -1;
  Eigen::Vector3d located_W = Eigen::Vector3d::Zero();  ///< where the camera saw the patty (bottom centre), m, world
  int spot = 0;                                         ///< the tray spot (a transfer)
  Eigen::Vector3d tray_spot_W = Eigen::Vector3d::Zero();  ///< its bottom centre there, m, world
  ApproachChoice approach;
  Eigen::Vector2d land_offset_W = Eigen::Vector2d::Zero();  ///< a flip's landing away from the others, m, world
  PlannedMotion motion;
  /// The planned blade's clearance from the other patties (PlannedSweep).
  SweptClearance swept;
  int approaches_tried = 0;  ///< approaches planned before this one was taken
  double decided_s = 0;   ///< shift time the robot decided, s
  double planning_s = 0;  ///< wall time of every solve, s
};

/// A planned blade whose low part keeps this far from every other patty's
/// rim clears them, m: the camera's and the tracking's few mm.
inline constexpr double kSweptEnoughM = 0.005;
/// The blade's bottom counts as low where it is below a patty's top and
/// this, m: the believed thickness's few mm of error.
inline constexpr double kSweptLowMarginM = 0.003;

/// The approach geometry of the believed blade and burger, the planner's
/// scoop approach and descent band, and ServicePlanning's yaw range.
ApproachGeometry Geometry(const ServicePlanning& planning);

/// How close the blade of `motion` comes to the others at `others_xy_W`
/// (m, world): SweptBladeClearance on the believed kitchen, low below the
/// believed patty's top and kSweptLowMarginM.
SweptClearance PlannedSweep(const ServicePlanning& planning, const PlannedMotion& motion,
                            const std::vector<Eigen::Vector2d>& others_xy_W);

/// The blade's approach (turn and sideways offset) to the patty at `p_xy_W`
/// that clears the others at `others_xy_W` (m, world), for the believed
/// blade and burger and the planner's scoop approach and descent band.
ApproachChoice ServiceApproach(const ServicePlanning& planning, const Eigen::Vector2d& p_xy_W,
                               const std::vector<Eigen::Vector2d>& others_xy_W);

/// Where a flip of the patty at `p_xy_W` should land, relative to where it
/// lies, m, world: 2 cm away from the other patties within 20 cm (centre to
/// centre), along the sum of the directions away from each weighted by one
/// over its distance, so that a patty between two neighbours lands away
/// from both (the nearest one alone pushed service.yaml's b2 toward b3);
/// else zero.
Eigen::Vector2d LandAway(const Eigen::Vector2d& p_xy_W, const std::vector<Eigen::Vector2d>& others_xy_W);

/// Plans `kind` for patty `burger`, located at `located_W` (m, world), the
/// others at `others_xy_W`, from the arm at rest at `q_start` (rad); a
/// transfer to tray spot `spot`. A flip is planned and aimed as a flip
/// trial's (PlanAimedFlip). The approaches are tried in RankApproaches'
/// order (the first is ServiceApproach's), at most max_approach_tries and
/// past the first only those whose footprint clears, until the planned
/// blade's swept clearance is kSweptEnoughM; else the plan whose blade came
/// closest to clearing. planning_s is the wall time of every try.
ServiceTaskPlan PlanServiceTask(const ServicePlanning& planning, ServiceTaskKind kind, int burger,
                                const Eigen::Vector3d& located_W, const std::vector<Eigen::Vector2d>& others_xy_W,
                                const JointVec<double>& q_start, int spot);

/// The planned lead (motion start to the end of the scoop: the patty leaves
/// the grill) and the whole motion's duration, s.
void LeadAndDuration(const PlannedMotion& motion, double* lead_s, double* duration_s);

}  // namespace spatula::trials
