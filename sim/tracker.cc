#include "sim/tracker.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "common/demand.h"

namespace spatula::sim {

bool TrackerOptions::IsValid(std::string* error) const {
  std::ostringstream msg;
  for (int j = 0; j < kNumArmJoints; ++j) {
    if (!(kp_nm_per_rad[j] >= 0) || !std::isfinite(kp_nm_per_rad[j])) {
      msg << "tracker kp[" << j << "] = " << kp_nm_per_rad[j] << " N m/rad must be finite and >= 0";
    } else if (!(kd_nm_s_per_rad[j] >= 0) || !std::isfinite(kd_nm_s_per_rad[j])) {
      msg << "tracker kd[" << j << "] = " << kd_nm_s_per_rad[j] << " N m s/rad must be finite and >= 0";
    }
    if (!msg.str().empty()) break;
  }
  for (int j = 0; j < kNumArmJoints && msg.str().empty(); ++j) {
    if (!(model_inertia_kg_m2[j] > 0) || !std::isfinite(model_inertia_kg_m2[j])) {
      msg << "tracker model_inertia_kg_m2[" << j << "] = " << model_inertia_kg_m2[j] << " kg m^2 must be finite and > 0";
    }
  }
  if (msg.str().empty() && (compensated_delay_steps < 0 || compensated_delay_steps > 50)) {
    msg << "tracker compensated_delay_steps = " << compensated_delay_steps << " must be in [0, 50]";
  }
  if (msg.str().empty() && !(record_period_s > 0 && std::isfinite(record_period_s))) {
    msg << "tracker record_period_s = " << record_period_s << " s must be > 0";
  }
  std::string sub;
  if (msg.str().empty() && !sensing.IsValid(&sub)) msg << "tracker sensing: " << sub;
  if (error) *error = msg.str();
  return msg.str().empty();
}

bool JointSensing::IsValid(std::string* error) const {
  std::ostringstream msg;
  if (!(encoder_noise_rad >= 0 && encoder_noise_rad <= 0.01)) {
    msg << "encoder_noise_rad = " << encoder_noise_rad << " rad must be in [0, 0.01]";
  } else if (!(encoder_resolution_rad >= 0 && encoder_resolution_rad <= 0.01)) {
    msg << "encoder_resolution_rad = " << encoder_resolution_rad << " rad must be in [0, 0.01]";
  } else if (!(velocity_filter_hz > 0 && velocity_filter_hz <= 1e4)) {
    msg << "velocity_filter_hz = " << velocity_filter_hz << " Hz must be in (0, 10000]";
  } else if (control_delay_steps < 0 || control_delay_steps > 50) {
    msg << "control_delay_steps = " << control_delay_steps << " must be in [0, 50]";
  }
  if (error) *error = msg.str();
  return msg.str().empty();
}

void ReadSitePose(const mjData* data, const KitchenLayout& layout, Eigen::Vector3d* p_WS, Eigen::Matrix3d* R_WS) {
  const mjtNum* p = data->site_xpos + 3 * layout.site_id;
  const mjtNum* R = data->site_xmat + 9 * layout.site_id;  // row-major
  *p_WS = Eigen::Vector3d(p[0], p[1], p[2]);
  if (R_WS) *R_WS = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R);
}

void ReadBurgerPose(const mjData* data, const KitchenLayout& layout, Eigen::Vector3d* p_WB, Eigen::Matrix3d* R_WB) {
  const mjtNum* p = data->xpos + 3 * layout.burger_body_id;
  const mjtNum* R = data->xmat + 9 * layout.burger_body_id;
  *p_WB = Eigen::Vector3d(p[0], p[1], p[2]);
  if (R_WB) *R_WB = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(R);
}

