#include "sim/servo_controller.h"

#include <algorithm>

#include "common/demand.h"
#include "sim/tracker.h"

namespace spatula::sim {

ServoController::ServoController(const TrackerOptions& options, const JointTrajectory* trajectory,
                                 const JointVec<double>& ctrl_lo, const JointVec<double>& ctrl_hi, double dt_s)
    : trajectory_(trajectory), kp_(options.kp_nm_per_rad), kd_(options.kd_nm_s_per_rad),
      inertia_(options.model_inertia_kg_m2), lo_(ctrl_lo), hi_(ctrl_hi), feed_forward_(options.feed_forward),
      delay_steps_(options.compensated_delay_steps), dt_s_(dt_s) {
  SPATULA_DEMAND(trajectory_ != nullptr && !trajectory_->empty() && dt_s_ > 0 && delay_steps_ >= 0);
  // Detune for the error in the delay: each joint's natural frequency at
  // most kRobustness / (D dt), critically damped as before.
  if (delay_steps_ > 0) {
    const double wn_max = kRobustness / (delay_steps_ * dt_s_);
    for (int j = 0; j < kNumJoints; ++j) {
      if (kp_[j] > inertia_[j] * wn_max * wn_max) {
        kp_[j] = inertia_[j] * wn_max * wn_max;
        kd_[j] = std::min(kd_[j], 2 * inertia_[j] * wn_max);
      }
    }
  }
  // Nothing is in flight yet: the arm starts at rest on the plan's start.
  in_flight_fb_.assign(delay_steps_, JointVec<double>::Zero());
}

JointVec<double> ServoController::Command(double t_s, const JointVec<double>& q_read,
                                          const JointVec<double>& qd_read) {
  const TrajectorySample now = trajectory_->Sample(t_s);
  if (delay_steps_ == 0) {
    // No latency told: the plain law, written as the original controller
    // (q_d - q) so that it is that controller to the last bit.
    JointVec<double> command;
    for (int j = 0; j < kNumJoints; ++j) {
      command[j] = kp_[j] * (now.q[j] - q_read[j]) + kd_[j] * (now.qd[j] - qd_read[j]);
      if (feed_forward_) command[j] += now.u[j];
    }
    return command;
  }

  // The deviation from the plan now, as read.
  JointVec<double> delta = q_read - now.q;
  JointVec<double> delta_dot = qd_read - now.qd;

  // Smith predictor: the deviation when this command acts, D steps on,
  // driven by the feedback torques already in flight (each applied for one
  // step, in order), through the joints' inertia.
  for (const JointVec<double>& fb : in_flight_fb_) {
    delta_dot += dt_s_ * fb.cwiseQuotient(inertia_);
    delta += dt_s_ * delta_dot;
  }

  // The plan at the instant the command acts, and the PD law on the
  // predicted deviation.
  const double t_act_s = t_s + delay_steps_ * dt_s_;
  const TrajectorySample acting = trajectory_->Sample(t_act_s);
  const JointVec<double> ff = feed_forward_ ? acting.u : JointVec<double>::Zero();
  JointVec<double> command = ff;
  command.noalias() -= kp_.cwiseProduct(delta) + kd_.cwiseProduct(delta_dot);
  // Book the command as the motors will apply it: clamped, less its
  // feed-forward.
  in_flight_fb_.push_back(command.cwiseMax(lo_).cwiseMin(hi_) - ff);
  in_flight_fb_.pop_front();
  return command;
}

}  // namespace spatula::sim
