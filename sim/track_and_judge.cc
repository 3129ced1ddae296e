#include "sim/track_and_judge.h"

#include <algorithm>
#include <cmath>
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

JudgedRun TrackAndJudge(const mjModel* model, mjData* data, const KitchenLayout& layout,
                          const JointTrajectory& trajectory, const TrackerOptions& tracker_options,
                          const JudgeOptions& judge, const SegmentEndHook& on_segment_end) {
  JudgedRun out;
  out.segments = trajectory.segments();
  const BurgerSpec burger = BurgerFromModel(model);
  mj_forward(model, data);
  Eigen::Vector3d p_WB0;
  ReadBurgerPose(data, layout, &p_WB0, nullptr);
  const Eigen::Vector2d target =
      judge.landing_target_xy_W.allFinite() ? judge.landing_target_xy_W : Eigen::Vector2d(p_WB0.head<2>());

  Tracker tracker(model, data, layout, &trajectory, tracker_options);
  const ContactClassifier classifier(model, layout);
  BadContactLog bad;
  const int k_scoop = trajectory.FindSegment("scoop");
  const int k_pickup = trajectory.FindSegment("pickup");
  const int k_flip = trajectory.FindSegment("flip");
  const double flip_start = k_flip >= 0 ? trajectory.segments()[k_flip].start_s : 1e300;
  const double flip_end = k_flip >= 0 ? trajectory.segments()[k_flip].end_s() : 1e300;
  int flip_steps = 0, flip_contact_steps = 0;
  ContactState last;
  // The pickup is judged over the last 0.1 s of its segment, not at one
  // instant: a burger resting on the blade loses and regains its contacts
  // from step to step (it sits at the contact's zero distance).
  constexpr double kPickupWindowS = 0.1;
  const double pickup_end = k_pickup >= 0 ? trajectory.segments()[k_pickup].end_s() : -1;
  bool pickup_window_blade = false, pickup_window_grill = false;

  // Every step: contacts, bad contacts, the hook at segment ends, and the
  // burger's flight after the flip starts.
  size_t next_end = 0;
  auto observe = [&](const mjData* d) {
    const double t = tracker.time_s();
    if (on_segment_end) {
      while (next_end < out.segments.size() && t >= out.segments[next_end].end_s() - 1e-9) {
        on_segment_end(out.segments[next_end].name, model, data);
        ++next_end;
      }
    }
    last = classifier.Classify(d, t);
    bad.Add(last.bad);
    if (t > pickup_end - kPickupWindowS && t <= pickup_end + 1e-9) {
      pickup_window_blade = pickup_window_blade || last.burger_blade;
      pickup_window_grill = pickup_window_grill || last.burger_grill;
    }
    if (t > flip_start) {
      if (t <= flip_end + 1e-9) {
        ++flip_steps;
        if (last.burger_blade) ++flip_contact_steps;
      }
      FlipEvents& e = out.flip_events;
      Eigen::Vector3d p;
      Eigen::Matrix3d R;
      ReadBurgerPose(d, layout, &p, &R);
      e.max_height_m = std::max(e.max_height_m, p.z());
      if (last.burger_blade) {
        e.last_blade_contact_s = t - flip_start;
        e.landing_s = -1;
      } else if (e.last_blade_contact_s >= 0 && e.landing_s < 0 && (last.burger_grill || last.burger_environment)) {
        e.landing_s = t - flip_start;
        e.p_WB_landing = p;
        e.top_face_z_landing = R(2, 2);
      }
    }
  };
  auto burger_now = [&](Eigen::Vector3d* p, Eigen::Matrix3d* R) {
    mj_forward(model, data);  // kinematics and contacts of the current state
    ReadBurgerPose(data, layout, p, R);
    last = classifier.Classify(data, tracker.time_s());
  };

  Eigen::Vector3d p_WB, p_WS;
  Eigen::Matrix3d R_WB, R_WS;
  if (k_scoop >= 0) {
    tracker.RunUntil(trajectory.segments()[k_scoop].end_s(), observe);
    burger_now(&p_WB, &R_WB);
    ReadSitePose(data, layout, &p_WS, &R_WS);
    out.scoop = JudgeScoop(p_WB, R_WB, burger.diameter_m, p_WS, R_WS, layout.blade_length_m, layout.blade_width_m);
    out.judged_scoop = true;
  }
  if (k_pickup >= 0) {
    tracker.RunUntil(trajectory.segments()[k_pickup].end_s(), observe);
    burger_now(&p_WB, &R_WB);
    out.pickup = JudgePickup(pickup_window_blade || last.burger_blade, pickup_window_grill || last.burger_grill,
                             p_WB.z(), layout.grill_height_m, burger.thickness_m);
    out.judged_pickup = true;
  }
  if (judge.seat_burger_before_flip && k_flip >= 0) {
    tracker.RunUntil(flip_start, observe);
    SeatBurgerOnBlade(model, data, layout, burger.thickness_m);
    out.burger_seated = true;
  }
  if (k_flip >= 0) {
    // Settle: the fixed time, then more while the burger still moves.
    tracker.RunUntil(flip_end + judge.flip_settle_s, observe);
    double speed = 0;
    auto burger_speed = [&] {
      const mjtNum* v = data->qvel + model->jnt_dofadr[layout.burger_joint_id];
      return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    };
    const double deadline = flip_end + 2 * judge.flip_settle_s;
    while ((speed = burger_speed()) > judge.settled_speed_m_s && tracker.time_s() < deadline) {
      tracker.Step();
      observe(data);
    }
    burger_now(&p_WB, &R_WB);
    const double fraction = flip_steps > 0 ? static_cast<double>(flip_contact_steps) / flip_steps : 0.0;
    out.flip = JudgeFlip(p_WB, R_WB, target, fraction, speed, judge.flip);
    out.judged_flip = true;
  }
  // The rest of the plan (turn_back), so that its bad contacts count too.
  tracker.RunUntil(trajectory.duration_s(), observe);
  out.tracking = tracker.Result();
  out.bad_contacts = bad.contacts();
  return out;
}

}  // namespace spatula::sim
