#include "trials/shift_world.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <utility>

#include <fmt/format.h>

#include "sim/track_and_judge.h"
#include "sim/tracker.h"
#include "trials/tray_spots.h"

namespace spatula::trials {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
// Shift times within this of a moment are at it, s.
constexpr double kTimeEpsS = 1e-9;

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

}  // namespace

std::unique_ptr<ShiftWorld> ShiftWorld::Make(const std::string& kitchen_xml, const std::string& model_path,
                                             const ServiceOptions& options, const JointVec<double>& q_home,
                                             const JointVec<double>& u_home, std::string* error) {
  std::unique_ptr<ShiftWorld> world(new ShiftWorld(options, q_home, u_home));
  if (!world->Setup(kitchen_xml, model_path, error)) return nullptr;
  return world;
}

bool ShiftWorld::Setup(const std::string& kitchen_xml, const std::string& model_path, std::string* error) {
  const int n = static_cast<int>(o_.burgers.size());
  const std::string xml = sim::KitchenXmlWithBurgers(kitchen_xml, n, error);
  if (xml.empty()) return false;
  const std::string assets = std::filesystem::path(model_path).parent_path().string();
  model_ = sim::LoadModelFromString(xml, error, assets.empty() ? "." : assets);
  if (!model_) return false;
  if (!sim::ResolveKitchenLayout(model_.get(), model_path, &layout_, error)) return false;
  // The shift's world (its patty fields apply per patty below), then each
  // patty as drawn, each rescaled from the model's own patty.
  const sim::BurgerSpec nominal = sim::BurgerFromModel(model_.get());
  sim::WorldPerturbation shift_world = o_.world;
  shift_world.burger_mass_kg = shift_world.burger_diameter_m = shift_world.burger_thickness_m = kNaN;
  if (!sim::ApplyWorldPerturbation(model_.get(), layout_, shift_world, error)) return false;
  if (!sim::ResolveKitchenLayout(model_.get(), model_path, &layout_, error)) return false;
  std::vector<sim::ServiceBurgerIds> ids;
  if (!sim::FindServiceBurgers(model_.get(), n, &ids, error)) return false;
  patties_.resize(n);
  body_to_patty_.assign(model_->nbody, -1);
  for (int k = 0; k < n; ++k) {
    ShiftPatty& p = patties_[k];
    p.ids = ids[k];
    p.layout = sim::LayoutForBurger(layout_, ids[k]);
    body_to_patty_[ids[k].body_id] = k;
    sim::WorldPerturbation draw;
    draw.burger_mass_kg = o_.burgers[k].mass_kg;
    draw.burger_diameter_m = o_.burgers[k].diameter_m;
    draw.burger_thickness_m = o_.world.burger_thickness_m;
    // Every patty of the shift in the shift's shades (its lights are set once, above).
    draw.look.raw_shade = o_.world.look.raw_shade;
    draw.look.seared_shade = o_.world.look.seared_shade;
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
  served_at_s_.assign(n, kInf);
  if (!sim::TrayTopFromModel(model_.get(), &tray_, error)) {
    *error = model_path + ": " + *error;
    return false;
  }
  return true;
}

JointVec<double> ShiftWorld::ArmAngles() const {
  JointVec<double> q;
  for (int j = 0; j < sim::kNumArmJoints; ++j) q[j] = data_->qpos[layout_.qpos_adr[j]];
  return q;
}

bool ShiftWorld::PutDownDue() {
  bool any = false;
  for (size_t k = 0; k < patties_.size(); ++k) {
    if (served_at_s_[k] > now() + kTimeEpsS) continue;
    ShiftPatty& p = patties_[k];
    Eigen::Vector3d p_WB;
    sim::ReadBurgerPose(data_.get(), p.layout, &p_WB, nullptr);
    served_at_s_[k] = kInf;
    if (!LiesOnTray(p_WB, tray_)) continue;  // not on the tray: left where it is
    sim::PlaceBurgerFlat(model_.get(), data_.get(), p.layout, sim::ParkingSpot(static_cast<int>(k)),
                         p.spec.thickness_m);
    any = true;
  }
  for (size_t k = 0; k < patties_.size(); ++k) {
    ShiftPatty& p = patties_[k];
    if (p.down || o_.burgers[k].at_s > now() + kTimeEpsS) continue;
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

bool ShiftWorld::AfterStep(mjData* d) {
  const bool changed = PutDownDue();
  const double t = d->time;
  std::vector<bool> on_grill(patties_.size(), false);
  for (int i = 0; i < d->ncon; ++i) BookContact(d->contact[i], t, &on_grill);
  for (size_t k = 0; k < patties_.size(); ++k) {
    ShiftPatty& p = patties_[k];
    p.touching = on_grill[k];
    if (!on_grill[k]) continue;
    const int side = d->xmat[9 * p.ids.body_id + 8] > 0 ? 0 : 1;
    p.side_down = side;
    if (std::isnan(p.first_s[side])) p.first_s[side] = t;
    p.last_s[side] = t;
  }
  return changed;
}

// One contact: a patty on the grill (it cooks), two patties touching, or
// the robot touching a patty other than the task's (collisions).
void ShiftWorld::BookContact(const mjContact& c, double t, std::vector<bool>* on_grill) {
  if (c.exclude != 0) return;
  const int b1 = model_->geom_bodyid[c.geom1], b2 = model_->geom_bodyid[c.geom2];
  const int k1 = body_to_patty_[b1], k2 = body_to_patty_[b2];
  if (k1 >= 0 && c.geom2 == layout_.grill_geom_id) (*on_grill)[k1] = true;
  if (k2 >= 0 && c.geom1 == layout_.grill_geom_id) (*on_grill)[k2] = true;
  if (k1 >= 0 && k2 >= 0) {
    Collide(std::min(k1, k2), fmt::format("burger{} touches burger{}", std::min(k1, k2) + 1, std::max(k1, k2) + 1), t,
            std::max(k1, k2));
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

void ShiftWorld::Collide(int k, const std::string& what, double t, int also) {
  // One entry per pair and task.
  if (!seen_collisions_.insert(what).second) return;
  ++patties_[k].collisions;
  if (also >= 0) ++patties_[also].collisions;
  ++collisions_;
  if (in_task_) task_collisions_.push_back({t, fmt::format("{} at t = {:.2f} s", what, t)});
}

void ShiftWorld::IdleUntil(double t_s) {
  while (now() < t_s - kTimeEpsS) {
    double next = t_s;
    for (size_t k = 0; k < patties_.size(); ++k) {
      if (!patties_[k].down && o_.burgers[k].at_s > now() + kTimeEpsS) next = std::min(next, o_.burgers[k].at_s);
      if (served_at_s_[k] > now() + kTimeEpsS) next = std::min(next, served_at_s_[k]);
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
bool ShiftWorld::AtRest() const {
  for (const ShiftPatty& p : patties_) {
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
void ShiftWorld::Skip(double t_s) {
  if (t_s <= now()) return;
  data_->time = t_s;
  for (ShiftPatty& p : patties_) {
    if (p.touching) p.last_s[p.side_down] = t_s;
  }
}

void ShiftWorld::Hold(double t_s) {
  if (t_s <= now()) return;
  sim::JointTrajectory hold;
  hold.Append("hold", HoldAt(q_home_, u_home_, std::max(t_s - now(), 1e-3)));
  sim::Tracker tracker(model_.get(), data_.get(), layout_, &hold, o_.tracker);
  tracker.RunUntil(t_s - now() + 0.0, [this](const mjData*) {
    if (AfterStep(data_.get())) mj_forward(model_.get(), data_.get());
  });
}

void ShiftWorld::BeginTask(int k) {
  sim::SetBurgerNumerics(model_.get(), patties_[k].spec);  // the judges see this patty
  active_ = k;
  in_task_ = true;
  seen_collisions_.clear();
  task_collisions_.clear();
}

std::vector<ShiftCollision> ShiftWorld::EndTask() {
  active_ = -1;
  in_task_ = false;
  return std::move(task_collisions_);
}

}  // namespace spatula::trials
