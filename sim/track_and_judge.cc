#include "sim/track_and_judge.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include <Eigen/Geometry>

#include "common/demand.h"
#include "sim/model_loader.h"

namespace spatula::sim {

bool JudgeOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  if (!(flip_settle_s > 0 && std::isfinite(flip_settle_s))) {
    msg << "flip_settle_s = " << flip_settle_s << " s must be > 0";
  } else if (!(settled_speed_m_s > 0)) {
    msg << "settled_speed_m_s = " << settled_speed_m_s << " m/s must be > 0";
  } else if (!(flip.landing_margin_m > 0)) {
    msg << "landing_margin_m = " << flip.landing_margin_m << " m must be > 0";
  } else if (!(contact_window_s > 0 && contact_window_s <= 1)) {
    msg << "contact_window_s = " << contact_window_s << " s must be in (0, 1]";
  } else if (!(flip.still_there_after_s > 0 && flip.still_there_after_s <= 10)) {
    msg << "flip still_there_after_s = " << flip.still_there_after_s << " s must be in (0, 10]";
  }
  if (error) *error = msg.str();
  return msg.str().empty();
}

void PlaceBurgerFlat(const mjModel* model, mjData* data, const KitchenLayout& layout, const Eigen::Vector3d& p_W,
                     double burger_thickness_m) {
  const int adr = model->jnt_qposadr[layout.burger_joint_id];
  mjtNum* q = data->qpos + adr;
  q[0] = p_W.x();
  q[1] = p_W.y();
  q[2] = p_W.z() + 0.5 * burger_thickness_m;
  q[3] = 1;
  q[4] = q[5] = q[6] = 0;
  mjtNum* v = data->qvel + model->jnt_dofadr[layout.burger_joint_id];
  for (int i = 0; i < 6; ++i) v[i] = 0;
}

void SeatBurgerOnBlade(const mjModel* model, mjData* data, const KitchenLayout& layout, double burger_thickness_m) {
  mj_forward(model, data);
  Eigen::Vector3d p_WS;
  Eigen::Matrix3d R_WS;
  ReadSitePose(data, layout, &p_WS, &R_WS);
  // 0.2 mm above contact, so that it starts without penetration.
  constexpr double kGapM = 0.0002;
  const Eigen::Vector3d p_WB =
      p_WS + R_WS * Eigen::Vector3d(0, 0, 0.5 * layout.blade_thickness_m + 0.5 * burger_thickness_m + kGapM);
  const Eigen::Quaterniond quat(R_WS);
  mjtNum* q = data->qpos + model->jnt_qposadr[layout.burger_joint_id];
  q[0] = p_WB.x();
  q[1] = p_WB.y();
  q[2] = p_WB.z();
  q[3] = quat.w();
  q[4] = quat.x();
  q[5] = quat.y();
  q[6] = quat.z();
  mjtNum vel[6];  // angular then linear, world orientation
  mj_objectVelocity(model, data, mjOBJ_SITE, layout.site_id, vel, 0);
  mjtNum* v = data->qvel + model->jnt_dofadr[layout.burger_joint_id];
  for (int i = 0; i < 3; ++i) v[i] = vel[3 + i];
  // Free joint angular velocity is in the body frame.
  const Eigen::Vector3d w_B = R_WS.transpose() * Eigen::Vector3d(vel[0], vel[1], vel[2]);
  for (int i = 0; i < 3; ++i) v[3 + i] = w_B[i];
  mj_forward(model, data);
}

JudgeGeometry JudgeGeometryOf(const KitchenLayout& layout, const BurgerSpec& burger) {
  JudgeGeometry g;
  g.burger_diameter_m = burger.diameter_m;
  g.burger_thickness_m = burger.thickness_m;
  g.blade_length_m = layout.blade_length_m;
  g.blade_width_m = layout.blade_width_m;
  g.blade_thickness_m = layout.blade_thickness_m;
  g.grill_height_m = layout.grill_height_m;
  return g;
}

