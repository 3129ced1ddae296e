#include "trials/service.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "common/quantities.h"
#include "sim/model_loader.h"
#include "sim/renderer.h"
#include "sim/service_kitchen.h"
#include "trials/believed_world.h"
#include "trials/camera_locator.h"
#include "trials/exact_schedule.h"
#include "trials/planner_factory.h"
#include "trials/service_scheduler.h"
#include "trials/service_task_plan.h"
#include "trials/service_tickets.h"
#include "trials/service_verdicts.h"
#include "trials/shift_world.h"
#include "trials/transfer_trial.h"
#include "trials/tray_spots.h"
#include "vision/burger_detector.h"

namespace spatula::trials {

const char* ServiceTaskKindName(ServiceTaskKind k) { return k == ServiceTaskKind::kFlip ? "flip" : "transfer"; }

bool ServiceOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  std::string sub;
  if (burgers.empty() || burgers.size() > static_cast<size_t>(sim::kMaxServiceBurgers)) {
    msg << "a shift needs 1 to " << sim::kMaxServiceBurgers << " burgers, got " << burgers.size();
  } else if (!CheckInRange(kCookTimeS, cook_side1_s, &sub)) {
    msg << "cook_side1_s: " << sub;
  } else if (!CheckInRange(kCookTimeS, cook_side2_s, &sub)) {
    msg << "cook_side2_s: " << sub;
  } else if (!tray_W.allFinite()) {
    msg << "tray must be finite";
  } else if (!CheckInRange(kPlanningChargeS, planning_charge_s, &sub) || !CheckInRange(kOverrunS, overrun_s, &sub) ||
             !CheckInRange(kMaxApproachYawRad, max_approach_yaw_rad, &sub)) {
    msg << sub;
  } else if (!world.IsValid(&sub)) {
    msg << "world: " << sub;
  } else if (!belief.IsValid(&sub) || !planner.IsValid(&sub) || !tracker.IsValid(&sub) || !judge.IsValid(&sub) ||
             !landing_aim.IsValid(&sub) || !camera_noise.IsValid(&sub)) {
    msg << sub;
  }
  for (size_t k = 0; k < burgers.size() && msg.str().empty(); ++k) {
    const ServiceBurger& b = burgers[k];
    sim::WorldPerturbation patty;
    patty.burger_mass_kg = b.mass_kg;
    patty.burger_diameter_m = b.diameter_m;
    if (!CheckInRange(kPutDownTimeS, b.at_s, &sub)) {
      msg << "burger " << k + 1 << ": " << sub;
    } else if (!b.location_W.allFinite() || !b.placement_offset_W.allFinite()) {
      msg << "burger " << k + 1 << ": location and placement offset must be finite";
    } else if (!patty.IsValid(&sub)) {
      msg << "burger " << k + 1 << ": " << sub;
    }
  }
  if (error) *error = msg.str();
  return msg.str().empty();
}

namespace {

using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The arm's pause between tasks, s: it settles and the camera looks.
constexpr double kGapS = 0.5;
// A task is decided (the camera looks, the planner starts) this long before
// its scheduled start, s: planning a pickup-and-flip with its landing aim
// takes 1-3 s of wall time on one core, a transfer about as long.
constexpr double kDecideAheadS = 4.0;
// Shift times within this of a moment are at it, s.
constexpr double kTimeEpsS = 1e-9;

std::string Label(ServiceTaskKind kind, int burger) {
  return fmt::format("{} b{}", ServiceTaskKindName(kind), burger + 1);
}

// The robot over a shift: its tickets and camera, the scheduler, the
// planning of each task (ahead where it can), and each task run in the
// shift world and judged.
class ServiceShift {
 public:
  ServiceShift(const std::string& model_path, const ServiceOptions& options) : path_(model_path), o_(options) {}

  ServiceShiftResult Run() {
    const auto wall0 = Clock::now();
    std::string error;
    if (!o_.IsValid(&error) || !Setup(&error)) {
      out_.ok = false;
      out_.message = error;
      return out_;
    }
    Loop();
    Finish();
    out_.wall_s = SecondsSince(wall0);
    return out_;
  }

