#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "planner/world.h"
#include "sim/contacts.h"
#include "sim/judges.h"
#include "sim/perturbation.h"
#include "sim/track_and_judge.h"
#include "sim/tracker.h"
#include "trials/belief.h"
#include "trials/flip_trial.h"

namespace spatula::trials {

/// A transfer trial: the patty flat on the grill, the arm at home, a
/// transfer to a spot on the tray planned for where it truly lies
/// (TrialPlanner::PlanTransfer, the collocation planner), tracked, and judged
/// (sim::JudgeTransfer) once it has settled.
struct TransferTrialOptions {
  /// The patty's bottom centre on the grill, m, world (z = grill height).
  Eigen::Vector3d burger_p_W = Eigen::Vector3d(0.75, 0.0, 0.072);
  /// Where its bottom centre is to rest, m, world (x-y; z is the tray's
  /// top); NaN: the centre of the tray's top face.
  Eigen::Vector2d tray_spot_xy_W = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// The trial's world (the truth the simulator runs); nothing of it reaches
  /// the planner or the controller.
  sim::WorldPerturbation perturbation;
  /// What the robot believes (trials/belief.h). Its grill height NaN:
  /// burger_p_W.z().
  Belief belief;
  planner::PlannerOptions planner;  ///< its mu is set from the believed blade friction
  /// The planner's kind (trials/planner_factory.h), made with `planner`.
  std::string planner_kind = "collocation";
  /// The carry's share of mu and the set-down lead (TransferRequest's; NaN
  /// lead: the planner's measured default).
  double carry_friction_safety = 0.85;
  double set_down_lead_m = std::numeric_limits<double>::quiet_NaN();
  sim::TrackerOptions tracker;
  sim::TransferCriteria judge;
  /// After the plan ends the arm holds still this long before the patty is
  /// judged, s (and up to as long again while it still moves).
  double settle_s = 0.5;
  /// "Touches" means "touched in the last contact_window_s", s.
  double contact_window_s = 0.1;
  /// Diagnostic: track the plan only up to and including this segment (the
  /// arm then holds its end), e.g. "set_down" to leave out the withdraw.
  /// Empty: all of it.
  std::string truncate_after;
  /// Called as each planned segment ends (and once at the start, as "start").
  sim::SegmentEndHook on_segment_end;
  bool IsValid(std::string* error) const;
};

/// Where the patty was when a segment ended.
struct PattyAtSegmentEnd {
  std::string segment;
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();  ///< centre, m, world
  /// Centre in the blade frame, m (sim::BurgerInBlade).
  Eigen::Vector3d p_SB = Eigen::Vector3d::Zero();
};

struct TransferTrialResult {
  FlipTrialResult::Status status = FlipTrialResult::Status::kOk;
  std::string message;
  Belief belief;           ///< the belief planned with, resolved
  double planner_mu = 0;   ///< mu of the pickup's cone (the carries use carry_friction_safety of it)
  Eigen::Vector3d spot_W = Eigen::Vector3d::Zero();  ///< where the patty was to rest (bottom centre), m, world
  std::vector<PlanningReport> planning;
  double plan_solve_time_s = 0;  ///< every segment's solve, s
  double motion_time_s = 0;      ///< the tracked plan's duration, s
  bool judged = false;           ///< the run was tracked and judged
  sim::TransferVerdict verdict;
  /// The patty when judged: centre, m, world, and orientation.
  Eigen::Vector3d p_WB_final = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_WB_final = Eigen::Matrix3d::Identity();
  /// Its bottom centre minus the spot, m, world.
  Eigen::Vector3d set_down_error_W = Eigen::Vector3d::Zero();
  std::vector<PattyAtSegmentEnd> patty_at_segment_end;
  /// The lowest the blade's corners came above the side wall's top while
  /// over its footprint, and the patty's bottom while its rim reached over
  /// it, m; +infinity if never over it. And whether either touched it.
  double blade_min_over_wall_m = std::numeric_limits<double>::infinity();
  double patty_min_over_wall_m = std::numeric_limits<double>::infinity();
  bool blade_touched_wall = false, patty_touched_wall = false;
  sim::TrackingResult tracking;
  std::vector<sim::TrajectorySegment> segments;
  std::vector<sim::BadContact> bad_contacts;
};

/// The whole transfer trial on the world at `model_path`. Bad input and
/// failed plans are results, never crashes.
TransferTrialResult RunTransferTrial(const std::string& model_path, const TransferTrialOptions& options);

/// The low side wall a transfer's carry crosses (the geom wall_right of
/// sim/models/kitchen.xml): its middle y and its top z, m, world, into
/// `*request` (TransferRequest::wall_y_m, wall_top_z_m). False with a
/// message when `model` has no such box of the world body.
bool SideWallInto(const mjModel* model, TransferRequest* request, std::string* error);

}  // namespace spatula::trials