bool TrayTopFromModel(const mjModel* model, TrayTop* tray, std::string* error) {
  const int g = mj_name2id(model, mjOBJ_GEOM, kTrayGeomName);
  if (g < 0) {
    *error = std::string("the model has no geom named \"") + kTrayGeomName + "\"";
    return false;
  }
  // A box of the world body, not turned about z (x-y half sizes are the
  // judge's rectangle) and lying flat (its top face at pos z + size z).
  const mjtNum* quat = model->geom_quat + 4 * g;
  const bool axis_aligned = std::abs(std::abs(quat[0]) - 1) < 1e-9;
  if (model->geom_type[g] != mjGEOM_BOX || model->geom_bodyid[g] != 0 || !axis_aligned) {
    *error = std::string("geom \"") + kTrayGeomName + "\" must be an axis-aligned box of the world body";
    return false;
  }
  const mjtNum* pos = model->geom_pos + 3 * g;
  const mjtNum* size = model->geom_size + 3 * g;
  tray->centre_xy_W = Eigen::Vector2d(pos[0], pos[1]);
  tray->half_size_m = Eigen::Vector2d(size[0], size[1]);
  tray->top_z_m = pos[2] + size[2];
  return true;
}

namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();
// Step times carry rounding; a time within this of a segment's end is at it.
constexpr double kTimeEpsS = 1e-9;

// The stages a bad contact can fail, in the order of the behaviour.
enum Stage { kScoopStage, kPickupStage, kFlipStage, kNumStages };

// One tracked run and its judges: Observe() after every simulator step books
// contacts, bad contacts and the burger's flight; the Judge* steps run at
// the ends of their segments.
class RunJudge {
 public:
  RunJudge(const mjModel* model, mjData* data, const KitchenLayout& layout, const JointTrajectory& trajectory,
           const TrackerOptions& tracker, const JudgeOptions& judge, const SegmentEndHook& on_segment_end,
           const StepHook& on_step, const StepObserver& observe)
      : model_(model), data_(data), layout_(layout), trajectory_(trajectory), judge_(judge),
        on_segment_end_(on_segment_end), on_step_(on_step), observe_(observe), geometry_(JudgeGeometryOf(layout, BurgerFromModel(model))),
        tracker_(model, data, layout, &trajectory, tracker), classifier_(model, layout),
        k_scoop_(trajectory.FindSegment("scoop")), k_pickup_(trajectory.FindSegment("pickup")),
        k_flip_(trajectory.FindSegment("flip")) {
    out_.segments = trajectory.segments();
    flip_start_s_ = k_flip_ >= 0 ? out_.segments[k_flip_].start_s : kNever;
    flip_end_s_ = k_flip_ >= 0 ? out_.segments[k_flip_].end_s() : kNever;
    // Where each stage's window for bad contacts ends (the flip's: never).
    stage_end_s_[kScoopStage] = k_scoop_ >= 0 ? out_.segments[k_scoop_].end_s() : -kNever;
    stage_end_s_[kPickupStage] = k_pickup_ >= 0 ? out_.segments[k_pickup_].end_s() : -kNever;
    stage_end_s_[kFlipStage] = k_flip_ >= 0 ? kNever : -kNever;
  }

  JudgedRun Run() {
    mj_forward(model_, data_);
    Eigen::Vector3d p_WB0;
    ReadBurgerPose(data_, layout_, &p_WB0, nullptr);
    target_xy_W_ = judge_.landing_target_xy_W.allFinite() ? judge_.landing_target_xy_W
                                                          : Eigen::Vector2d(p_WB0.head<2>());
    if (k_scoop_ >= 0) JudgeScoopStage();
    if (k_pickup_ >= 0) JudgePickupStage();
    if (judge_.seat_burger_before_flip && k_flip_ >= 0) {
      RunUntil(flip_start_s_);
      SeatBurgerOnBlade(model_, data_, layout_, geometry_.burger_thickness_m);
      out_.burger_seated = true;
    }
    if (k_flip_ >= 0) JudgeFlipStage();
    // The rest of the plan (turn_back), so that its bad contacts count too.
    RunUntil(trajectory_.duration_s());
    FailStagesForCollisions();
    out_.tracking = tracker_.Result();
    out_.bad_contacts = bad_.contacts();
    return out_;
  }

 private:
  void RunUntil(double t_s) {
    tracker_.RunUntil(t_s, [this](const mjData* d) { Observe(d); });
  }