double BurgerSpeed(const mjModel* model, const mjData* data, const KitchenLayout& layout) {
  const mjtNum* v = data->qvel + model->jnt_dofadr[layout.burger_joint_id];
  return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

namespace {

// The motors' ranges, N m (+-inf where unlimited): the robot as designed.
JointVec<double> CtrlBound(const mjModel* model, const KitchenLayout& layout, int side) {
  JointVec<double> out;
  for (int j = 0; j < kNumArmJoints; ++j) {
    const int a = layout.actuator_id[j];
    out[j] = model->actuator_ctrllimited[a] ? model->actuator_ctrlrange[2 * a + side]
                                            : (side == 0 ? -INFINITY : INFINITY);
  }
  return out;
}

}  // namespace

Tracker::Tracker(const mjModel* model, mjData* data, const KitchenLayout& layout, const JointTrajectory* trajectory,
                 TrackerOptions options)
    : model_(model), data_(data), layout_(layout), trajectory_(trajectory), options_(options),
      controller_(options, trajectory, CtrlBound(model, layout, 0), CtrlBound(model, layout, 1), model->opt.timestep),
      scratch_(MakeData(model)), t0_s_(data->time), noise_(MixSeed(options.sensing.seed)) {
  SPATULA_DEMAND(trajectory_ != nullptr && !trajectory_->empty());
  std::string error;
  SPATULA_DEMAND(options_.IsValid(&error));
  const size_t n = trajectory_->segments().size();
  result_.per_segment.resize(n);
  joint_sq_sum_.assign(n, 0.0);
  site_sq_sum_.assign(n, 0.0);
}

double Tracker::time_s() const { return data_->time - t0_s_; }

void Tracker::Step() {
  // mj_step1 computes positions and velocities of the current state, so the
  // control and the errors below see the same state; mj_step2 integrates.
  mj_step1(model_, data_);
  const double t = time_s();
  const TrajectorySample desired = trajectory_->Sample(t);
  const int segment = trajectory_->SegmentAt(t);

  // The control law on what the controller reads (it knows the latency it
  // is told, not the servo's), applied after the servo's true delay,
  // clamped to the motor's ctrlrange.
  JointVec<double> q_read, qd_read;
  Sense(&q_read, &qd_read);
  const JointVec<double> command = controller_.Command(t, q_read, qd_read);
  pending_.push_back(command);
  while (static_cast<int>(pending_.size()) > options_.sensing.control_delay_steps + 1) pending_.pop_front();
  // Until the first delayed command is due, the motors hold the first one.
  const JointVec<double> applied = pending_.front();
  if (static_cast<int>(pending_.size()) > options_.sensing.control_delay_steps) pending_.pop_front();

  bool any_saturated = false;
  JointVec<double> error_q;
  for (int j = 0; j < kNumArmJoints; ++j) {
    error_q[j] = desired.q[j] - data_->qpos[layout_.qpos_adr[j]];  // the true error, for the statistics
    double u = applied[j];
    const int a = layout_.actuator_id[j];
    const double lo = model_->actuator_ctrlrange[2 * a], hi = model_->actuator_ctrlrange[2 * a + 1];
    if (model_->actuator_ctrllimited[a] && (u <= lo || u >= hi)) {
      u = std::clamp(u, lo, hi);
      ++result_.saturated_steps_per_joint[j];
      any_saturated = true;
    }
    data_->ctrl[a] = u;
  }

  // Blade error of the state the control was computed from.
  for (int j = 0; j < kNumArmJoints; ++j) scratch_->qpos[layout_.qpos_adr[j]] = desired.q[j];
  mj_kinematics(model_, scratch_.get());
  Eigen::Vector3d p_desired, p_actual;
  ReadSitePose(scratch_.get(), layout_, &p_desired, nullptr);
  ReadSitePose(data_, layout_, &p_actual, nullptr);
  const double site_error = (p_desired - p_actual).norm();
  const double joint_error = error_q.cwiseAbs().maxCoeff();

  for (TrackingStats* s : {&result_.overall, &result_.per_segment[segment]}) {
    s->max_joint_error_rad = std::max(s->max_joint_error_rad, joint_error);
    s->max_site_error_m = std::max(s->max_site_error_m, site_error);
    ++s->steps;
    if (any_saturated) ++s->saturated_steps;
  }
  joint_sq_sum_[segment] += error_q.squaredNorm() / kNumArmJoints;
  site_sq_sum_[segment] += site_error * site_error;

  if (t + 1e-9 >= next_record_s_) {
    Record(desired, segment);
    result_.records.back().p_WS_desired = p_desired;
    next_record_s_ += options_.record_period_s;
  }
  mj_step2(model_, data_);
}

void Tracker::Sense(JointVec<double>* q, JointVec<double>* qd) {
  const JointSensing& s = options_.sensing;
  for (int j = 0; j < kNumArmJoints; ++j) {
    double reading = data_->qpos[layout_.qpos_adr[j]];
    if (s.encoder_noise_rad > 0) reading += s.encoder_noise_rad * noise_.Normal();
    if (s.encoder_resolution_rad > 0) reading = s.encoder_resolution_rad * std::round(reading / s.encoder_resolution_rad);
    (*q)[j] = reading;
  }
  if (!s.velocity_from_encoder) {
    for (int j = 0; j < kNumArmJoints; ++j) (*qd)[j] = data_->qvel[layout_.dof_adr[j]];
    return;
  }
  // Backward difference of successive readings through a first-order
  // low-pass; the first reading starts the estimate at the true speed (the
  // arm starts at rest in every trial).
  const double dt = model_->opt.timestep;
  if (!sensed_before_) {
    for (int j = 0; j < kNumArmJoints; ++j) qd_estimate_[j] = data_->qvel[layout_.dof_adr[j]];
    sensed_before_ = true;
  } else {
    const double a = 2 * M_PI * s.velocity_filter_hz * dt;
    const double alpha = a / (1 + a);
    qd_estimate_ += alpha * ((*q - q_read_last_) / dt - qd_estimate_);
  }
  q_read_last_ = *q;
  *qd = qd_estimate_;
}

void Tracker::Record(const TrajectorySample& desired, int segment) {
  TrackRecord r;
  r.t_s = time_s();
  r.segment = segment;
  r.q_desired = desired.q;
  for (int j = 0; j < kNumArmJoints; ++j) r.q[j] = data_->qpos[layout_.qpos_adr[j]];
  ReadSitePose(data_, layout_, &r.p_WS, &r.R_WS);
  ReadBurgerPose(data_, layout_, &r.p_WB, &r.R_WB);
  const mjtNum* v = data_->qvel + model_->jnt_dofadr[layout_.burger_joint_id];  // free joint: linear, world
  r.v_WB = Eigen::Vector3d(v[0], v[1], v[2]);
  result_.records.push_back(r);
}

void Tracker::RunUntil(double t_s, const std::function<void(const mjData*)>& after_step) {
  const double dt = model_->opt.timestep;
  while (time_s() + 0.5 * dt < t_s) {
    Step();
    if (after_step) after_step(data_);
  }
}

TrackingResult Tracker::Result() const {
  TrackingResult out = result_;
  double joint_sq = 0, site_sq = 0;
  for (size_t k = 0; k < out.per_segment.size(); ++k) {
    TrackingStats& s = out.per_segment[k];
    if (s.steps > 0) {
      s.rms_joint_error_rad = std::sqrt(joint_sq_sum_[k] / s.steps);
      s.rms_site_error_m = std::sqrt(site_sq_sum_[k] / s.steps);
    }
    joint_sq += joint_sq_sum_[k];
    site_sq += site_sq_sum_[k];
  }
  if (out.overall.steps > 0) {
    out.overall.rms_joint_error_rad = std::sqrt(joint_sq / out.overall.steps);
    out.overall.rms_site_error_m = std::sqrt(site_sq / out.overall.steps);
  }
  char line[256];
  std::snprintf(line, sizeof line,
                "tracked %d steps: blade error max %.2f mm, RMS %.2f mm; joint error max %.4f rad; "
                "%d steps with a saturated motor",
                out.overall.steps, 1e3 * out.overall.max_site_error_m, 1e3 * out.overall.rms_site_error_m,
                out.overall.max_joint_error_rad, out.overall.saturated_steps);
  out.message = line;
  return out;
}

}  // namespace spatula::sim