 private:
  bool Setup(std::string* error);
  bool SetupRobot(const mjModel* nominal, std::string* error);
  double now() const { return world_->now(); }
  double ShiftEnd() const;
  std::vector<ScheduledTask> Schedule(const std::vector<PendingTask>& pending, double* bound_s = nullptr) const;
  void RushBound();
  void Look();
  void Loop();
  void NoteConflict(const std::vector<ScheduledTask>& plan);
  ServiceTaskPlan PlanTask(ServiceTaskKind kind, int burger, const JointVec<double>& q_start, int spot);
  ServiceTaskPlan TakePlan(const ScheduledTask& scheduled);
  void RecordPlan(const ServiceTaskPlan& plan, ServiceTask* task);
  void FailTask(const ScheduledTask& scheduled, const std::string& why, ServiceTask* task);
  double StartAndPlanAhead(const ScheduledTask& scheduled, const ServiceTaskPlan& plan, double lead_s,
                           double duration_s, const ServiceTask& task);
  void RunTask(const ScheduledTask& scheduled);
  void RunMotion(const ScheduledTask& scheduled, const PlannedMotion& motion, ServiceTask* task);
  void TakeCollisions(ServiceTask* task);
  void BookBadContacts(const std::vector<sim::BadContact>& contacts, ServiceTask* task);
  void RunFlip(const PlannedMotion& motion, const sim::JointTrajectory& trajectory, ServiceTask* task);
  void RunTransfer(const sim::JointTrajectory& trajectory, ServiceTask* task);
  void AfterFlip(const PlannedMotion& motion, ServiceTask* task);
  void Finish();