  // Every step: the hook at segment ends, contacts, bad contacts and the
  // burger's flight after the flip starts.
  void Observe(const mjData* d) {
    if (on_step_ && on_step_(data_)) mj_forward(model_, data_);
    const double t = tracker_.time_s();
    if (observe_) observe_(model_, data_, t, SegmentNameAt(t));
    while (on_segment_end_ && next_end_ < out_.segments.size() &&
           t >= out_.segments[next_end_].end_s() - kTimeEpsS) {
      on_segment_end_(out_.segments[next_end_].name, model_, data_);
      ++next_end_;
    }
    last_ = classifier_.Classify(d, t);
    window_.Add(last_, t);
    bad_.Add(last_.bad, SegmentNameAt(t));
    if (!last_.bad.empty()) {
      for (int stage = 0; stage < kNumStages; ++stage) {
        if (t <= stage_end_s_[stage] + kTimeEpsS) {
          if (!first_bad_[stage]) {
            first_bad_[stage] = last_.bad[0];
            first_bad_[stage]->segment = SegmentNameAt(t);
          }
          break;
        }
      }
    }
    if (t > flip_start_s_) ObserveFlight(d, t);
  }

  // The flip's blade-contact share and the burger's release and landing.
  void ObserveFlight(const mjData* d, double t) {
    if (t <= flip_end_s_ + kTimeEpsS) {
      ++flip_steps_;
      if (last_.burger_blade) ++flip_contact_steps_;
    }
    FlipEvents& e = out_.flip_events;
    Eigen::Vector3d p;
    Eigen::Matrix3d R;
    ReadBurgerPose(d, layout_, &p, &R);
    e.max_height_m = std::max(e.max_height_m, p.z());
    if (last_.burger_blade) {
      e.last_blade_contact_s = t - flip_start_s_;
      e.landing_s = -1;
    } else if (e.last_blade_contact_s >= 0 && e.landing_s < 0 && (last_.burger_grill || last_.burger_environment)) {
      e.landing_s = t - flip_start_s_;
      e.p_WB_landing = p;
      e.top_face_z_landing = R(2, 2);
    }
  }

  std::string SegmentNameAt(double t) const {
    if (out_.segments.empty()) return "";
    if (t > trajectory_.duration_s() + kTimeEpsS) return "hold";
    return out_.segments[trajectory_.SegmentAt(t)].name;
  }

  // The current state's kinematics and contacts (the last step's are those
  // of the state before it), booked in the contact window.
  void Refresh() {
    mj_forward(model_, data_);
    last_ = classifier_.Classify(data_, tracker_.time_s());
    window_.Add(last_, tracker_.time_s());
  }

  BurgerAndBlade MeasureOnBlade() {
    Refresh();
    BurgerAndBlade m;
    ReadBurgerPose(data_, layout_, &m.p_WB, &m.R_WB);
    ReadSitePose(data_, layout_, &m.p_WS, &m.R_WS);
    const double t = tracker_.time_s();
    m.touches_blade = window_.TouchedBlade(t, judge_.contact_window_s);
    m.touches_grill = window_.TouchedGrill(t, judge_.contact_window_s);
    return m;
  }

  BurgerOnGrill MeasureOnGrill() {
    BurgerOnGrill m;
    m.speed_m_s = BurgerSpeed(model_, data_, layout_);
    Refresh();
    ReadBurgerPose(data_, layout_, &m.p_WB, &m.R_WB);
    m.touches_grill = window_.TouchedGrill(tracker_.time_s(), judge_.contact_window_s);
    return m;
  }

  void JudgeScoopStage() {
    RunUntil(out_.segments[k_scoop_].end_s());
    out_.scoop = JudgeScoop(MeasureOnBlade(), geometry_, judge_.scoop);
    out_.judged_scoop = true;
  }

  void JudgePickupStage() {
    RunUntil(out_.segments[k_pickup_].end_s());
    out_.pickup = JudgePickup(MeasureOnBlade(), geometry_, judge_.pickup);
    out_.judged_pickup = true;
  }

  // Settle (the fixed time, then more while the burger still moves), judge,
  // and look again still_there_after_s later.
  void JudgeFlipStage() {
    RunUntil(flip_end_s_ + judge_.flip_settle_s);
    const double deadline = flip_end_s_ + 2 * judge_.flip_settle_s;
    while (BurgerSpeed(model_, data_, layout_) > judge_.settled_speed_m_s && tracker_.time_s() < deadline) {
      tracker_.Step();
      Observe(data_);
    }
    const BurgerOnGrill settled = MeasureOnGrill();
    const double fraction = flip_steps_ > 0 ? static_cast<double>(flip_contact_steps_) / flip_steps_ : 0.0;
    RunUntil(tracker_.time_s() + judge_.flip.still_there_after_s);
    const BurgerOnGrill later = MeasureOnGrill();
    out_.flip = JudgeFlip(settled, later, target_xy_W_, fraction, geometry_, judge_.flip);
    out_.judged_flip = true;
  }

