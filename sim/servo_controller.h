#pragma once

#include <deque>

#include "common/joints.h"
#include "sim/trajectory.h"

namespace spatula::sim {

struct TrackerOptions;

/// The arm's control law: from what the controller reads of the joints to
/// the torque it sends, knowing the servo latency it is told
/// (TrackerOptions::compensated_delay_steps, D steps of dt) but never the
/// latency the servo truly has. It has no access to the simulator: the same
/// readings give the same commands whatever the true delay.
///
/// A command sent at step k reaches the motors at step k + D. With D = 0 the
/// law is the plain one, u = u_ff(t) + Kp (q_d(t) - q) + Kd (qd_d(t) - qd).
/// With D > 0 it is written for the instant the command acts, t + D dt:
///  - feed-forward and reference ahead: u_ff(t + D dt), q_d(t + D dt),
///    qd_d(t + D dt), so that the planned torque meets the planned motion;
///  - a Smith predictor for the feedback: the deviation from the plan,
///    delta = q - q_d, is predicted D steps ahead from the reading by
///    integrating (semi-implicit Euler, as the simulator) the feedback
///    torques already sent and not yet applied through a diagonal inertia
///    (model_inertia_kg_m2): delta'' = fb / I. The feed-forward carries the
///    plan's own dynamics, so what is left of the deviation's dynamics is the
///    feedback torque acting on the joint's inertia. The PD law then acts on
///    the predicted deviation, -Kp delta(t + D dt) - Kd delta'(t + D dt).
///    The commands in flight are stored as the motors will apply them
///    (clamped to their range, less the feed-forward they were sent with).
///
/// Why it holds: with the model right, the loop sees its delay-free self
/// (the delay is outside the loop, Smith 1957), and the gains keep the
/// phase margin they have without delay (critically damped PD, 76 degrees
/// at crossover w_c = 2.06 w_n; the wrist's w_c is about 300 rad/s). Without
/// the predictor a delay tau costs w_c tau of margin: at the wrist 4 ms
/// costs 70 degrees, which is why the uncompensated loop fails between 2
/// and 4 ms. With it, what is left is the model's error: a true delay off
/// by e from the one told is a multiplicative error |exp(-j w e) - 1|, and
/// the loop stays stable while it times the delay-free complementary
/// sensitivity |T| (at most 1.16 for these gains, 0.8 at w_c) stays below 1:
/// for e = 3 ms at the wrist the product peaks at about 0.8: stable in a
/// model, shaking on the arm (encoder noise, the speed filter's lag, the
/// wrist's inertia changing with the pose, its motors saturating). So the
/// law detunes: the truth of a cell told D steps lies within about
/// +-0.6 D (industrial: 5 +- 3 ms), and |exp(-j w e) - 1| |T| stays below
/// about 0.45 at every frequency when w_n e <= 0.25: each joint's natural
/// frequency is capped at kRobustness / (D dt) = 0.4 / (D dt), critically
/// damped (told 5 ms: 80 rad/s, softening the wrist 2.6-3.6 times; told 1
/// or 2 ms: 400 or 200 rad/s, above every joint's, no change). The
/// feed-forward, on time, does most of the tracking. A wrong inertia of
/// +-30 % is a factor of at most 0.3 |T| < 0.35.
class ServoController {
 public:
  /// The law of `options` (gains, feed-forward, compensated_delay_steps,
  /// model_inertia_kg_m2; its sensing is not used: the readings come in
  /// already sensed) along `trajectory` (outlives the controller), with the
  /// motors' ranges `ctrl_lo` / `ctrl_hi`, N m, size 6 (+-inf: unlimited).
  /// `dt_s` is the servo period (the simulator's step), s.
  ServoController(const TrackerOptions& options, const JointTrajectory* trajectory, const JointVec<double>& ctrl_lo,
                  const JointVec<double>& ctrl_hi, double dt_s);

  /// The command to send at trajectory time `t_s` (s) from the reading taken
  /// then: `q_read` joint angles, rad, `qd_read` speeds, rad/s, size 6. It
  /// will act from D steps on. Call once per step, in order.
  JointVec<double> Command(double t_s, const JointVec<double>& q_read, const JointVec<double>& qd_read);

  /// w_n D dt at most this when compensating (see above).
  static constexpr double kRobustness = 0.4;

  /// The latency the law compensates, steps.
  int compensated_delay_steps() const { return delay_steps_; }

 private:
  const JointTrajectory* trajectory_;
  JointVec<double> kp_, kd_, inertia_, lo_, hi_;
  bool feed_forward_ = true;
  int delay_steps_ = 0;
  double dt_s_ = 0.001;
  /// Feedback parts of the last D commands as the motors will apply them,
  /// oldest (the next applied) first, N m.
  std::deque<JointVec<double>> in_flight_fb_;
};

}  // namespace spatula::sim
