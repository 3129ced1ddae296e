#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "planner/behaviors.h"
#include "planner/sequence_planner.h"
#include "sim/contacts.h"
#include "sim/judges.h"
#include "sim/kitchen.h"
#include "sim/perturbation.h"
#include "sim/landing_aim.h"
#include "sim/tracker.h"
#include "sim/trajectory.h"

namespace spatula::sim {

/// How to judge a tracked run (Section V).
struct JudgeOptions {
  /// Where the flipped burger should land, m, world; NaN: where it started.
  Eigen::Vector2d landing_target_xy_W = Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// The flip is judged this long after the flip segment ends, s (the arm
  /// meanwhile runs turn_back) ...
  double flip_settle_s = 1.0;
  /// ... or, if the burger still moves faster than this, m/s, when it is, up
  /// to flip_settle_s more.
  double settled_speed_m_s = 0.01;
  FlipCriteria flip;
  /// Diagnostic: at the end of pickup, lay the burger centred on the blade
  /// (its z along the blade normal, moving with the blade) so that the flip
  /// is judged on its own even when scoop or pickup failed. Writes only the
  /// burger's qpos/qvel; the arm stays driven by its motors.
  bool seat_burger_before_flip = false;
  bool IsValid(std::string* error) const;
};

/// A trial: the burger flat on the grill, a pickup-and-flip plan from its
/// true location, tracked and judged.
struct TrialOptions {
  /// Burger bottom centre, m, world (z = grill height).
  Eigen::Vector3d burger_p_W = Eigen::Vector3d(0.75, 0.0, 0.072);
  /// friction[0] of the blade and grill geoms; NaN keeps the model's. The
  /// planner's cone uses the blade's.
  double blade_friction = std::numeric_limits<double>::quiet_NaN();
  double grill_friction = std::numeric_limits<double>::quiet_NaN();
  /// The trial's world: the truth the simulator runs (applied after the
  /// planner's world is built from the nominal model). blade_friction and
  /// grill_friction above, when set, override its frictions.
  WorldPerturbation perturbation;
  /// The grill height the planner is told, m: the z of the p_b it plans for
  /// (Table I gives it per location). NaN: burger_p_W.z().
  double planner_grill_height_m = std::numeric_limits<double>::quiet_NaN();
  planner::PlannerOptions planner;  ///< its mu is overwritten by the blade friction
  /// Where the planner is told the burger is (bottom centre, m, world):
  /// called once with the arm at home and the burger placed, e.g. to render
  /// the overhead camera and detect it. Empty: the planner gets the truth.
  std::function<bool(const mjModel*, mjData*, const KitchenLayout&, Eigen::Vector3d* p_b_W, std::string* message)>
      locate_burger;
  TrackerOptions tracker;
  JudgeOptions judge;
  /// Called as each planned segment ends, e.g. to save a frame.
  std::function<void(const std::string& segment, const mjModel*, mjData*)> on_segment_end;
  /// After planning, aim the flip's landing with a forward model of the
  /// nominal world (sim/landing_aim.h).
  LandingAimOptions landing_aim;
  bool IsValid(std::string* error) const;
};

/// One planned segment as reported.
struct PlanningReport {
  std::string name;
  std::string status;
  bool success = false;
  double solve_time_s = 0;
  double duration_s = 0;  ///< T of the segment, s
};

/// What the burger did after the flip started (times from the flip's start, s).
struct FlipEvents {
  double last_blade_contact_s = -1;  ///< last step with burger-blade contact; -1 never
  double landing_s = -1;  ///< first contact with the grill or the world after that; -1 none (or never on the blade)
  Eigen::Vector3d p_WB_landing = Eigen::Vector3d::Zero();  ///< burger centre then, m, world
  double top_face_z_landing = 0;  ///< world z of the burger's z axis then
  double max_height_m = 0;  ///< highest burger centre z during the flip and settling, m, world
};

/// The verdicts of a tracked run; a judge that did not run (segment absent
/// or the plan failed) has judged_* false.
struct TrialResult {
  enum class Status { kOk, kBadInput, kPlanFailed };
  Status status = Status::kOk;
  std::string message;
  Eigen::Vector3d burger_true_W = Eigen::Vector3d::Zero();  ///< m, world (bottom centre)
  /// What the planner was given (the detection with locate_burger), m, world.
  Eigen::Vector3d burger_planned_W = Eigen::Vector3d::Zero();
  std::string locate_message;  ///< locate_burger's message, if it ran
  std::vector<PlanningReport> planning;
  bool judged_scoop = false, judged_pickup = false, judged_flip = false;
  ScoopVerdict scoop;
  PickupVerdict pickup;
  FlipVerdict flip;
  FlipEvents flip_events;
  TrackingResult tracking;
  std::vector<TrajectorySegment> segments;
  std::vector<BadContact> bad_contacts;
  bool burger_seated = false;  ///< JudgeOptions::seat_burger_before_flip was applied
  LandingAimReport landing_aim;  ///< what the forward model predicted and replanned
};

/// Lays the burger of `data` centred on the blade, its bottom face on the
/// blade's top face, with the blade's velocity at that point; then mj_forward.
void SeatBurgerOnBlade(const mjModel* model, mjData* data, const KitchenLayout& layout, double burger_thickness_m);

/// Lays the burger of `data` flat with its bottom centre at `p_W` (m, world), at rest.
void PlaceBurgerFlat(const mjModel* model, mjData* data, const KitchenLayout& layout, const Eigen::Vector3d& p_W,
                     double burger_thickness_m);

/// Tracks `trajectory` in `data` from its current state and runs the judges
/// at the ends of the segments named scoop, pickup and flip (those present),
/// then holds the end state until the flip is judged. Fills everything but
/// status/planning/burger_true_W.
using SegmentEndHook = std::function<void(const std::string& segment, const mjModel*, mjData*)>;
TrialResult TrackAndJudge(const mjModel* model, mjData* data, const KitchenLayout& layout,
                          const JointTrajectory& trajectory, const TrackerOptions& tracker,
                          const JudgeOptions& judge, const SegmentEndHook& on_segment_end = {});

/// The whole trial on the world at `model_path`: frictions, burger placed,
/// PlanPickupAndFlip from the home keyframe and the true burger location,
/// tracked and judged. Bad input and failed plans are results, never crashes.
TrialResult RunTrial(const std::string& model_path, const TrialOptions& options);

}  // namespace spatula::sim