  void FailStagesForCollisions() {
    if (first_bad_[kScoopStage] && out_.judged_scoop) {
      FailForCollision(DescribeBadContact(*first_bad_[kScoopStage]), &out_.scoop);
    }
    if (first_bad_[kPickupStage] && out_.judged_pickup) {
      FailForCollision(DescribeBadContact(*first_bad_[kPickupStage]), &out_.pickup);
    }
    if (first_bad_[kFlipStage] && out_.judged_flip) {
      FailForCollision(DescribeBadContact(*first_bad_[kFlipStage]), &out_.flip);
    }
  }

  const mjModel* model_;
  mjData* data_;
  const KitchenLayout& layout_;
  const JointTrajectory& trajectory_;
  const JudgeOptions& judge_;
  const SegmentEndHook& on_segment_end_;
  const StepHook& on_step_;
  const StepObserver& observe_;
  const JudgeGeometry geometry_;
  Tracker tracker_;
  const ContactClassifier classifier_;
  const int k_scoop_, k_pickup_, k_flip_;
  double flip_start_s_ = kNever, flip_end_s_ = kNever;
  std::array<double, kNumStages> stage_end_s_{};
  std::array<std::optional<BadContact>, kNumStages> first_bad_;
  Eigen::Vector2d target_xy_W_ = Eigen::Vector2d::Zero();
  JudgedRun out_;
  BadContactLog bad_;
  BurgerContactWindow window_;
  ContactState last_;
  size_t next_end_ = 0;
  int flip_steps_ = 0, flip_contact_steps_ = 0;
};

}  // namespace

JudgedRun TrackAndJudge(const mjModel* model, mjData* data, const KitchenLayout& layout,
                        const JointTrajectory& trajectory, const TrackerOptions& tracker_options,
                        const JudgeOptions& judge, const SegmentEndHook& on_segment_end,
                        const StepHook& on_step, const StepObserver& observe) {
  return RunJudge(model, data, layout, trajectory, tracker_options, judge, on_segment_end, on_step, observe).Run();
}

JudgedTransfer TrackAndJudgeTransfer(const mjModel* model, mjData* data, const KitchenLayout& layout,
                                     const JointTrajectory& trajectory, const TrackerOptions& tracker_options,
                                     const Eigen::Vector3d& z_before_W, const TrayTop& tray,
                                     const Eigen::Vector2d& spot_xy_W, const JudgeGeometry& geometry,
                                     const TransferCriteria& criteria, double settle_s, double contact_window_s,
                                     const std::function<bool(mjData*, double)>& on_step) {
  Tracker tracker(model, data, layout, &trajectory, tracker_options);
  const ContactClassifier classifier(model, layout);
  BadContactLog bad;
  BurgerContactWindow window;
  auto observe = [&](const mjData*) {
    const double t = tracker.time_s();
    if (on_step && on_step(data, t)) mj_forward(model, data);
    const ContactState now = classifier.Classify(data, t);
    window.Add(now, t);
    const std::string segment = t > trajectory.duration_s() + kTimeEpsS
                                    ? "hold"
                                    : trajectory.segments()[trajectory.SegmentAt(t)].name;
    bad.Add(now.bad, segment);
  };
  // The plan, then the settle (more while the patty still moves).
  const double end_s = trajectory.duration_s() + settle_s;
  tracker.RunUntil(end_s, observe);
  while (BurgerSpeed(model, data, layout) >= criteria.max_speed_m_s && tracker.time_s() < end_s + settle_s) {
    tracker.Step();
    observe(data);
  }
  // Judge the patty as it is now.
  JudgedTransfer out;
  out.at_end.speed_m_s = BurgerSpeed(model, data, layout);
  mj_forward(model, data);
  observe(data);
  ReadBurgerPose(data, layout, &out.at_end.p_WB, &out.at_end.R_WB);
  const double t = tracker.time_s();
  out.at_end.touches_tray = window.TouchedTray(t, contact_window_s);
  out.at_end.touches_blade = window.TouchedBlade(t, contact_window_s);
  out.verdict = JudgeTransfer(out.at_end, z_before_W, tray, spot_xy_W, geometry, criteria);
  out.bad_contacts = bad.contacts();
  if (!out.bad_contacts.empty()) FailForCollision(DescribeBadContact(out.bad_contacts.front()), &out.verdict);
  out.tracking = tracker.Result();
  return out;
}

}  // namespace spatula::sim
