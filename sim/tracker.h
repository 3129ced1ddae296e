#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "common/joints.h"
#include "common/random.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "sim/servo_controller.h"
#include "sim/trajectory.h"

namespace spatula::sim {

/// What the controller measures of the arm, and when: a real arm reads its
/// joint encoders (noisy, quantised), estimates speeds from them, and applies
/// a command a servo cycle or two after the reading it was computed from.
/// Everything is off by default: the controller then reads the simulator's
/// exact state and acts on it at once.
struct JointSensing {
  /// White noise on each joint angle reading, one sigma, rad.
  double encoder_noise_rad = 0;
  /// Quantisation step of the encoder, rad (0: none).
  double encoder_resolution_rad = 0;
  /// Speeds estimated from successive readings (backward difference through
  /// a first-order low-pass of cutoff velocity_filter_hz) instead of read
  /// exactly.
  bool velocity_from_encoder = false;
  double velocity_filter_hz = 250;
  /// The command computed from one reading is applied this many simulator
  /// steps later (1 ms steps: a 1 kHz loop with 1-2 ms of delay). The
  /// servo's true delay: the control law never sees it
  /// (TrackerOptions::compensated_delay_steps is what it is told).
  int control_delay_steps = 0;
  /// Seed of the encoder noise.
  uint64_t seed = 1;
  bool IsValid(std::string* error) const;
};

/// Per-joint PD tracking with optional torque feed-forward:
/// ctrl = u_ff(t) + Kp (q_d - q) + Kd (qd_d - qd), clamped to the motor's
/// ctrlrange; with a compensated latency, the same law written for the
/// instant the command acts (sim/servo_controller.h).
struct TrackerOptions {
  /// Proportional gains, size 6, N m / rad. Stiff enough that with the
  /// planned torque as feed-forward the blade stays within about 1 mm; the
  /// wrist gains are lower because its motors saturate at 20 / 10 N m.
  JointVec<double> kp_nm_per_rad =
      (JointVec<double>() << 2000, 2000, 1000, 300, 300, 100).finished();
  /// Derivative gains, size 6, N m s / rad: 2 sqrt(Kp I), critical damping,
  /// with I the diagonal of the mass matrix at the home keyframe, armature
  /// included (0.64, 1.64, 0.62, 0.018, 0.019, 0.0043 kg m^2). Explicit in the
  /// 1 ms step, Kd dt / I stays below 0.31 (stable below 2).
  JointVec<double> kd_nm_s_per_rad =
      (JointVec<double>() << 72, 115, 50, 4.7, 4.8, 1.3).finished();
  bool feed_forward = true;       ///< add the planned torque u(t)
  /// The servo latency the controller is told and compensates, 1 ms steps
  /// (feed-forward ahead and a Smith predictor, sim/servo_controller.h);
  /// 0: the plain law. The true delay is sensing.control_delay_steps.
  int compensated_delay_steps = 0;
  /// The predictor's inertia per joint, kg m^2, size 6: the diagonal of the
  /// mass matrix at the home keyframe, armature included (as for Kd).
  JointVec<double> model_inertia_kg_m2 =
      (JointVec<double>() << 0.64, 1.64, 0.62, 0.018, 0.019, 0.0043).finished();
  double record_period_s = 0.01;  ///< one TrackRecord every this many seconds
  JointSensing sensing;           ///< what the PD law reads (exact by default)
  bool IsValid(std::string* error) const;
};

/// One recorded instant of a tracked run. World frame W, spatula site S, burger body B.
struct TrackRecord {
  double t_s = 0;  ///< trajectory time, s
  JointVec<double> q_desired = JointVec<double>::Zero();  ///< rad
  JointVec<double> q = JointVec<double>::Zero();          ///< rad
  Eigen::Vector3d p_WS_desired = Eigen::Vector3d::Zero();  ///< planned blade centre, m, world
  Eigen::Vector3d p_WS = Eigen::Vector3d::Zero();          ///< actual blade centre, m, world
  Eigen::Matrix3d R_WS = Eigen::Matrix3d::Identity();      ///< actual blade orientation
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();          ///< burger centre, m, world
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();      ///< burger orientation
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();          ///< burger centre velocity, m/s, world
  int segment = -1;  ///< index into JointTrajectory::segments()
};

/// Tracking errors over a stretch of steps (every simulator step counts).
struct TrackingStats {
  double max_joint_error_rad = 0;  ///< largest |q_d - q| over joints and steps
  double rms_joint_error_rad = 0;  ///< RMS over joints and steps
  double max_site_error_m = 0;     ///< largest |p_WS_desired - p_WS|
  double rms_site_error_m = 0;
  int steps = 0;
  int saturated_steps = 0;  ///< steps with at least one motor at its ctrlrange
};

/// What a tracked run did.
struct TrackingResult {
  TrackingStats overall;
  std::vector<TrackingStats> per_segment;  ///< one per trajectory segment; steps after the end go to the last
  std::array<int, kNumArmJoints> saturated_steps_per_joint{};
  std::vector<TrackRecord> records;
  std::string message;  ///< one line: errors and saturation
};

/// The current blade-centre pose and burger pose of `data` (after mj_kinematics
/// or a step), world frame.
void ReadSitePose(const mjData* data, const KitchenLayout& layout, Eigen::Vector3d* p_WS, Eigen::Matrix3d* R_WS);
void ReadBurgerPose(const mjData* data, const KitchenLayout& layout, Eigen::Vector3d* p_WB, Eigen::Matrix3d* R_WB);
/// The burger centre's speed in `data`, m/s (its free joint's linear velocity).
double BurgerSpeed(const mjModel* model, const mjData* data, const KitchenLayout& layout);

/// Drives the arm of `data` through its motors along `trajectory`, one
/// simulator step at a time. The arm is never moved by writing qpos/qvel
/// (that breaks the contact physics). Trajectory time 0 is data->time when
/// the tracker is built. `model`, `data`, `trajectory` must outlive it.
class Tracker {
 public:
  Tracker(const mjModel* model, mjData* data, const KitchenLayout& layout, const JointTrajectory* trajectory,
          TrackerOptions options);

  /// Sets the motors from the PD law and takes one mj_step.
  void Step();
  /// Steps until the trajectory time reaches `t_s`; calls `after_step` (if
  /// set) after each step.
  void RunUntil(double t_s, const std::function<void(const mjData*)>& after_step = {});
  /// Trajectory time now, s.
  double time_s() const;
  /// Errors, saturation and records so far.
  TrackingResult Result() const;

 private:
  void Record(const TrajectorySample& desired, int segment);
  /// The joint angles and speeds the controller reads now (JointSensing).
  void Sense(JointVec<double>* q, JointVec<double>* qd);
  const mjModel* model_;
  mjData* data_;
  KitchenLayout layout_;
  const JointTrajectory* trajectory_;
  TrackerOptions options_;
  ServoController controller_;  ///< the control law: readings in, commands out
  DataPtr scratch_;  ///< for the desired blade pose (forward kinematics of q_d)
  double t0_s_ = 0;
  double next_record_s_ = 0;
  TrackingResult result_;
  std::vector<double> joint_sq_sum_, site_sq_sum_;  ///< per segment, for the RMS
  RandomStream noise_;
  bool sensed_before_ = false;
  JointVec<double> q_read_last_ = JointVec<double>::Zero();  ///< previous reading, rad
  JointVec<double> qd_estimate_ = JointVec<double>::Zero();  ///< filtered speed estimate, rad/s
  std::deque<JointVec<double>> pending_;  ///< commands not yet applied, oldest first, N m
};

}  // namespace spatula::sim
