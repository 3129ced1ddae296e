#include "trials/service.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>

#include <fmt/format.h>

#include "common/quantities.h"
#include "sim/contacts.h"
#include "sim/model_loader.h"
#include "sim/renderer.h"
#include "sim/service_kitchen.h"
#include "planner/sequence_planner.h"
#include "trials/camera_locator.h"
#include "trials/collocation_planner.h"
#include "trials/planner_world.h"
#include "trials/service_scheduler.h"
#include "trials/transfer_trial.h"
#include "vision/burger_detector.h"

namespace spatula::trials {

const char* ServiceTaskKindName(ServiceTaskKind k) { return k == ServiceTaskKind::kFlip ? "flip" : "transfer"; }

bool ServiceOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  std::string sub;
  if (burgers.empty() || burgers.size() > static_cast<size_t>(sim::kMaxServiceBurgers)) {
    msg << "a shift needs 1 to " << sim::kMaxServiceBurgers << " burgers, got " << burgers.size();
  } else if (!(cook_side1_s >= 5 && cook_side1_s <= 600) || !(cook_side2_s >= 5 && cook_side2_s <= 600)) {
    msg << "cook times " << cook_side1_s << ", " << cook_side2_s << " s must be in [5, 600]";
  } else if (!tray_W.allFinite()) {
    msg << "tray must be finite";
  } else if (!(planning_charge_s >= 0 && planning_charge_s <= 60)) {
    msg << "planning_charge_s = " << planning_charge_s << " s must be in [0, 60]";
  } else if (!(overrun_s >= 0 && overrun_s <= 600)) {
    msg << "overrun_s = " << overrun_s << " s must be in [0, 600]";
  } else if (!(max_approach_yaw_rad >= 0 && max_approach_yaw_rad <= kApproachYawRad.hi)) {
    msg << "max_approach_yaw_rad = " << max_approach_yaw_rad << " rad must be in [0, " << kApproachYawRad.hi << "]";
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
    if (!(b.at_s >= 0 && b.at_s <= 3600)) {
      msg << "burger " << k + 1 << ": at_s = " << b.at_s << " s must be in [0, 3600]";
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

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
using Clock = std::chrono::steady_clock;
double SecondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The arm's pause between tasks, s: it settles and the camera looks.
constexpr double kGapS = 0.5;
// A task is decided (the camera looks, the planner starts) this long before
// its scheduled start, s: planning a pickup-and-flip with its landing aim
// takes 1-3 s of wall time on one core, a transfer about as long.
constexpr double kDecideAheadS = 4.0;
// Contact gaps shorter than this do not end a side's cooking, s: a patty
// resting on the grill loses and regains contact from step to step, and a
// flipped one bounces.
constexpr double kMergeGapS = 0.2;
// What a task is expected to take before one of its kind has been planned:
// lead (motion start to lift-off) and arm time, s (bench medians: go_to 0.89
// + scoop 0.35; a pickup-and-flip moves 3.2 s, a transfer 4.1-4.5 s).
constexpr double kFlipLeadGuessS = 1.25, kFlipDurationGuessS = 3.5;
constexpr double kTransferLeadGuessS = 1.25, kTransferDurationGuessS = 4.3;
// A located patty is matched to the robot's record of one within this, m: a
// flipped patty lands up to 5 cm off in x and in y (the flip judge's
// margin), 7 cm in all; patties lie at least 12.5 cm apart (the scenario's
// spacing check), and the nearest pairs are matched first.
constexpr double kMatchRadiusM = 0.09;
// Where finished patties go: two spots on the arc about the robot's base
// through the tray's centre, 15 cm apart along it, the second toward the
// base's +y side. The blade sets a patty down pointing away from the base
// and withdraws toward it, so the neighbour on the tray is beside it: the
// blade's edge (6 cm from its centre line) and its rim (5 cm) clear by 4 cm.
// At 13 cm (2 cm to spare) the blade touched the patty on the other spot as
// it came down onto the tray in 2 of 10 shifts of a layout whose patties
// came from elsewhere on the grill than service.yaml's (it does not come
// down pointing exactly away from the base).
// A third spot on the arc, at (0.59, 0.48), is one the arm cannot set down
// on: stretched out low, its shoulder saturates and the blade leaves the
// plan by 11 cm (the tray's far half is the same). A patty is taken from the
// tray (served) kServedAfterS after it is set down, and its spot is free
// again; transfers come 7 s apart at the busiest in scenarios/service.yaml.
constexpr int kNumTraySpots = 2;
constexpr double kTraySpotSpacingM = 0.15;
constexpr double kServedAfterS = 8.0;

Eigen::Vector3d TraySpot(const Eigen::Vector3d& tray_W, int k) {
  const double r = tray_W.head<2>().norm(), theta = std::atan2(tray_W.y(), tray_W.x());
  const double offsets[kNumTraySpots] = {0.0, 1.0};
  const double a = theta + offsets[k] * kTraySpotSpacingM / r;
  return Eigen::Vector3d(r * std::cos(a), r * std::sin(a), tray_W.z());
}

std::string Label(ServiceTaskKind kind, int burger) {
  return fmt::format("{} b{}", ServiceTaskKindName(kind), burger + 1);
}

// Two nodes at q, at rest, holding u: the arm parked.
NodeTrajectory HoldAt(const JointVec<double>& q, const JointVec<double>& u, double T) {
  NodeTrajectory t;
  t.q.resize(2, kNumJoints);
  t.qd = t.qdd = Eigen::MatrixXd::Zero(2, kNumJoints);
  t.u.resize(2, kNumJoints);
  for (int i = 0; i < 2; ++i) {
    t.q.row(i) = q.transpose();
    t.u.row(i) = u.transpose();
  }
  for (int i = 0; i < kBezierCoeffs; ++i) t.alpha.row(i) = q.transpose();
  t.T = T;
  return t;
}

// The truth of one patty over the shift.
struct Patty {
  sim::ServiceBurgerIds ids;
  sim::KitchenLayout layout;
  sim::BurgerSpec spec;
  Eigen::Vector3d true_location_W = Eigen::Vector3d::Zero();
  bool down = false;  // put on the grill
  // Grill contact with side 1 down (its body z up) and side 2 down: first
  // and last contact times, s.
  std::array<double, 2> first_s = {kNaN, kNaN}, last_s = {kNaN, kNaN};
  bool touching = false;  // at the last step
  int side_down = 0;
  int collisions = 0;
};

// What the robot knows of a patty (its ticket and its camera).
struct Ticket {
  enum State { kNotYet, kSide1, kSide2, kDone, kLost };
  State state = kNotYet;
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // last located bottom centre (told grill height)
  double side2_since_s = kNaN;  // when the robot's flip landed it, by the plan
  int flip_attempts = 0, transfer_attempts = 0;
};

class Shift {
 public:
  Shift(const std::string& model_path, const ServiceOptions& options) : path_(model_path), o_(options) {}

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
  bool Setup(std::string* error) {
    const int n = static_cast<int>(o_.burgers.size());
    std::ifstream in(path_, std::ios::binary);
    if (!in) {
      *error = path_ + ": cannot read the kitchen model";
      return false;
    }
    std::stringstream text;
    text << in.rdbuf();
    const std::string xml = sim::KitchenXmlWithBurgers(text.str(), n, error);
    if (xml.empty()) return false;
    model_ = sim::LoadModelFromString(xml, error);
    if (!model_) return false;
    if (!sim::ResolveKitchenLayout(model_.get(), path_, &layout_, error)) return false;

    // The world as the robot believes it: the kitchen's one patty, changed by
    // the belief alone (the planner, the landing aim's forward model, the
    // camera's calibration).
    believed_ = sim::LoadModelFromFile(path_, error);
    if (!believed_) return false;
    Belief belief = o_.belief;
    if (std::isnan(belief.grill_height_m)) belief.grill_height_m = o_.burgers[0].location_W.z();
    if (!MakeBelievedModel(believed_.get(), path_, belief, &believed_layout_, &belief_, error)) return false;
    planner::PlannerWorld world;
    if (!MakePlannerWorld(believed_.get(), believed_layout_, &world, error)) return false;
    if (!SideWallInto(believed_.get(), &transfer_template_, error)) {
      *error = path_ + ": " + *error;
      return false;
    }
    for (int k = 0; k < n; ++k) {
      if (!planner::ValidateBurgerLocation(world, o_.burgers[k].location_W, error)) {
        *error = fmt::format("burger {}: {}", k + 1, *error);
        return false;
      }
    }
    planner::PlannerOptions planner_options = o_.planner;
    planner_options.mu = belief_.blade_friction;
    // Among other patties the blade comes down along its approach line, so
    // that the footprint the approach is chosen by holds (ApproachGeometry).
    planner_options.approach_line_band_m =
        std::min(planner_options.approach_line_band_m, ApproachGeometry{}.descent_band_m);
    if (!planner_options.IsValid(error)) return false;
    planner_ = std::make_unique<CollocationPlanner>(world, planner_options, BurgerParamsFromModel(believed_.get()));
    planner_->set_plan_library(o_.plan_library);
    q_home_ = world.q_home;
    {
      // The feed-forward that holds the arm at home: gravity, by the robot's model.
      sim::DataPtr d = sim::MakeData(believed_.get());
      mj_resetDataKeyframe(believed_.get(), d.get(), believed_layout_.home_key_id);
      mj_forward(believed_.get(), d.get());
      for (int j = 0; j < sim::kNumArmJoints; ++j) u_home_[j] = d->qfrc_bias[believed_layout_.dof_adr[j]];
    }

    // The truth: the shift's world (its patty fields apply per patty below),
    // then each patty as drawn, each rescaled from the model's own patty.
    const sim::BurgerSpec nominal = sim::BurgerFromModel(model_.get());
    sim::WorldPerturbation shift_world = o_.world;
    shift_world.burger_mass_kg = shift_world.burger_diameter_m = shift_world.burger_thickness_m = kNaN;
    if (!sim::ApplyWorldPerturbation(model_.get(), layout_, shift_world, error)) return false;
    if (!sim::ResolveKitchenLayout(model_.get(), path_, &layout_, error)) return false;
    std::vector<sim::ServiceBurgerIds> ids;
    if (!sim::FindServiceBurgers(model_.get(), n, &ids, error)) return false;
    patties_.resize(n);
    body_to_patty_.assign(model_->nbody, -1);
    for (int k = 0; k < n; ++k) {
      Patty& p = patties_[k];
      p.ids = ids[k];
      p.layout = sim::LayoutForBurger(layout_, ids[k]);
      body_to_patty_[ids[k].body_id] = k;
      sim::WorldPerturbation draw;
      draw.burger_mass_kg = o_.burgers[k].mass_kg;
      draw.burger_diameter_m = o_.burgers[k].diameter_m;
      draw.burger_thickness_m = o_.world.burger_thickness_m;
      sim::SetBurgerNumerics(model_.get(), nominal);  // each patty rescaled from the nominal one
      if (!sim::ApplyWorldPerturbation(model_.get(), p.layout, draw, error)) return false;
      p.spec = sim::BurgerFromModel(model_.get());
      p.true_location_W = o_.burgers[k].location_W;
      p.true_location_W.head<2>() += o_.burgers[k].placement_offset_W;
      p.true_location_W.z() = layout_.grill_height_m;
    }
    sim::SetBurgerNumerics(model_.get(), nominal);
    robot_body_.assign(model_->nbody, false);
    for (int b = 1; b < model_->nbody; ++b) {
      const char* name = mj_id2name(model_.get(), mjOBJ_BODY, b);
      const std::string s = name ? name : "";
      robot_body_[b] = s == "spatula" || (s.size() == 5 && s.rfind("link", 0) == 0);
    }
    data_ = sim::MakeData(model_.get());
    mj_resetDataKeyframe(model_.get(), data_.get(), layout_.home_key_id);
    mj_forward(model_.get(), data_.get());
    tickets_.resize(n);
    served_at_s_.assign(n, std::numeric_limits<double>::infinity());

    sim::RendererResult made = sim::Renderer::Create(model_.get());
    if (!made.renderer) {
      *error = "the overhead camera: " + made.message;
      return false;
    }
    renderer_ = std::move(made.renderer);
    if (!sim::TrayTopFromModel(model_.get(), &tray_, error)) {
      *error = path_ + ": " + *error;
      return false;
    }
    out_.burgers.resize(n);
    return true;
  }

  double now() const { return data_->time; }

  double ShiftEnd() const {
    double last = 0;
    for (const ServiceBurger& b : o_.burgers) last = std::max(last, b.at_s + o_.cook_side1_s + o_.cook_side2_s);
    return last + o_.overrun_s;
  }

  // --- the world, step by step -------------------------------------------

  // Puts down every patty whose time has come, and takes away every served
  // one from the tray; true if it did either.
  bool PutDownDue() {
    bool any = false;
    for (size_t k = 0; k < patties_.size(); ++k) {
      if (served_at_s_[k] > now() + 1e-9) continue;
      Patty& p = patties_[k];
      Eigen::Vector3d p_WB;
      sim::ReadBurgerPose(data_.get(), p.layout, &p_WB, nullptr);
      served_at_s_[k] = std::numeric_limits<double>::infinity();
      if (!(p_WB.z() > tray_.top_z_m - 0.01 && (p_WB.head<2>() - tray_.centre_xy_W).cwiseAbs().maxCoeff() <
                                                  tray_.half_size_m.maxCoeff() + 0.05)) {
        continue;  // not on the tray: left where it is
      }
      Eigen::Vector3d parked = sim::ParkingSpot(static_cast<int>(k));
      sim::PlaceBurgerFlat(model_.get(), data_.get(), p.layout, parked, p.spec.thickness_m);
      any = true;
    }
    for (size_t k = 0; k < patties_.size(); ++k) {
      Patty& p = patties_[k];
      if (p.down || o_.burgers[k].at_s > now() + 1e-9) continue;
      sim::PlaceBurgerFlat(model_.get(), data_.get(), p.layout, p.true_location_W, p.spec.thickness_m);
      p.down = true;
      // Flat on the grill, first side down: it cooks from now.
      p.touching = true;
      p.side_down = 0;
      p.first_s[0] = p.last_s[0] = now();
      any = true;
    }
    return any;
  }

  // After every step: patties put down, grill contacts (the cooking) and
  // collisions (anything of the robot touching a patty other than the
  // task's, a patty touching another).
  bool AfterStep(mjData* d) {
    const bool changed = PutDownDue();
    const double t = d->time;
    std::vector<bool> on_grill(patties_.size(), false);
    for (int i = 0; i < d->ncon; ++i) {
      const mjContact& c = d->contact[i];
      if (c.exclude != 0) continue;
      const int b1 = model_->geom_bodyid[c.geom1], b2 = model_->geom_bodyid[c.geom2];
      const int k1 = body_to_patty_[b1], k2 = body_to_patty_[b2];
      if (k1 >= 0 && c.geom2 == layout_.grill_geom_id) on_grill[k1] = true;
      if (k2 >= 0 && c.geom1 == layout_.grill_geom_id) on_grill[k2] = true;
      if (k1 >= 0 && k2 >= 0) {
        Collide(std::min(k1, k2), fmt::format("burger{} touches burger{}", std::min(k1, k2) + 1, std::max(k1, k2) + 1),
                t, std::max(k1, k2));
      } else if (k1 >= 0 || k2 >= 0) {
        const int k = k1 >= 0 ? k1 : k2;
        const int other_body = k1 >= 0 ? b2 : b1;
        const int other_geom = k1 >= 0 ? c.geom2 : c.geom1;
        if (robot_body_[other_body] && k != active_) {
          const char* g = mj_id2name(model_.get(), mjOBJ_GEOM, other_geom);
          Collide(k, fmt::format("{} touches burger{}", g ? g : "the robot", k + 1), t);
        }
      }
    }
    for (size_t k = 0; k < patties_.size(); ++k) {
      Patty& p = patties_[k];
      p.touching = on_grill[k];
      if (!on_grill[k]) continue;
      const int side = d->xmat[9 * p.ids.body_id + 8] > 0 ? 0 : 1;
      p.side_down = side;
      if (std::isnan(p.first_s[side])) p.first_s[side] = t;
      p.last_s[side] = t;
    }
    return changed;
  }

  void Collide(int k, const std::string& what, double t, int also = -1) {
    const std::string line = fmt::format("{} at t = {:.2f} s", what, t);
    // One entry per pair and task.
    if (!seen_collisions_.insert(what).second) return;
    ++patties_[k].collisions;
    if (also >= 0) ++patties_[also].collisions;
    ++out_.collisions;
    if (task_ != nullptr) task_->collisions.push_back(line);
  }

  // The arm parked at home until `t_s`: stepped while anything moves, then
  // skipped ahead (nothing changes while every body rests), stopping for
  // each patty put down.
  void IdleUntil(double t_s) {
    while (now() < t_s - 1e-9) {
      double next = t_s;
      for (size_t k = 0; k < patties_.size(); ++k) {
        if (!patties_[k].down && o_.burgers[k].at_s > now() + 1e-9) next = std::min(next, o_.burgers[k].at_s);
        if (served_at_s_[k] > now() + 1e-9) next = std::min(next, served_at_s_[k]);
      }
      if (AtRest()) {
        Skip(next);
      } else {
        Hold(std::min(next, now() + 0.25));
      }
      if (PutDownDue()) {
        mj_forward(model_.get(), data_.get());
        Hold(std::min(t_s, now() + 0.3));  // the patty settles onto the grill
      }
    }
  }

  // Every patty still (a resting one creeps by less than 2 mm/s), the arm
  // within 0.02 rad/s of still (its servo jitters on noisy encoders).
  bool AtRest() const {
    for (const Patty& p : patties_) {
      const mjtNum* v = data_->qvel + model_->jnt_dofadr[p.ids.joint_id];
      for (int i = 0; i < 6; ++i) {
        if (std::abs(v[i]) > 2e-3) return false;
      }
    }
    for (int j = 0; j < sim::kNumArmJoints; ++j) {
      if (std::abs(data_->qvel[layout_.dof_adr[j]]) > 0.02) return false;
    }
    return true;
  }

  // Jumps the clock: every resting patty touching the grill keeps cooking.
  void Skip(double t_s) {
    if (t_s <= now()) return;
    data_->time = t_s;
    for (Patty& p : patties_) {
      if (p.touching) p.last_s[p.side_down] = t_s;
    }
  }

  // Steps the world with the arm held at home until `t_s`.
  void Hold(double t_s) {
    if (t_s <= now()) return;
    sim::JointTrajectory hold;
    hold.Append("hold", HoldAt(q_home_, u_home_, std::max(t_s - now(), 1e-3)));
    sim::Tracker tracker(model_.get(), data_.get(), layout_, &hold, o_.tracker);
    tracker.RunUntil(t_s - now() + 0.0, [this](const mjData*) {
      if (AfterStep(data_.get())) mj_forward(model_.get(), data_.get());
    });
  }

  // --- the robot: camera, tickets, scheduler -------------------------------

  // The overhead camera: every patty on the grill, matched to the tickets
  // by where it was last seen (a new one: where its ticket says).
  void Look() {
    vision::SensorNoise noise = o_.camera_noise;
    noise.seed = o_.seed * 1000003 + ++looks_;
    // The robot must find flipped patties too, whose seared face is told
    // from the side band by a narrow margin of saturation (vision/): 3 px of
    // smoothing.
    const OverheadLook look = LookFromAbove(renderer_.get(), model_.get(), data_.get(), believed_.get(),
                                            belief_.grill_height_m + belief_.burger_thickness_m, noise, 3);
    last_look_message_ = look.message;
    if (!look.ok) return;
    const vision::DetectionResult& found = look.found;
    // Patties over the grill only (the tray's are not the robot's business).
    const planner::PlannerWorld& w = planner_->world();
    std::vector<const vision::BurgerDetection*> seen;
    for (const vision::BurgerDetection& b : found.burgers) {
      if (b.p_W.x() >= w.grill_x_range_m[0] - 0.05 && b.p_W.x() <= w.grill_x_range_m[1] + 0.05 &&
          b.p_W.y() >= w.grill_y_range_m[0] - 0.05 && b.p_W.y() <= w.grill_y_range_m[1] + 0.05) {
        seen.push_back(&b);
      }
    }
    // Greedy nearest matching of the robot's patties on the grill.
    std::vector<bool> used(seen.size(), false);
    std::vector<int> waiting;
    for (size_t k = 0; k < tickets_.size(); ++k) {
      if (tickets_[k].state == Ticket::kSide1 || tickets_[k].state == Ticket::kSide2) waiting.push_back(k);
      located_[k] = false;
    }
    for (;;) {
      double best = kMatchRadiusM;
      int bk = -1, bs = -1;
      for (int k : waiting) {
        if (located_[k]) continue;
        for (size_t s = 0; s < seen.size(); ++s) {
          if (used[s]) continue;
          const double d = (seen[s]->p_W.head<2>() - tickets_[k].p_W.head<2>()).norm();
          if (d < best) best = d, bk = k, bs = static_cast<int>(s);
        }
      }
      if (bk < 0) break;
      used[bs] = true;
      located_[bk] = true;
      tickets_[bk].p_W = Eigen::Vector3d(seen[bs]->p_W.x(), seen[bs]->p_W.y(), belief_.grill_height_m);
      seared_up_[bk] = seen[bs]->colour == "seared";
    }
  }

  // New tickets: patties the cook has put down (the robot is told when).
  void ReadTickets() {
    for (size_t k = 0; k < tickets_.size(); ++k) {
      Ticket& t = tickets_[k];
      if (t.state == Ticket::kNotYet && o_.burgers[k].at_s <= now() + 1e-9) {
        t.state = Ticket::kSide1;
        t.p_W = o_.burgers[k].location_W;
        t.p_W.z() = belief_.grill_height_m;
      }
    }
  }

  std::vector<PendingTask> Pending() const {
    std::vector<PendingTask> out;
    for (size_t k = 0; k < tickets_.size(); ++k) {
      const Ticket& t = tickets_[k];
      PendingTask p;
      p.burger = static_cast<int>(k);
      if (t.state == Ticket::kSide1) {
        p.kind = ServiceTaskKind::kFlip;
        p.due_s = o_.burgers[k].at_s + o_.cook_side1_s;
        p.lead_s = flip_lead_s_;
        p.duration_s = flip_duration_s_;
      } else if (t.state == Ticket::kSide2) {
        p.kind = ServiceTaskKind::kTransfer;
        p.due_s = t.side2_since_s + o_.cook_side2_s;
        p.lead_s = transfer_lead_s_;
        p.duration_s = transfer_duration_s_;
      } else {
        continue;
      }
      out.push_back(p);
    }
    return out;
  }

  double NextPutDownAfterNow() const {
    double next = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < tickets_.size(); ++k) {
      if (tickets_[k].state == Ticket::kNotYet) next = std::min(next, o_.burgers[k].at_s);
    }
    return next;
  }

  void Loop() {
    located_.assign(tickets_.size(), false);
    seared_up_.assign(tickets_.size(), false);
    const double end = ShiftEnd();
    mj_forward(model_.get(), data_.get());
    while (now() < end) {
      PutDownDue();
      ReadTickets();
      const std::vector<ScheduledTask> plan = ScheduleTasks(Pending(), now(), kGapS);
      const double next_put_down = NextPutDownAfterNow();
      if (plan.empty()) {
        if (!std::isfinite(next_put_down)) break;  // every patty done or lost
        IdleUntil(std::min(next_put_down, end));
        continue;
      }
      const ScheduledTask& first = plan.front();
      const double decide_s = first.start_s - kDecideAheadS;
      if (decide_s > now() + 1e-6) {
        // Wake for the decision, or for a new patty (it may change the plan).
        IdleUntil(std::min({decide_s, next_put_down, end}));
        continue;
      }
      NoteConflict(plan);
      RunTask(first);
    }
    // Whatever is still pending when the shift ends was missed.
    for (size_t k = 0; k < tickets_.size(); ++k) {
      ServiceBurgerResult& r = out_.burgers[k];
      const Ticket& t = tickets_[k];
      if (t.state == Ticket::kSide1 && r.flip_message.empty()) r.flip_message = "not flipped by the end of the shift";
      if ((t.state == Ticket::kSide1 || t.state == Ticket::kSide2) && r.transfer_message.empty()) {
        r.transfer_message = "not transferred by the end of the shift";
      }
    }
  }

  // A task moved off its due time: record by what, and what the scheduler
  // did. Two tasks conflict when their due times are closer than the arm
  // needs for the first.
  void NoteConflict(const std::vector<ScheduledTask>& plan) {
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
          "{} (due {:.1f} s) and {} are due within the {:.1f} s the arm needs for one: earliest deadline first, "
          "the error split between them; {} is to leave the grill {:+.1f} s from due",
          key, first.due_s, others, first.duration_s + kGapS, key, first.error_s()));
    } else if (first.error_s() > 0) {
      out_.conflicts.push_back(fmt::format("{} (due {:.1f} s) is to leave the grill {:+.1f} s late: the arm was busy with {}",
                                           key, first.due_s, first.error_s(), last_task_));
    }
  }

  // A task's plan: what it was planned for and what it cost.
  struct TaskPlan {
    ServiceTaskKind kind = ServiceTaskKind::kFlip;
    int burger = -1;
    Eigen::Vector3d located_W = Eigen::Vector3d::Zero();  // where the camera saw the patty
    size_t spot = 0;                                      // the tray spot (a transfer)
    Eigen::Vector3d tray_spot_W = Eigen::Vector3d::Zero();
    ApproachChoice approach;
    Eigen::Vector2d land_offset_W = Eigen::Vector2d::Zero();  // a flip's landing away from the others
    PlannedMotion motion;
    double decided_s = 0, planning_s = 0;
  };

  // The blade's approach (turn and sideways offset) for patty `burger` that
  // clears the others on the grill, as the camera last saw them.
  ApproachChoice Approach(int burger) const {
    std::vector<Eigen::Vector2d> others;
    for (size_t k = 0; k < tickets_.size(); ++k) {
      if (static_cast<int>(k) != burger && located_[k]) others.push_back(tickets_[k].p_W.head<2>());
    }
    ApproachGeometry approach;
    approach.blade_length_m = planner_->world().blade_length_m;
    approach.blade_width_m = planner_->world().blade_width_m;
    approach.burger_radius_m = 0.5 * belief_.burger_diameter_m;
    approach.approach_gap_m = planner_->options().scoop_approach_m;
    approach.max_yaw_rad = o_.max_approach_yaw_rad;
    approach.descent_band_m = planner_->options().approach_line_band_m;
    return ChooseApproach(tickets_[burger].p_W.head<2>(), others, approach);
  }

  // Where patty `burger`'s flip should land, relative to where it lies: 2 cm
  // away from the other patties on the grill within 20 cm (centre to
  // centre), along the sum of the directions away from each weighted by one
  // over its distance, so that a patty between two neighbours lands away
  // from both (the nearest one alone pushed service.yaml's b2 toward b3);
  // else where it lies.
  Eigen::Vector2d LandAway(int burger) const {
    constexpr double kNearM = 0.20, kAwayM = 0.02;
    const Eigen::Vector2d here = tickets_[burger].p_W.head<2>();
    Eigen::Vector2d push = Eigen::Vector2d::Zero();
    for (size_t k = 0; k < tickets_.size(); ++k) {
      if (static_cast<int>(k) == burger || !located_[k]) continue;
      const Eigen::Vector2d d = here - tickets_[k].p_W.head<2>();
      if (d.norm() < kNearM && d.norm() > 1e-6) push += d.normalized() / d.norm();
    }
    return push.norm() > 1e-9 ? Eigen::Vector2d(kAwayM * push.normalized()) : Eigen::Vector2d::Zero();
  }

  // Plans `kind` for patty `burger` from the arm at rest at `q_start`, with
  // the patties where the camera last saw them.
  TaskPlan PlanTask(ServiceTaskKind kind, int burger, const JointVec<double>& q_start, size_t spot) {
    TaskPlan plan;
    plan.kind = kind;
    plan.burger = burger;
    plan.located_W = tickets_[burger].p_W;
    plan.spot = spot;
    plan.approach = Approach(burger);
    const Eigen::Vector2d offset_W = plan.approach.offset_W();
    const Eigen::Vector3d p_b_W = plan.located_W + Eigen::Vector3d(offset_W.x(), offset_W.y(), 0);
    const auto wall0 = Clock::now();
    if (kind == ServiceTaskKind::kFlip) {
      FlipRequest request;
      request.p_b_W = p_b_W;
      request.q_start = q_start;
      request.approach_yaw_rad = plan.approach.yaw_rad;
      // Land a little away from the nearest other patty: a flip lands 1-4 cm
      // off its aim under the paper profile, and a patty landed against its
      // neighbour blocks the neighbour's scoop (the transfer's too).
      plan.land_offset_W = LandAway(burger);
      request.land_offset_W = plan.land_offset_W;
      request.aim_offset_W = plan.land_offset_W - offset_W;
      plan.motion = planner_->PlanPickupAndFlip(request);
      if (plan.motion.success) {
        sim::TrackerOptions forward = o_.tracker;
        forward.sensing = sim::JointSensing{};
        // The forward model lays the patty where the camera saw it, not
        // under the blade's shifted centre, and aims the landing there: off
        // the blade's centre line by 1 cm, the patty rolled off 4-5 cm
        // further in -y than the plan meant (10 shifts of service.yaml).
        FlipRequest aim = request;
        aim.p_b_W = plan.located_W;
        aim.aim_offset_W = plan.land_offset_W;
        AimLandingWithForwardModel(believed_.get(), believed_layout_, planner_.get(), aim,
                                   belief_.burger_thickness_m, forward, o_.landing_aim, &plan.motion);
      }
    } else {
      TransferRequest request = transfer_template_;  // the side wall of the believed kitchen
      request.p_b_W = p_b_W;
      request.approach_yaw_rad = plan.approach.yaw_rad;
      plan.tray_spot_W = request.p_tray_W = TraySpot(o_.tray_W, static_cast<int>(spot));
      request.q_start = q_start;
      plan.motion = planner_->PlanTransfer(request);
    }
    plan.planning_s = SecondsSince(wall0);
    out_.planning_s += plan.planning_s;
    return plan;
  }

  static void LeadAndDuration(const PlannedMotion& motion, double* lead_s, double* duration_s) {
    *lead_s = *duration_s = 0;
    for (const PlannedMotionSegment& s : motion.segments) {
      if (s.name == kGoTo || s.name == kScoop) *lead_s += s.trajectory.T;
      *duration_s += s.trajectory.T;
    }
  }

  void RunTask(const ScheduledTask& scheduled) {
    ServiceTask task;
    task.kind = scheduled.kind;
    task.burger = scheduled.burger;
    task.due_s = scheduled.due_s;
    Ticket& ticket = tickets_[scheduled.burger];
    ServiceBurgerResult& result = out_.burgers[scheduled.burger];
    Look();
    if (!located_[scheduled.burger]) {
      task.message = "the camera does not find the patty (" + last_look_message_ + ")";
      ticket.state = Ticket::kLost;
      (scheduled.kind == ServiceTaskKind::kFlip ? result.flip_message : result.transfer_message) = task.message;
      task.decided_s = task.plan_ready_s = task.start_s = task.end_s = now();
      out_.tasks.push_back(task);
      preplan_.reset();
      return;
    }
    // The plan made ahead while the arm was busy, if it is for this task and
    // the patty is still where it was planned for; else plan now. The robot
    // decides as soon as the arm is free (the simulator may have run on while
    // the judges watched the last patty settle; nothing moved).
    // The plan made ahead also holds if the others have not moved the
    // approach (a flip lands its patty a few cm from where it lay).
    TaskPlan plan;
    const ApproachChoice approach_now = Approach(scheduled.burger);
    if (preplan_ && preplan_->burger == scheduled.burger && preplan_->kind == scheduled.kind &&
        (scheduled.kind == ServiceTaskKind::kFlip || spot_free_at_s_[preplan_->spot] <= scheduled.start_s) &&
        (preplan_->located_W - ticket.p_W).norm() < 0.005 && preplan_->approach.offset_m == approach_now.offset_m &&
        preplan_->approach.yaw_rad == approach_now.yaw_rad) {
      plan = std::move(*preplan_);
      plan.approach.clearance_m = approach_now.clearance_m;
    } else {
      JointVec<double> q_now;
      for (int j = 0; j < sim::kNumArmJoints; ++j) q_now[j] = data_->qpos[layout_.qpos_adr[j]];
      const double decided = std::max(arm_free_s_, std::min(now(), scheduled.start_s - kDecideAheadS));
      plan = PlanTask(scheduled.kind, scheduled.burger, q_now, FreeSpot(scheduled.start_s, -1));
      plan.decided_s = decided;
    }
    preplan_.reset();
    PlannedMotion& motion = plan.motion;
    task.decided_s = plan.decided_s;
    task.planning_s = plan.planning_s;
    task.approach_offset_m = plan.approach.offset_m;
    task.approach_yaw_rad = plan.approach.yaw_rad;
    task.approach_clearance_m = plan.approach.clearance_m;
    task.land_offset_W = plan.land_offset_W;
    if (plan.approach.clearance_m < 0) {
      out_.conflicts.push_back(fmt::format(
          "{}: no clear approach; the blade's path comes {:.0f} mm into another patty even turned {:+.2f} rad and "
          "{:+.0f} mm sideways",
          Label(scheduled.kind, scheduled.burger), -1000 * plan.approach.clearance_m, plan.approach.yaw_rad,
          1000 * plan.approach.offset_m));
    }
    tray_spot_W_ = plan.tray_spot_W;
    spot_ = plan.spot;
    for (const PlannedMotionSegment& s : motion.segments) {
      task.iterations += s.iterations;
      task.warm_segments += s.warm_started ? 1 : 0;
      task.segments.emplace_back(s.name, s.trajectory.T);
    }
    // The plan is ready when the planner is done with it; the shift's clock
    // runs meanwhile.
    task.plan_ready_s = task.decided_s + (o_.planning_charge_s > 0 ? o_.planning_charge_s : task.planning_s);
    out_.longest_planning_s = std::max(out_.longest_planning_s, task.planning_s);
    if (o_.planning_charge_s > 0 && task.planning_s > o_.planning_charge_s) ++out_.plans_over_charge;
    IdleUntil(task.plan_ready_s);
    task.planned = motion.success;
    if (!motion.success) {
      task.message = "planning failed: " + motion.message;
      (scheduled.kind == ServiceTaskKind::kFlip ? ++ticket.flip_attempts : ++ticket.transfer_attempts);
      (scheduled.kind == ServiceTaskKind::kFlip ? result.flip_message : result.transfer_message) = task.message;
      if ((scheduled.kind == ServiceTaskKind::kFlip ? ticket.flip_attempts : ticket.transfer_attempts) >= 2) {
        ticket.state = Ticket::kLost;
      }
      task.start_s = task.end_s = now();
      out_.tasks.push_back(task);
      return;
    }
    // The planned lead (to the end of the scoop) and arm time; start so that
    // the patty leaves the grill on time, as far as the next tasks allow.
    double lead = 0, duration = 0;
    LeadAndDuration(motion, &lead, &duration);
    std::vector<PendingTask> pending = Pending();
    for (PendingTask& p : pending) {
      if (p.burger == scheduled.burger) p.lead_s = lead, p.duration_s = duration;
    }
    double start = now();
    const std::vector<ScheduledTask> schedule = ScheduleTasks(pending, now(), kGapS);
    for (const ScheduledTask& s : schedule) {
      if (s.burger == scheduled.burger) start = s.start_s;
    }
    // Plan the next task now if its decision would fall while this one
    // runs: the planner is free, the arm will be back at home, the other
    // patties are where the camera just saw them (checked again before use).
    for (const ScheduledTask& next : schedule) {
      if (next.burger == scheduled.burger) continue;
      if (next.start_s - kDecideAheadS < start + duration) {
        const int taken = scheduled.kind == ServiceTaskKind::kTransfer ? static_cast<int>(plan.spot) : -1;
        const size_t spot = FreeSpot(next.start_s, taken);
        preplan_ = std::make_unique<TaskPlan>(PlanTask(next.kind, next.burger, q_home_, spot));
        preplan_->decided_s = task.plan_ready_s;
      }
      break;
    }
    out_.longest_plan_wait_s = std::max(out_.longest_plan_wait_s, task.plan_ready_s - scheduled.start_s);
    IdleUntil(start);
    task.start_s = now();
    task.lift_s = task.start_s + lead;

    sim::JointTrajectory trajectory;
    for (const PlannedMotionSegment& s : motion.segments) trajectory.Append(s.name, s.trajectory);
    Patty& patty = patties_[scheduled.burger];
    sim::SetBurgerNumerics(model_.get(), patty.spec);  // the judges see this patty
    active_ = scheduled.burger;
    task_ = &task;
    seen_collisions_.clear();
    if (scheduled.kind == ServiceTaskKind::kFlip) {
      RunFlip(motion, trajectory, &task, &ticket, &result);
    } else {
      RunTransfer(trajectory, &task, &ticket, &result);
    }
    active_ = -1;
    task_ = nullptr;
    if (o_.on_task_end) o_.on_task_end(Label(scheduled.kind, scheduled.burger), model_.get(), data_.get());
    out_.busy_s += task.end_s - task.start_s;
    last_task_ = Label(scheduled.kind, scheduled.burger);
    arm_free_s_ = task.end_s + kGapS;
    // Adopt what the plans take from now on.
    if (scheduled.kind == ServiceTaskKind::kFlip) {
      flip_lead_s_ = lead, flip_duration_s_ = duration;
    } else {
      transfer_lead_s_ = lead, transfer_duration_s_ = duration;
    }
    out_.tasks.push_back(task);
  }

  void RunFlip(const PlannedMotion& motion, const sim::JointTrajectory& trajectory, ServiceTask* task, Ticket* ticket,
               ServiceBurgerResult* result) {
    const Patty& patty = patties_[task->burger];
    const double t0 = now();
    // Judged against where the robot meant it to land: where it lay (the
    // truth), moved by the landing offset it chose to clear a neighbour.
    sim::JudgeOptions judge = o_.judge;
    Eigen::Vector3d p_WB;
    sim::ReadBurgerPose(data_.get(), patty.layout, &p_WB, nullptr);
    judge.landing_target_xy_W = p_WB.head<2>() + task->land_offset_W;
    sim::JudgedRun run = sim::TrackAndJudge(model_.get(), data_.get(), patty.layout, trajectory, o_.tracker, judge,
                                            {}, [this](mjData* d) { return AfterStep(d); });
    task->end_s = t0 + trajectory.duration_s();
    for (const sim::BadContact& c : run.bad_contacts) {
      task->collisions.push_back(sim::DescribeBadContact(c));
      ++out_.collisions;
    }
    ++ticket->flip_attempts;
    const bool flipped = run.judged_flip && run.flip.success;
    result->flipped = flipped;
    result->flip_message = run.judged_flip ? run.flip.message
                           : run.judged_pickup && !run.pickup.success ? "pickup: " + run.pickup.message
                           : run.judged_scoop && !run.scoop.success   ? "scoop: " + run.scoop.message
                                                                      : "the flip was not judged";
    task->success = flipped;
    task->message = result->flip_message;
    // The robot's view: the camera looks after the pause.
    Hold(now() + kGapS);
    Look();
    if (located_[task->burger] && seared_up_[task->burger]) {
      ticket->state = Ticket::kSide2;
      double landed = task->start_s;
      for (const PlannedMotionSegment& s : motion.segments) {
        if (s.name == kTurnBack) break;
        landed += s.trajectory.T;
      }
      ticket->side2_since_s = landed;
    } else if (!located_[task->burger]) {
      // Off the grill, or where the camera cannot tell it: no transfer.
      ticket->state = Ticket::kLost;
      result->transfer_message = "after the flip the camera no longer finds it: " + last_look_message_;
    } else if (ticket->flip_attempts >= 2) {
      ticket->state = Ticket::kLost;  // still raw side up after two tries: a person takes over
      result->transfer_message = "still raw side up after two flips: left to the cook";
    }
  }

  void RunTransfer(const sim::JointTrajectory& trajectory, ServiceTask* task, Ticket* ticket,
                   ServiceBurgerResult* result) {
    const Patty& patty = patties_[task->burger];
    const double t0 = now();
    Eigen::Matrix3d R_before;
    Eigen::Vector3d p_before;
    sim::ReadBurgerPose(data_.get(), patty.layout, &p_before, &R_before);
    const sim::JudgedTransfer judged = sim::TrackAndJudgeTransfer(
        model_.get(), data_.get(), patty.layout, trajectory, o_.tracker, R_before.col(2), tray_,
        tray_spot_W_.head<2>(), sim::JudgeGeometryOf(patty.layout, patty.spec), o_.transfer, o_.transfer_settle_s,
        o_.judge.contact_window_s, [this](mjData* d, double) { return AfterStep(d); });
    task->end_s = t0 + trajectory.duration_s();
    for (const sim::BadContact& c : judged.bad_contacts) {
      task->collisions.push_back(sim::DescribeBadContact(c));
      ++out_.collisions;
    }
    ++ticket->transfer_attempts;
    const sim::TransferVerdict& verdict = judged.verdict;
    result->transferred = verdict.success;
    result->transfer_message = verdict.message;
    task->success = verdict.success;
    task->message = verdict.message;
    // Whatever lies there is served a while later (a dropped patty too).
    spot_free_at_s_[spot_] = task->end_s + kServedAfterS;
    served_at_s_[task->burger] = task->end_s + kServedAfterS;
    Hold(now() + kGapS);
    ticket->state = Ticket::kDone;  // off the grill either way: a dropped patty is not served
  }

  // --- results --------------------------------------------------------------

  void Finish() {
    out_.ok = true;
    out_.shift_s = now();
    out_.idle_s = out_.shift_s - out_.busy_s;
    int flipped = 0, transferred = 0;
    for (size_t k = 0; k < patties_.size(); ++k) {
      const Patty& p = patties_[k];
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
                               patties_.size(), transferred, out_.collisions, out_.conflicts.size());
  }

  const std::string path_;
  const ServiceOptions& o_;
  ServiceShiftResult out_;
  sim::ModelPtr model_, believed_;
  sim::DataPtr data_;
  sim::KitchenLayout layout_, believed_layout_;
  Belief belief_;
  std::unique_ptr<CollocationPlanner> planner_;
  std::unique_ptr<sim::Renderer> renderer_;
  JointVec<double> q_home_ = JointVec<double>::Zero(), u_home_ = JointVec<double>::Zero();
  std::vector<Patty> patties_;
  std::vector<Ticket> tickets_;
  std::vector<int> body_to_patty_;
  std::vector<bool> robot_body_;
  std::vector<bool> located_, seared_up_;
  std::string last_look_message_;
  std::string last_task_ = "nothing";
  uint64_t looks_ = 0;
  int active_ = -1;             // the patty the running task handles
  ServiceTask* task_ = nullptr;  // the running task
  std::set<std::string> seen_collisions_, conflicted_;
  // The tray's spots: when each is free (the robot's plan of its serving),
  // the spot of the running transfer, and when each patty is taken away.
  std::array<double, kNumTraySpots> spot_free_at_s_ = {0, 0};
  size_t spot_ = 0;
  std::vector<double> served_at_s_;

  // The first spot free by `t_s` other than `taken` (the one the running
  // transfer uses), else the one free soonest.
  size_t FreeSpot(double t_s, int taken) const {
    int best = -1;
    for (int k = 0; k < kNumTraySpots; ++k) {
      if (k == taken) continue;
      if (spot_free_at_s_[k] <= t_s) return k;
      if (best < 0 || spot_free_at_s_[k] < spot_free_at_s_[best]) best = k;
    }
    return best;
  }
  std::unique_ptr<TaskPlan> preplan_;  // the next task, planned while the arm is busy
  double arm_free_s_ = 0;  // the last motion's end and the pause after it
  Eigen::Vector3d tray_spot_W_ = Eigen::Vector3d::Zero();
  sim::TrayTop tray_;
  TransferRequest transfer_template_;  // what every transfer shares: the side wall it crosses
  double flip_lead_s_ = kFlipLeadGuessS, flip_duration_s_ = kFlipDurationGuessS;
  double transfer_lead_s_ = kTransferLeadGuessS, transfer_duration_s_ = kTransferDurationGuessS;
};

}  // namespace

ServiceShiftResult RunServiceShift(const std::string& model_path, const ServiceOptions& options) {
  return Shift(model_path, options).Run();
}

}  // namespace spatula::trials
