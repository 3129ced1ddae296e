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

/// A translate trial (the paper's Fig. 6): the burger starts on the flat
/// blade at the first key point and is carried to each next one in turn, one
/// NLP per leg chained by end-point continuity, all tracked in one run.
struct TranslateTrialOptions {
  /// Blade-centre key points visited in order, m, world (at least two).
  std::vector<Eigen::Vector3d> waypoints;
  /// The burger's offset on the blade from its centre at the start, m, blade frame (x-y).
  Eigen::Vector2d burger_offset_S = Eigen::Vector2d::Zero();
  /// The trial's world (the truth the simulator runs).
  sim::WorldPerturbation perturbation;
  /// What the robot believes (trials/belief.h; its grill height is unused).
  Belief belief;
  /// The planner's cone uses this share of the believed blade friction: at the
  /// friction itself the carry rides the cone's boundary and the burger
  /// creeps about 17 mm over a carry in MuJoCo's soft contact; at 85 % it
  /// stays within a few mm.
  double friction_safety = 0.85;
  planner::PlannerOptions planner;  ///< its mu is set from the believed blade friction
  /// The planner's kind (trials/planner_factory.h), made with `planner`.
  std::string planner_kind = "collocation";
  sim::TrackerOptions tracker;
  /// After the last leg the arm holds still this long before that leg is
  /// judged, s, so that a burger still sliding off counts.
  double settle_s = 0.5;
  /// Called after each leg (and once at the start, as "start").
  sim::SegmentEndHook on_leg_end;
  bool IsValid(std::string* error) const;
};

/// One leg's verdict and tracking.
struct TranslateLeg {
  Eigen::Vector3d from_W = Eigen::Vector3d::Zero(), to_W = Eigen::Vector3d::Zero();  ///< key points, m, world
  sim::TranslateVerdict verdict;
  double max_blade_error_m = 0, rms_blade_error_m = 0;
};

struct TranslateTrialResult {
  FlipTrialResult::Status status = FlipTrialResult::Status::kOk;
  std::string message;
  double planner_mu = 0;  ///< the friction coefficient the cone was planned with
  Belief belief;          ///< the belief planned with, resolved
  std::vector<PlanningReport> planning;
  std::vector<TranslateLeg> legs;
  int legs_passed = 0;
  sim::TrackingResult tracking;
  std::vector<sim::TrajectorySegment> segments;
  std::vector<sim::BadContact> bad_contacts;
  double total_solve_time_s() const;
};

/// The whole translate trial on the world at `model_path`. Bad input and
/// failed plans are results, never crashes.
TranslateTrialResult RunTranslateTrial(const std::string& model_path, const TranslateTrialOptions& options);

}  // namespace spatula::trials
