#pragma once

#include <functional>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "planner/plan_library.h"
#include "planner/world.h"
#include "sim/kitchen.h"
#include "sim/perturbation.h"
#include "sim/track_and_judge.h"
#include "sim/tracker.h"
#include "trials/belief.h"
#include "trials/believed_world.h"
#include "trials/landing_aim.h"
#include "trials/trial_planner.h"

namespace spatula::trials {

/// Where the robot is told the burger is (bottom centre, m, world): called
/// once with the arm at home and the burger placed, e.g. to render the
/// overhead camera and detect it. `truth` and `truth_data` are the simulated
/// world (what a camera images); `believed` and `believed_layout` are the
/// world as the robot believes it to be (the calibrated camera, the
/// believed grill height and burger), the only facts a detector may use.
using BurgerLocator = std::function<bool(const mjModel* truth, mjData* truth_data, const mjModel* believed,
                                         const sim::KitchenLayout& believed_layout, Eigen::Vector3d* p_b_W,
                                         std::string* message)>;

/// A flip trial (Section V): the burger flat on the grill, located, a
/// pickup-and-flip planned for where it was located, aimed, tracked, judged.
struct FlipTrialOptions {
  /// Burger bottom centre, m, world (z = grill height).
  Eigen::Vector3d burger_p_W = Eigen::Vector3d(0.75, 0.0, 0.072);
  /// The trial's world: the truth the simulator runs (frictions, burger,
  /// grill height, the arm and camera as built). Nothing of it reaches the
  /// planner, the landing aim, the controller or the detector.
  sim::WorldPerturbation perturbation;
  /// What the robot believes (trials/belief.h): the planner's cone, its
  /// burger and grill, the landing aim's forward model and the detector use
  /// only this. Its grill height NaN: burger_p_W.z() (Table I's row).
  Belief belief;
  planner::PlannerOptions planner;  ///< its mu is overwritten by the believed blade friction
  /// The planner's kind (trials/planner_factory.h), made with `planner`
  /// and `plan_library`.
  std::string planner_kind = "collocation";
  /// Solved plans the pickup-and-flip warm-starts from (planner/plan_library.h);
  /// null: cold, from inverse kinematics.
  std::shared_ptr<const planner::PlanLibrary> plan_library;
  /// Empty: the planner gets the truth.
  BurgerLocator locate_burger;
  /// The controller; its sensing (encoder noise, delay) is the real
  /// servo's, while the landing aim's forward model senses ideally.
  sim::TrackerOptions tracker;
  sim::JudgeOptions judge;
  /// Called as each planned segment ends, e.g. to save a frame.
  sim::SegmentEndHook on_segment_end;
  /// Sees every simulator step of the tracked plan, read only, e.g. to film it.
  sim::StepObserver on_step_observed;
  /// After planning, aim the flip's landing with a forward model of the
  /// nominal world (trials/landing_aim.h).
  LandingAimOptions landing_aim;
  bool IsValid(std::string* error) const;
};

/// One planned segment as reported.
struct PlanningReport {
  std::string name;
  std::string status;
  bool success = false;
  int iterations = 0;
  double solve_time_s = 0;
  double duration_s = 0;  ///< T of the segment, s
  bool warm_started = false;  ///< from the plan library
  std::string transcription;  ///< the NLP it was solved in ("paper", "condensed"); empty if not planner's
  std::string linear_solver;  ///< of its KKT systems ("dense", "mumps"); empty if not planner's
};
/// The report of one planned segment.
PlanningReport ReportOf(const PlannedMotionSegment& s);

/// What a flip trial did: the judged run (sim/track_and_judge.h) and how it
/// was located and planned.
struct FlipTrialResult : sim::JudgedRun {
  enum class Status { kOk, kBadInput, kPlanFailed };
  Status status = Status::kOk;
  std::string message;
  std::string planner;  ///< the planner kind the trial planned with (PlannerChoice::kind)
  Eigen::Vector3d burger_true_W = Eigen::Vector3d::Zero();  ///< m, world (bottom centre)
  /// What the planner was given (the detection with locate_burger, else the
  /// truth), m, world; unset when locating failed.
  std::optional<Eigen::Vector3d> burger_planned_W;
  bool located_by_camera = false;  ///< locate_burger ran
  std::string locate_message;      ///< locate_burger's message, if it ran
  /// The belief the trial planned with, every value resolved (none NaN once
  /// the model loaded).
  Belief belief;
  /// The planned motion's segments (after the landing aim).
  std::vector<PlanningReport> planning;
  /// Wall time of the first plan, s; replans are in landing_aim.solve_time_s.
  double plan_solve_time_s = 0;
  LandingAimReport landing_aim;  ///< what the forward model predicted and replanned
  /// Every solve the trial made (first plan and replans), s.
  double total_solve_time_s() const { return plan_solve_time_s + landing_aim.solve_time_s; }
};

/// The whole trial on the world at `model_path`: frictions, burger placed,
/// located, planned by the options' planner kind from the home keyframe,
/// aimed, tracked and judged. Bad input and failed plans are results, never
/// crashes.
FlipTrialResult RunFlipTrial(const std::string& model_path, const FlipTrialOptions& options);

}  // namespace spatula::trials
