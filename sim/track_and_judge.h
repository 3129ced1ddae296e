#pragma once

#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "sim/contacts.h"
#include "sim/judges.h"
#include "sim/kitchen.h"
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
  /// to flip_settle_s more. Then it is judged, and judged again
  /// flip.still_there_after_s later (the plan's last state is held if it
  /// has ended by then).
  double settled_speed_m_s = 0.01;
  /// "Touches" means "touched in the last contact_window_s", s: a burger
  /// resting on the blade or the grill loses and regains its contacts from
  /// step to step (it sits at the contact's zero distance).
  double contact_window_s = 0.1;
  ScoopCriteria scoop;
  PickupCriteria pickup;
  FlipCriteria flip;
  /// Diagnostic: at the end of pickup, lay the burger centred on the blade
  /// (its z along the blade normal, moving with the blade) so that the flip
  /// is judged on its own even when scoop or pickup failed. Writes only the
  /// burger's qpos/qvel; the arm stays driven by its motors.
  bool seat_burger_before_flip = false;
  bool IsValid(std::string* error) const;
};

/// What the burger did after the flip started (times from the flip's start, s).
struct FlipEvents {
  double last_blade_contact_s = -1;  ///< last step with burger-blade contact; -1 never
  double landing_s = -1;  ///< first contact with the grill or the world after that; -1 none (or never on the blade)
  Eigen::Vector3d p_WB_landing = Eigen::Vector3d::Zero();  ///< burger centre then, m, world
  double top_face_z_landing = 0;  ///< world z of the burger's z axis then
  double max_height_m = 0;  ///< highest burger centre z during the flip and settling, m, world
};

/// The verdicts of a tracked run; a judge that did not run (its segment is
/// absent) has judged_* false. A bad contact fails the verdict of the stage
/// it happens in: the scoop's from the start to the end of the scoop (go_to
/// included), the pickup's to the end of the pickup, the flip's from then to
/// the end of the run (turn_back and the hold after it included).
struct JudgedRun {
  bool judged_scoop = false, judged_pickup = false, judged_flip = false;
  ScoopVerdict scoop;
  PickupVerdict pickup;
  FlipVerdict flip;
  FlipEvents flip_events;
  TrackingResult tracking;
  std::vector<TrajectorySegment> segments;
  std::vector<BadContact> bad_contacts;  ///< every one, per geom pair and segment
  bool burger_seated = false;  ///< JudgeOptions::seat_burger_before_flip was applied
};

/// The judges' sizes of the kitchen `layout` and the burger `burger`.
JudgeGeometry JudgeGeometryOf(const KitchenLayout& layout, const BurgerSpec& burger);

/// Lays the burger of `data` centred on the blade, its bottom face on the
/// blade's top face, with the blade's velocity at that point; then mj_forward.
void SeatBurgerOnBlade(const mjModel* model, mjData* data, const KitchenLayout& layout, double burger_thickness_m);

/// Lays the burger of `data` flat with its bottom centre at `p_W` (m, world), at rest.
void PlaceBurgerFlat(const mjModel* model, mjData* data, const KitchenLayout& layout, const Eigen::Vector3d& p_W,
                     double burger_thickness_m);

/// The top face of the model's tray geom (kTrayGeomName, a box lying
/// axis-aligned, as placed: geom_pos and geom_size), m, world. False with a
/// message when the model has none or it is not such a box.
bool TrayTopFromModel(const mjModel* model, TrayTop* tray, std::string* error);

/// What TrackAndJudgeTransfer saw and decided.
struct JudgedTransfer {
  TransferVerdict verdict;  ///< a bad contact during the run fails it
  BurgerOnTray at_end;      ///< the patty when judged
  TrackingResult tracking;
  std::vector<BadContact> bad_contacts;  ///< per geom pair and segment ("hold" after the end)
};

/// Tracks a transfer's `trajectory` in `data` from its current state and
/// `settle_s` beyond its end (up to as much again while the patty is faster
/// than criteria.max_speed_m_s), booking every step's patty contacts over
/// `contact_window_s` and its bad contacts; then judges the patty
/// (JudgeTransfer) against its top face normal before, `z_before_W`, the
/// tray and the spot. `on_step`, if set, runs first after every step with
/// the trajectory time and returns whether it changed the state (mj_forward
/// follows), e.g. to put another patty down or to measure clearances.
JudgedTransfer TrackAndJudgeTransfer(const mjModel* model, mjData* data, const KitchenLayout& layout,
                                     const JointTrajectory& trajectory, const TrackerOptions& tracker,
                                     const Eigen::Vector3d& z_before_W, const TrayTop& tray,
                                     const Eigen::Vector2d& spot_xy_W, const JudgeGeometry& geometry,
                                     const TransferCriteria& criteria, double settle_s, double contact_window_s,
                                     const std::function<bool(mjData*, double)>& on_step = {});

/// Called as each segment of the trajectory ends, e.g. to save a frame.
using SegmentEndHook = std::function<void(const std::string& segment, const mjModel*, mjData*)>;

/// Called after every simulator step with the state, which it may change
/// (e.g. put another patty down); it returns whether it did, and the run
/// then calls mj_forward.
using StepHook = std::function<bool(mjData*)>;

/// Called after every simulator step with the state, read only, the
/// trajectory time `t_s` (s, from the trajectory's start) and the segment
/// then running ("hold" after the end): to watch the run (e.g. to film
/// it), never to change it.
using StepObserver = std::function<void(const mjModel*, const mjData*, double t_s, const std::string& segment)>;

/// Tracks `trajectory` in `data` from its current state and runs the judges
/// at the ends of the segments named scoop, pickup and flip (those present;
/// the flip after settling, and again flip.still_there_after_s later),
/// holding the end state if the trajectory ends before, and tracks the rest.
/// Every step's bad contacts are booked and fail their stage's verdict.
/// `observe`, if set, sees every step after `on_step`.
JudgedRun TrackAndJudge(const mjModel* model, mjData* data, const KitchenLayout& layout,
                        const JointTrajectory& trajectory, const TrackerOptions& tracker,
                        const JudgeOptions& judge, const SegmentEndHook& on_segment_end = {},
                        const StepHook& on_step = {}, const StepObserver& observe = {});

}  // namespace spatula::sim
