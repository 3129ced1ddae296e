#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "planner/plan_library.h"
#include "planner/world.h"
#include "sim/judges.h"
#include "sim/perturbation.h"
#include "sim/track_and_judge.h"
#include "sim/tracker.h"
#include "trials/belief.h"
#include "trials/landing_aim.h"
#include "vision/sensor_noise.h"

namespace spatula::trials {

/// A grill service (Section I's job): several patties put down over a shift,
/// each cooked cook_side1_s on its first side and cook_side2_s on its second,
/// one robot flipping them and carrying the finished ones to the tray, in
/// one continuous simulation.

/// One patty of a shift: when and where the line cook puts it down.
struct ServiceBurger {
  /// Shift time it is put down, s (the ticket: the robot is told it).
  double at_s = 0;
  /// Where the cook means to put it, bottom centre, m, world; z is the grill
  /// height the robot is told.
  Eigen::Vector3d location_W = Eigen::Vector3d::Zero();
  /// Where it truly lands against location_W, m, world x-y (a draw; the
  /// robot only sees it through the camera).
  Eigen::Vector2d placement_offset_W = Eigen::Vector2d::Zero();
  /// The true patty (NaN: the model's), a draw per burger.
  double mass_kg = std::numeric_limits<double>::quiet_NaN();
  double diameter_m = std::numeric_limits<double>::quiet_NaN();
};

/// Everything a shift is run with. The world fields are the truth; the
/// robot (scheduler, planner, landing aim, controller, camera's detector)
/// sees only the belief, the tickets and its camera.
struct ServiceOptions {
  std::vector<ServiceBurger> burgers;
  double cook_side1_s = 90;  ///< first side, s
  double cook_side2_s = 60;  ///< second side, s
  /// The centre of the tray's top face, m, world: finished patties go on
  /// spots around it.
  Eigen::Vector3d tray_W = Eigen::Vector3d(0.50, 0.57, 0.06);
  /// The shift's true world (grill height offset from the model's grill,
  /// frictions, the arm as built, the camera's true pose, every patty's
  /// thickness); its burger mass and diameter are unused (each
  /// ServiceBurger carries its own).
  sim::WorldPerturbation world;
  Belief belief;
  planner::PlannerOptions planner;
  /// The planner's kind (trials/planner_factory.h), made with `planner`
  /// and `plan_library`.
  std::string planner_kind = "collocation";
  /// Solved plans the pickup-and-flips planned from home warm-start from
  /// (planner/plan_library.h); none: every plan cold.
  std::shared_ptr<const planner::PlanLibrary> plan_library;
  sim::TrackerOptions tracker;  ///< the controller and its sensing (the real servo's)
  sim::JudgeOptions judge;
  sim::TransferCriteria transfer;  ///< the transfer's judge (sim/judges.h)
  /// After a transfer's motion the patty is judged this long later, s (more
  /// while it still moves, up to as much again).
  double transfer_settle_s = 0.5;
  LandingAimOptions landing_aim;
  vision::SensorNoise camera_noise;  ///< the overhead camera's sensor
  uint64_t seed = 1;                 ///< the camera's noise draws
  /// The planning time a task costs on the shift's clock, s: its plan is
  /// ready this long after the robot decides, whatever the solves took, so
  /// that a shift is a function of its options alone (deterministic).
  /// Tasks whose solves took longer are counted (plans_over_charge). 0:
  /// charge the measured wall time instead. Measured on 2 cores: a flip
  /// with its landing aim 1.5-3.3 s, a transfer 1.0-2.1 s.
  double planning_charge_s = 3.5;
  /// The shift ends this long after the last patty's due transfer at the
  /// latest, s (a patty never transferred is then a miss).
  double overrun_s = 60;
  /// How far the scoop's approach turns off world +x by preference to clear
  /// a neighbouring patty, rad (ChooseApproach). Where no approach within it
  /// clears, those turned further, up to the planner's range
  /// (kApproachYawRad), are tried (ApproachGeometry::reach_yaw_rad).
  double max_approach_yaw_rad = 0.35;
  /// True: a task whose best planned blade would enter another patty
  /// (trials/swept_blade.h) is not run but waits until the grill changes.
  /// False: it runs anyway, as a robot without the check would (for tests
  /// of how a collision is judged).
  bool refuse_blocked_approach = true;
  /// Which order and starts the robot gives its pending tasks: the best
  /// (trials/exact_schedule.h: the smallest largest cook-time error, then
  /// the smallest sum, over every order of up to 12 tasks), or earliest
  /// deadline first (ScheduleTasks, trials/service_scheduler.h).
  enum class Scheduler { kExact, kEarliestDeadline };
  Scheduler scheduler = Scheduler::kExact;
  /// Called as each task ends (task label such as "flip b2", and the world
  /// at that moment), e.g. to save a frame.
  std::function<void(const std::string& task, const mjModel*, mjData*)> on_task_end;
  bool IsValid(std::string* error) const;
};

/// What the robot does for one patty.
enum class ServiceTaskKind { kFlip, kTransfer };
const char* ServiceTaskKindName(ServiceTaskKind k);  ///< "flip", "transfer"

/// One task of the shift, as scheduled, planned, run and judged. Times are
/// shift times, s.
struct ServiceTask {
  ServiceTaskKind kind = ServiceTaskKind::kFlip;
  int burger = -1;          ///< index into ServiceOptions::burgers
  double due_s = 0;         ///< when the patty should leave the grill (its side done)
  double decided_s = 0;     ///< when the scheduler chose it
  double planning_s = 0;    ///< wall time of every solve of the task (first plan, replans), s
  double plan_ready_s = 0;  ///< decided_s + planning_s: the motion cannot start before
  double start_s = 0;       ///< motion start
  double lift_s = 0;        ///< planned moment the patty leaves the grill (end of scoop)
  double end_s = 0;         ///< motion end (back at home)
  /// start_s + lead - due_s as the schedule set the start: when the patty
  /// was to leave the grill against its due time, s (> 0 late).
  double planned_error_s = 0;
  /// The least largest error any schedule of the tasks pending at this
  /// task's start could reach (ExactSchedule::lower_bound_s), s.
  double pending_bound_s = 0;
  int iterations = 0;       ///< Ipopt iterations, all segments
  int warm_segments = 0;    ///< segments solved warm: from the plan library, or a flip replan from the flip before it
  bool planned = false;     ///< every segment solved
  bool success = false;     ///< planned, run, and judged a success
  std::string message;      ///< why it failed, or the verdict's summary
  std::vector<std::string> collisions;  ///< one line each: what touched what, when
  /// How the blade came in to clear the others (ChooseApproach): its
  /// sideways offset under the patty across the approach, m, the approach's
  /// turn off world +x, rad, and the clearance it leaves, m (infinite: no
  /// other patty on the grill).
  double approach_offset_m = 0;
  double approach_yaw_rad = 0;
  double approach_clearance_m = std::numeric_limits<double>::infinity();
  /// The planned blade's clearance from the other patties' rims where it is
  /// low (trials/swept_blade.h), m (infinite: none near), and how many
  /// approaches were planned to find it.
  double swept_clearance_m = std::numeric_limits<double>::infinity();
  int approaches_tried = 0;
  /// A flip's intended landing relative to where the patty lay, m, world
  /// x-y: 2 cm away from the other patties within 20 cm (each weighted by
  /// one over its distance), else zero.
  /// The flip judge's target is where the patty lay moved by this.
  Eigen::Vector2d land_offset_W = Eigen::Vector2d::Zero();
  /// The plan's segments: name and duration, s (for the timeline).
  std::vector<std::pair<std::string, double>> segments;
};

/// One patty's shift. Cooking is what the grill does: a side cooks while the
/// patty touches the grill with that side down (gaps under 0.2 s merged).
struct ServiceBurgerResult {
  double at_s = 0;
  Eigen::Vector3d true_location_W = Eigen::Vector3d::Zero();  ///< where it was put down, m, world
  /// Time on the grill on each side, s (NaN: never); from the first touch
  /// down to the lift-off of the task that ends the side.
  double side1_s = std::numeric_limits<double>::quiet_NaN();
  double side2_s = std::numeric_limits<double>::quiet_NaN();
  /// side - cook time, s (NaN with the side).
  double side1_error_s = std::numeric_limits<double>::quiet_NaN();
  double side2_error_s = std::numeric_limits<double>::quiet_NaN();
  /// The cook phases as intervals [start, end] of shift time, s, for the
  /// timeline: side 1, side 2 (NaN ends: not reached).
  double side1_start_s = std::numeric_limits<double>::quiet_NaN(), side1_end_s = std::numeric_limits<double>::quiet_NaN();
  double side2_start_s = std::numeric_limits<double>::quiet_NaN(), side2_end_s = std::numeric_limits<double>::quiet_NaN();
  /// The flip trial's verdict (trials/service_verdicts.h): scoop, pickup
  /// and the strict flip (sim/judges.h) passed, no collision in any.
  bool flipped = false;
  /// On the tray, right side up, at rest, on its spot; no collision.
  bool transferred = false;
  std::string flip_message, transfer_message;
  int collisions = 0;        ///< collisions during its own tasks and others' (it was hit)
};

/// One shift.
struct ServiceShiftResult {
  bool ok = false;          ///< the shift ran (not: every patty succeeded)
  std::string message;      ///< why it could not run, or a summary
  double shift_s = 0;       ///< simulated length, s
  double busy_s = 0;        ///< the arm in motion, s
  double idle_s = 0;        ///< shift_s - busy_s
  double planning_s = 0;    ///< wall time of all planning, s
  double longest_plan_wait_s = 0;  ///< the longest a due task waited for its plan, s
  double longest_planning_s = 0;   ///< the longest a task's solves took (wall), s
  int plans_over_charge = 0;       ///< tasks whose solves took longer than ServiceOptions::planning_charge_s
  double wall_s = 0;        ///< wall time of the whole shift, s
  std::vector<ServiceBurgerResult> burgers;
  std::vector<ServiceTask> tasks;
  /// When two patties were due at once (their tasks overlap): which, when,
  /// and what the scheduler did.
  std::vector<std::string> conflicts;
  int collisions = 0;
  /// The schedule against what the rush allows. schedule_error_s: the
  /// largest |planned_error_s| of the shift's tasks that ran, s.
  /// rush_bound_s: the least largest first-side error any one-arm schedule
  /// of the shift's flips could reach, given when the patties went down and
  /// the lead and duration the flips were planned with (the shortest for a
  /// patty never flipped), ScheduleExact's optimum; the transfers only add
  /// to it, so no schedule of the whole shift beats it, s.
  /// rush_packing_bound_s: PackingBound of the same flips, a weaker bound
  /// from the densest burst alone, s. NaN: no flip was planned.
  double schedule_error_s = 0;
  double rush_bound_s = std::numeric_limits<double>::quiet_NaN();
  double rush_packing_bound_s = std::numeric_limits<double>::quiet_NaN();
};

/// Runs one shift on the kitchen model at `model_path` (one patty body per
/// ServiceBurger is added to it). Bad input is a result, never a crash.
ServiceShiftResult RunServiceShift(const std::string& model_path, const ServiceOptions& options);

}  // namespace spatula::trials