  const std::string path_;
  const ServiceOptions& o_;
  ServiceShiftResult out_;
  // The robot: what it believes, its planner, and what its tasks share.
  std::optional<BelievedWorld> believed_;
  std::unique_ptr<TrialPlanner> planner_;
  ServicePlanning planning_;
  JointVec<double> q_home_ = JointVec<double>::Zero(), u_home_ = JointVec<double>::Zero();
  // The truth, and the camera that images it.
  std::unique_ptr<ShiftWorld> world_;
  std::unique_ptr<sim::Renderer> renderer_;
  std::unique_ptr<ServiceTickets> tickets_;
  std::string last_look_message_;
  std::string last_task_ = "nothing";
  uint64_t looks_ = 0;
  std::set<std::string> conflicted_;
  TraySpots spots_;
  int spot_ = 0;  // the running transfer's tray spot, and its bottom centre there, m, world
  Eigen::Vector3d tray_spot_W_ = Eigen::Vector3d::Zero();
  std::unique_ptr<ServiceTaskPlan> preplan_;  // the next task, planned while the arm is busy
  double arm_free_s_ = 0;  // the last motion's end and the pause after it
  double pending_bound_s_ = 0;  // the running task's, from StartAndPlanAhead
  size_t task_collisions_taken_ = 0;  // of the running task's, copied into its record
  int bad_contacts_ = 0;
};

bool ServiceShift::Setup(std::string* error) {
  // The kitchen read once: the robot's world is its nominal patty changed
  // by the belief, the truth its copy with a patty per burger.
  std::ifstream in(path_, std::ios::binary);
  if (!in) {
    *error = path_ + ": cannot read the kitchen model";
    return false;
  }
  std::stringstream text;
  text << in.rdbuf();
  // Its textures lie beside it.
  const std::string assets = std::filesystem::path(path_).parent_path().string();
  const sim::ModelPtr nominal = sim::LoadModelFromString(text.str(), error, assets.empty() ? "." : assets);
  if (!nominal || !SetupRobot(nominal.get(), error)) return false;
  world_ = ShiftWorld::Make(text.str(), path_, o_, q_home_, u_home_, error);
  if (!world_) return false;
  tickets_ = std::make_unique<ServiceTickets>(o_, believed_->belief.grill_height_m);
  sim::RendererResult made = sim::Renderer::Create(world_->model());
  if (!made.renderer) {
    *error = "the overhead camera: " + made.message;
    return false;
  }
  renderer_ = std::move(made.renderer);
  out_.burgers.resize(o_.burgers.size());
  return true;
}

// The world as the robot believes it (the planner, the landing aim's
// forward model, the camera's calibration), its planner, and the
// feed-forward that holds the arm at home.
bool ServiceShift::SetupRobot(const mjModel* nominal, std::string* error) {
  believed_ = MakeBelievedWorld(nominal, path_, o_.belief, o_.burgers[0].location_W.z(), o_.tracker, error);
  if (!believed_) return false;
  if (!SideWallInto(believed_->model.get(), &planning_.transfer_template, error)) {
    *error = path_ + ": " + *error;
    return false;
  }
  for (size_t k = 0; k < o_.burgers.size(); ++k) {
    if (!planner::ValidateBurgerLocation(believed_->planner_world, o_.burgers[k].location_W, error)) {
      *error = fmt::format("burger {}: {}", k + 1, *error);
      return false;
    }
  }
  PlannerChoice choice{o_.planner_kind, o_.planner, o_.plan_library};
  choice.options.mu = believed_->belief.blade_friction;
  // Among other patties the blade comes down along its approach line, so
  // that the footprint the approach is chosen by holds (ApproachGeometry).
  choice.options.approach_line_band_m =
      std::min(choice.options.approach_line_band_m, ApproachGeometry{}.descent_band_m);
  if (!choice.options.IsValid(error)) return false;
  planner_ = MakeTrialPlanner(choice, *believed_, error);
  if (!planner_) return false;
  planning_.planner = planner_.get();
  planning_.world = &*believed_;
  planning_.planner_options = choice.options;
  planning_.landing_aim = o_.landing_aim;
  planning_.max_approach_yaw_rad = o_.max_approach_yaw_rad;
  planning_.tray_W = o_.tray_W;
  q_home_ = believed_->planner_world.q_home;
  const mjModel* m = believed_->model.get();
  sim::DataPtr d = sim::MakeData(m);
  mj_resetDataKeyframe(m, d.get(), believed_->layout.home_key_id);
  mj_forward(m, d.get());
  for (int j = 0; j < sim::kNumArmJoints; ++j) u_home_[j] = d->qfrc_bias[believed_->layout.dof_adr[j]];
  return true;
}

// The pending tasks' order and starts from now: the best schedule while
// the exact program takes them, else earliest deadline first; `bound_s`,
// the least largest error any schedule reaches (0 unless exact).
std::vector<ScheduledTask> ServiceShift::Schedule(const std::vector<PendingTask>& pending, double* bound_s) const {
  if (bound_s) *bound_s = 0;
  if (o_.scheduler == ServiceOptions::Scheduler::kExact) {
    ExactSchedule best = ScheduleExact(pending, now(), kGapS);
    if (best.ok) {
      if (bound_s) *bound_s = best.lower_bound_s;
      return std::move(best.tasks);
    }
  }
  return ScheduleTasks(pending, now(), kGapS);
}

// What the rush alone allows: the flips of the shift scheduled at best from
// the start, with the leads and durations their plans took.
void ServiceShift::RushBound() {
  std::vector<PendingTask> flips(o_.burgers.size());
  std::vector<bool> planned(o_.burgers.size(), false);
  double shortest_s = std::numeric_limits<double>::infinity(), shortest_lead_s = shortest_s;
  for (const ServiceTask& t : out_.tasks) {
    if (t.kind != ServiceTaskKind::kFlip || t.end_s <= t.start_s || planned[t.burger]) continue;
    PendingTask& f = flips[t.burger];
    f.lead_s = t.lift_s - t.start_s;
    f.duration_s = t.end_s - t.start_s;
    planned[t.burger] = true;
    shortest_s = std::min(shortest_s, f.duration_s);
    shortest_lead_s = std::min(shortest_lead_s, f.lead_s);
  }
  if (!std::isfinite(shortest_s)) return;
  for (size_t k = 0; k < flips.size(); ++k) {
    flips[k].kind = ServiceTaskKind::kFlip;
    flips[k].burger = static_cast<int>(k);
    flips[k].due_s = o_.burgers[k].at_s + o_.cook_side1_s;
    if (!planned[k]) flips[k].lead_s = shortest_lead_s, flips[k].duration_s = shortest_s;
  }
  const ExactSchedule best = ScheduleExact(flips, 0, kGapS);
  if (best.ok) out_.rush_bound_s = best.lower_bound_s;
  out_.rush_packing_bound_s = PackingBound(flips, kGapS);
}

double ServiceShift::ShiftEnd() const {
  double last = 0;
  for (const ServiceBurger& b : o_.burgers) last = std::max(last, b.at_s + o_.cook_side1_s + o_.cook_side2_s);
  return last + o_.overrun_s;
}

// The overhead camera: every patty on the grill, matched to the tickets
// by where it was last seen (a new one: where its ticket says).
void ServiceShift::Look() {
  vision::SensorNoise noise = o_.camera_noise;
  noise.seed = o_.seed * 1000003 + ++looks_;
  const BelievedWorld& b = *believed_;
  const OverheadLook look = LookFromAbove(renderer_.get(), world_->model(), world_->data(), b.model.get(), b.layout,
                                          b.belief.burger_thickness_m, noise);
  last_look_message_ = look.message;
  if (!look.ok) return;  // the robot goes by what it saw last
  // Patties over the grill only (the tray's are not the robot's business).
  const planner::PlannerWorld& w = b.planner_world;
  std::vector<Eigen::Vector2d> seen_xy;
  std::vector<bool> seen_seared;
  for (const vision::BurgerDetection& d : look.found.burgers) {
    if (d.p_W.x() >= w.grill_x_range_m[0] - 0.05 && d.p_W.x() <= w.grill_x_range_m[1] + 0.05 &&
        d.p_W.y() >= w.grill_y_range_m[0] - 0.05 && d.p_W.y() <= w.grill_y_range_m[1] + 0.05) {
      seen_xy.push_back(d.p_W.head<2>());
      seen_seared.push_back(d.colour == "seared");
    }
  }
  tickets_->Locate(seen_xy, seen_seared);
}

// The shift: put down, read the tickets, schedule, and run the first task
// once its decision is due; idle otherwise.
void ServiceShift::Loop() {
  const double end = ShiftEnd();
  mj_forward(world_->model(), world_->data());
  while (now() < end) {
    world_->PutDownDue();
    tickets_->Read(now());
    const std::vector<ScheduledTask> plan = Schedule(tickets_->Pending());
    const double next_put_down = tickets_->NextPutDown();
    if (plan.empty()) {
      if (!std::isfinite(next_put_down)) break;  // every patty done or lost
      world_->IdleUntil(std::min(next_put_down, end));
      continue;
    }
    const ScheduledTask& first = plan.front();
    const double decide_s = first.start_s - kDecideAheadS;
    if (decide_s > now() + 1e-6) {
      // Wake for the decision, or for a new patty (it may change the plan).
      world_->IdleUntil(std::min({decide_s, next_put_down, end}));
      continue;
    }
    NoteConflict(plan);
    RunTask(first);
  }
  // Whatever is still pending when the shift ends was missed.
  for (int k = 0; k < tickets_->size(); ++k) {
    ServiceBurgerResult& r = out_.burgers[k];
    const Ticket& t = (*tickets_)[k];
    if (t.state == Ticket::kSide1 && r.flip_message.empty()) r.flip_message = "not flipped by the end of the shift";
    if (t.waiting() && r.transfer_message.empty()) r.transfer_message = "not transferred by the end of the shift";
  }
}

// A task moved off its due time: record by what, and what the scheduler
// did. Two tasks conflict when their due times are closer than the arm
// needs for the first.
void ServiceShift::NoteConflict(const std::vector<ScheduledTask>& plan) {
  const ScheduledTask& first = plan.front();
  if (std::abs(first.error_s()) < 0.25) return;
  const std::string key = Label(first.kind, first.burger);
  if (!conflicted_.insert(key).second) return;
  std::string others;
  for (size_t i = 1; i < plan.size(); ++i) {
    if (std::abs(plan[i].due_s - first.due_s) < first.duration_s + kGapS + 1e-9) {
      others += fmt::format("{}{} (due {:.1f} s)", others.empty() ? "" : ", ", Label(plan[i].kind, plan[i].burger),
                            plan[i].due_s);
    }
  }
  if (!others.empty()) {
    out_.conflicts.push_back(fmt::format(
        "{} (due {:.1f} s) and {} are due within the {:.1f} s the arm needs for one: {}; {} is to leave the grill "
        "{:+.1f} s from due",
        key, first.due_s, others, first.duration_s + kGapS,
        o_.scheduler == ServiceOptions::Scheduler::kExact ? "the best order and starts (smallest largest error)"
                                                          : "earliest deadline first, the error split between them",
        key, first.error_s()));
  } else if (first.error_s() > 0) {
    out_.conflicts.push_back(fmt::format("{} (due {:.1f} s) is to leave the grill {:+.1f} s late: the arm was busy with {}",
                                         key, first.due_s, first.error_s(), last_task_));
  }
}

// Plans `kind` for patty `burger` from the arm at rest at `q_start`, with
// the patties where the camera last saw them.
ServiceTaskPlan ServiceShift::PlanTask(ServiceTaskKind kind, int burger, const JointVec<double>& q_start, int spot) {
  ServiceTaskPlan plan =
      PlanServiceTask(planning_, kind, burger, (*tickets_)[burger].p_W, tickets_->OthersOf(burger), q_start, spot);
  out_.planning_s += plan.planning_s;
  return plan;
}

// The plan made ahead while the arm was busy, if it is for this task and
// the patty is still where it was planned for and the others have not
// moved the approach (a flip lands its patty a few cm from where it lay);
// else a plan made now. The robot decides as soon as the arm is free (the
// simulator may have run on while the judges watched the last patty
// settle; nothing moved).
ServiceTaskPlan ServiceShift::TakePlan(const ScheduledTask& scheduled) {
  const Ticket& ticket = (*tickets_)[scheduled.burger];
  const std::vector<Eigen::Vector2d> others = tickets_->OthersOf(scheduled.burger);
  ServiceTaskPlan plan;
  bool reuse = preplan_ && preplan_->burger == scheduled.burger && preplan_->kind == scheduled.kind &&
               (scheduled.kind == ServiceTaskKind::kFlip || spots_.FreeBy(preplan_->spot, scheduled.start_s)) &&
               (preplan_->located_W - ticket.p_W).norm() < 0.005 && preplan_->motion.success;
  if (reuse) {
    // The others where the camera sees them now: the planned blade must
    // still clear them as well as it did (or enough).
    const SweptClearance now_swept = PlannedSweep(planning_, preplan_->motion, others);
    reuse = now_swept.clearance_m >= std::min(kSweptEnoughM, preplan_->swept.clearance_m) - 1e-9;
    if (reuse) preplan_->swept = now_swept;
  }
  if (reuse) {
    plan = std::move(*preplan_);
    plan.approach.clearance_m = ApproachClearance(ticket.p_W.head<2>(), plan.approach.offset_m, others,
                                                  Geometry(planning_), plan.approach.yaw_rad);
  } else {
    const double decided = std::max(arm_free_s_, std::min(now(), scheduled.start_s - kDecideAheadS));
    plan = PlanTask(scheduled.kind, scheduled.burger, world_->ArmAngles(), spots_.FreeSpot(scheduled.start_s));
    plan.decided_s = decided;
  }
  preplan_.reset();
  return plan;
}

// The task's record of its plan, and what the plan costs on the shift's
// clock.
void ServiceShift::RecordPlan(const ServiceTaskPlan& plan, ServiceTask* task) {
  task->decided_s = plan.decided_s;
  task->planning_s = plan.planning_s;
  task->approach_offset_m = plan.approach.offset_m;
  task->approach_yaw_rad = plan.approach.yaw_rad;
  task->approach_clearance_m = plan.approach.clearance_m;
  task->swept_clearance_m = plan.swept.clearance_m;
  task->approaches_tried = plan.approaches_tried;
  task->land_offset_W = plan.land_offset_W;
  if (plan.approach.clearance_m < 0 && plan.swept.clearance_m < 0) {
    out_.conflicts.push_back(fmt::format(
        "{}: no clear approach; the blade's path comes {:.0f} mm into another patty even turned {:+.2f} rad and "
        "{:+.0f} mm sideways",
        Label(task->kind, task->burger), -1000 * plan.approach.clearance_m, plan.approach.yaw_rad,
        1000 * plan.approach.offset_m));
  }
  for (const PlannedMotionSegment& s : plan.motion.segments) {
    task->iterations += s.iterations;
    task->warm_segments += s.warm_started ? 1 : 0;
    task->segments.emplace_back(s.name, s.trajectory.T);
  }
  // The plan is ready when the planner is done with it; the shift's clock
  // runs meanwhile.
  task->plan_ready_s = task->decided_s + (o_.planning_charge_s > 0 ? o_.planning_charge_s : task->planning_s);
  out_.longest_planning_s = std::max(out_.longest_planning_s, task->planning_s);
  if (o_.planning_charge_s > 0 && task->planning_s > o_.planning_charge_s) ++out_.plans_over_charge;
  task->planned = plan.motion.success;
}

// A task that did not run: why, into the patty's verdict.
void ServiceShift::FailTask(const ScheduledTask& scheduled, const std::string& why, ServiceTask* task) {
  ServiceBurgerResult& result = out_.burgers[scheduled.burger];
  task->message = why;
  (scheduled.kind == ServiceTaskKind::kFlip ? result.flip_message : result.transfer_message) = why;
  task->start_s = task->end_s = now();
  out_.tasks.push_back(*task);
}

// When the task's motion starts: so that the patty leaves the grill on
// time, as far as the next tasks allow (its planned `lead_s` and
// `duration_s`, s). Plans the next task now if its decision would fall
// while this one runs: the planner is free, the arm will be back at home,
// the other patties are where the camera just saw them (checked again
// before use).
double ServiceShift::StartAndPlanAhead(const ScheduledTask& scheduled, const ServiceTaskPlan& plan, double lead_s,
                                       double duration_s, const ServiceTask& task) {
  std::vector<PendingTask> pending = tickets_->Pending();
  for (PendingTask& p : pending) {
    if (p.burger == scheduled.burger) p.lead_s = lead_s, p.duration_s = duration_s;
  }
  double start = now(), bound = 0;
  const std::vector<ScheduledTask> schedule = Schedule(pending, &bound);
  for (const ScheduledTask& s : schedule) {
    if (s.burger == scheduled.burger) start = s.start_s;
  }
  pending_bound_s_ = bound;
  for (const ScheduledTask& next : schedule) {
    if (next.burger == scheduled.burger) continue;
    if (next.start_s - kDecideAheadS < start + duration_s) {
      const int taken = scheduled.kind == ServiceTaskKind::kTransfer ? plan.spot : -1;
      preplan_ = std::make_unique<ServiceTaskPlan>(
          PlanTask(next.kind, next.burger, q_home_, spots_.FreeSpot(next.start_s, taken)));
      preplan_->decided_s = task.plan_ready_s;
    }
    break;
  }
  return start;
}

// One task: look, take or make its plan, wait for it, start on time, run
// and judge it.
void ServiceShift::RunTask(const ScheduledTask& scheduled) {
  ServiceTask task;
  task.kind = scheduled.kind;
  task.burger = scheduled.burger;
  task.due_s = scheduled.due_s;
  Ticket& ticket = (*tickets_)[scheduled.burger];
  const bool flip = scheduled.kind == ServiceTaskKind::kFlip;
  Look();
  if (!ticket.located) {
    ticket.state = Ticket::kLost;
    task.decided_s = task.plan_ready_s = now();
    preplan_.reset();
    FailTask(scheduled, "the camera does not find the patty (" + last_look_message_ + ")", &task);
    return;
  }
  const ServiceTaskPlan plan = TakePlan(scheduled);
  RecordPlan(plan, &task);
  world_->IdleUntil(task.plan_ready_s);
  if (!plan.motion.success) {
    const int attempts = flip ? ++ticket.flip_attempts : ++ticket.transfer_attempts;
    if (attempts >= 2) ticket.state = Ticket::kLost;
    FailTask(scheduled, "planning failed: " + plan.motion.message, &task);
    return;
  }
  if (o_.refuse_blocked_approach && plan.swept.clearance_m < 0) {
    // Never into a patty knowingly: the task waits until the grill changes
    // (another patty served or moved), with the reason.
    const std::vector<int> others = tickets_->OtherTickets(scheduled.burger);
    const int n = plan.swept.nearest;
    const int other = n >= 0 && n < static_cast<int>(others.size()) ? others[n] : -1;
    ticket.blocked = fmt::format(
        "no clear approach: of {} approaches planned the best blade comes {:.0f} mm into b{} (in {}); not run",
        plan.approaches_tried, -1000 * plan.swept.clearance_m, other + 1, plan.swept.segment);
    FailTask(scheduled, ticket.blocked, &task);
    return;
  }
  double lead = 0, duration = 0;
  LeadAndDuration(plan.motion, &lead, &duration);
  const double start = StartAndPlanAhead(scheduled, plan, lead, duration, task);
  out_.longest_plan_wait_s = std::max(out_.longest_plan_wait_s, task.plan_ready_s - scheduled.start_s);
  world_->IdleUntil(start);
  task.start_s = now();
  task.lift_s = task.start_s + lead;
  task.planned_error_s = task.lift_s - task.due_s;
  task.pending_bound_s = pending_bound_s_;
  out_.schedule_error_s = std::max(out_.schedule_error_s, std::abs(task.planned_error_s));
  spot_ = plan.spot;
  tray_spot_W_ = plan.tray_spot_W;
  RunMotion(scheduled, plan.motion, &task);
  tickets_->Unblock();  // the grill changed: a blocked task may be clear now
  // Adopt what the plans take from now on.
  tickets_->Expect(scheduled.kind, lead, duration);
  out_.tasks.push_back(task);
}

// The planned motion run in the shift world and judged.
void ServiceShift::RunMotion(const ScheduledTask& scheduled, const PlannedMotion& motion, ServiceTask* task) {
  sim::JointTrajectory trajectory;
  for (const PlannedMotionSegment& s : motion.segments) trajectory.Append(s.name, s.trajectory);
  world_->BeginTask(scheduled.burger);
  task_collisions_taken_ = 0;
  if (scheduled.kind == ServiceTaskKind::kFlip) {
    RunFlip(motion, trajectory, task);
  } else {
    RunTransfer(trajectory, task);
  }
  TakeCollisions(task);
  world_->EndTask();
  if (o_.on_task_end) o_.on_task_end(Label(scheduled.kind, scheduled.burger), world_->model(), world_->data());
  out_.busy_s += task->end_s - task->start_s;
  last_task_ = Label(scheduled.kind, scheduled.burger);
  arm_free_s_ = task->end_s + kGapS;
}

// The shift world's collisions of the running task not yet in its record.
void ServiceShift::TakeCollisions(ServiceTask* task) {
  const std::vector<ShiftCollision>& booked = world_->task_collisions();
  for (; task_collisions_taken_ < booked.size(); ++task_collisions_taken_) {
    task->collisions.push_back(booked[task_collisions_taken_].line);
  }
}

void ServiceShift::BookBadContacts(const std::vector<sim::BadContact>& contacts, ServiceTask* task) {
  for (const sim::BadContact& c : contacts) {
    task->collisions.push_back(sim::DescribeBadContact(c));
    ++bad_contacts_;
  }
}

// A flip judged as the flip trial's (trials/service_verdicts.h), against
// where the robot meant it to land: where it lay (the truth), moved by the
// landing offset it chose to clear a neighbour.
void ServiceShift::RunFlip(const PlannedMotion& motion, const sim::JointTrajectory& trajectory, ServiceTask* task) {
  const ShiftPatty& patty = world_->patties()[task->burger];
  const double t0 = now();
  sim::JudgeOptions judge = o_.judge;
  Eigen::Vector3d p_WB;
  sim::ReadBurgerPose(world_->data(), patty.layout, &p_WB, nullptr);
  judge.landing_target_xy_W = p_WB.head<2>() + task->land_offset_W;
  const sim::JudgedRun run =
      sim::TrackAndJudge(world_->model(), world_->data(), patty.layout, trajectory, o_.tracker, judge, {},
                         [this](mjData* d) { return world_->AfterStep(d); });
  task->end_s = t0 + trajectory.duration_s();
  TakeCollisions(task);
  BookBadContacts(run.bad_contacts, task);
  ++(*tickets_)[task->burger].flip_attempts;
  const ServiceVerdict verdict = JudgeServiceFlip(run, t0, world_->task_collisions());
  ServiceBurgerResult& result = out_.burgers[task->burger];
  result.flipped = task->success = verdict.success;
  result.flip_message = task->message = verdict.message;
  AfterFlip(motion, task);
}

// The robot's view after a flip: the camera looks after the pause, and the
// patty's ticket moves on (or is lost).
void ServiceShift::AfterFlip(const PlannedMotion& motion, ServiceTask* task) {
  Ticket& ticket = (*tickets_)[task->burger];
  ServiceBurgerResult& result = out_.burgers[task->burger];
  world_->Hold(now() + kGapS);
  Look();
  if (ticket.located && ticket.seared_up) {
    ticket.state = Ticket::kSide2;
    double landed = task->start_s;
    for (const PlannedMotionSegment& s : motion.segments) {
      if (s.name == kTurnBack) break;
      landed += s.trajectory.T;
    }
    ticket.side2_since_s = landed;
  } else if (!ticket.located) {
    // Off the grill, or where the camera cannot tell it: no transfer.
    ticket.state = Ticket::kLost;
    result.transfer_message = "after the flip the camera no longer finds it: " + last_look_message_;
  } else if (ticket.flip_attempts >= 2) {
    ticket.state = Ticket::kLost;  // still raw side up after two tries: a person takes over
    result.transfer_message = "still raw side up after two flips: left to the cook";
  }
}

// A transfer judged on the tray spot it was planned for; any collision of
// the task fails it.
void ServiceShift::RunTransfer(const sim::JointTrajectory& trajectory, ServiceTask* task) {
  const ShiftPatty& patty = world_->patties()[task->burger];
  const double t0 = now();
  Eigen::Matrix3d R_before;
  Eigen::Vector3d p_before;
  sim::ReadBurgerPose(world_->data(), patty.layout, &p_before, &R_before);
  const sim::JudgedTransfer judged = sim::TrackAndJudgeTransfer(
      world_->model(), world_->data(), patty.layout, trajectory, o_.tracker, R_before.col(2), world_->tray(),
      tray_spot_W_.head<2>(), sim::JudgeGeometryOf(patty.layout, patty.spec), o_.transfer,
      o_.transfer_settle_s, o_.judge.contact_window_s, [this](mjData* d, double) { return world_->AfterStep(d); });
  task->end_s = t0 + trajectory.duration_s();
  TakeCollisions(task);
  BookBadContacts(judged.bad_contacts, task);
  ++(*tickets_)[task->burger].transfer_attempts;
  const ServiceVerdict verdict = JudgeServiceTransfer(judged.verdict, world_->task_collisions());
  ServiceBurgerResult& result = out_.burgers[task->burger];
  result.transferred = task->success = verdict.success;
  result.transfer_message = task->message = verdict.message;
  // Whatever lies there is served a while later (a dropped patty too).
  spots_.TakeUntil(spot_, task->end_s + kServedAfterS);
  world_->ServeAt(task->burger, task->end_s + kServedAfterS);
  world_->Hold(now() + kGapS);
  (*tickets_)[task->burger].state = Ticket::kDone;  // off the grill either way: a dropped patty is not served
}

void ServiceShift::Finish() {
  out_.ok = true;
  RushBound();
  out_.shift_s = now();
  out_.idle_s = out_.shift_s - out_.busy_s;
  out_.collisions = world_->collisions() + bad_contacts_;
  int flipped = 0, transferred = 0;
  for (size_t k = 0; k < world_->patties().size(); ++k) {
    const ShiftPatty& p = world_->patties()[k];
    ServiceBurgerResult& r = out_.burgers[k];
    r.at_s = o_.burgers[k].at_s;
    r.true_location_W = p.true_location_W;
    r.collisions = p.collisions;
    r.side1_start_s = p.first_s[0];
    r.side1_end_s = p.last_s[0];
    r.side2_start_s = p.first_s[1];
    r.side2_end_s = p.last_s[1];
    if (!std::isnan(p.first_s[0])) {
      r.side1_s = p.last_s[0] - p.first_s[0];
      r.side1_error_s = r.side1_s - o_.cook_side1_s;
    }
    if (!std::isnan(p.first_s[1])) {
      r.side2_s = p.last_s[1] - p.first_s[1];
      r.side2_error_s = r.side2_s - o_.cook_side2_s;
    }
    flipped += r.flipped;
    transferred += r.transferred;
  }
  out_.message = fmt::format("{} of {} flipped, {} transferred, {} collisions, {} conflicts", flipped,
                             world_->patties().size(), transferred, out_.collisions, out_.conflicts.size());
}

}  // namespace

ServiceShiftResult RunServiceShift(const std::string& model_path, const ServiceOptions& options) {
  // The controller compensates the latency the robot is told.
  ServiceOptions told = options;
  told.tracker = CellController(options.tracker, options.belief);
  return ServiceShift(model_path, told).Run();
}

}  // namespace spatula::trials
