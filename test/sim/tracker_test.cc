#include "sim/tracker.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/contacts.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "test/sim/tracking_fixtures.h"
#include "test/test_models.h"

namespace spatula::sim {
namespace {

using test::SixHingesLayout;
using test::kSixHingesXml;

using ::testing::HasSubstr;

// A trajectory that holds q at rest for T seconds.
NodeTrajectory Constant(const JointVec<double>& q, double T) { return test::Hold(q, T); }

TEST(TrackerTest, PdStepResponseMatchesTheClosedForm) {
  std::string error;
  ModelPtr model = LoadModelFromString(kSixHingesXml, &error);
  ASSERT_NE(model, nullptr) << error;
  DataPtr data = MakeData(model.get());
  const KitchenLayout layout = SixHingesLayout(model.get());

  // I = 0.6 kg m^2; Kp = 60 N m/rad gives w = 10 rad/s; zeta = 0.3.
  constexpr double kInertia = 0.6, kKp = 60, kZeta = 0.3, kStep = 0.5;
  const double w = std::sqrt(kKp / kInertia), kd = 2 * kZeta * w * kInertia;
  TrackerOptions options;
  options.kp_nm_per_rad.setConstant(kKp);
  options.kd_nm_s_per_rad.setConstant(kd);
  JointTrajectory traj;
  traj.Append("hold", Constant(JointVec<double>::Constant(kStep), 2.0));
  Tracker tracker(model.get(), data.get(), layout, &traj, options);

  // Control computed once per 1 ms Euler step: errors of order w dt = 1 % of
  // the step (measured 0.45 %, 0.0023 rad).
  constexpr double kClosedFormTol = 0.01 * kStep;
  const double wd = w * std::sqrt(1 - kZeta * kZeta);
  double worst = 0;
  for (int i = 0; i < 2000; ++i) {
    tracker.Step();
    const double t = tracker.time_s();
    const double expected =
        kStep * (1 - std::exp(-kZeta * w * t) * (std::cos(wd * t) + kZeta * w / wd * std::sin(wd * t)));
    worst = std::max(worst, std::abs(data->qpos[0] - expected));
  }
  RecordProperty("worst_error_rad", std::to_string(worst));
  EXPECT_LT(worst, kClosedFormTol);
}

TEST(TrackerTest, SaturationIsCountedAndControlsClamped) {
  std::string error;
  ModelPtr model = LoadModelFromString(kSixHingesXml, &error);
  ASSERT_NE(model, nullptr) << error;
  for (int a = 0; a < 6; ++a) {
    model->actuator_ctrllimited[a] = 1;
    model->actuator_ctrlrange[2 * a] = -1;
    model->actuator_ctrlrange[2 * a + 1] = 1;
  }
  DataPtr data = MakeData(model.get());
  JointTrajectory traj;
  traj.Append("hold", Constant(JointVec<double>::Constant(1.0), 0.1));
  Tracker tracker(model.get(), data.get(), SixHingesLayout(model.get()), &traj, TrackerOptions{});
  tracker.RunUntil(0.1);
  EXPECT_LE(std::abs(data->ctrl[0]), 1.0);
  const TrackingResult r = tracker.Result();
  EXPECT_EQ(r.overall.saturated_steps, 100);
  EXPECT_EQ(r.saturated_steps_per_joint[5], 100);
  EXPECT_THAT(r.message, HasSubstr("100 steps with a saturated motor"));
}

// A feed-forward ramp u(t) = t N m with no feedback: the motors apply the
// command computed `control_delay_steps` steps earlier.
TEST(TrackerTest, ControlDelayAppliesTheCommandOfEarlierSteps) {
  std::string error;
  ModelPtr model = LoadModelFromString(kSixHingesXml, &error);
  ASSERT_NE(model, nullptr) << error;
  constexpr int kDelaySteps = 2;
  constexpr double kDtS = 0.001;
  for (int delay : {0, kDelaySteps}) {
    DataPtr data = MakeData(model.get());
    NodeTrajectory ramp = Constant(JointVec<double>::Zero(), 1.0);
    ramp.u.row(1).setConstant(1.0);  // linear between the nodes: u = t
    JointTrajectory traj;
    traj.Append("ramp", ramp);
    TrackerOptions options;
    options.kp_nm_per_rad.setZero();
    options.kd_nm_s_per_rad.setZero();
    options.sensing.control_delay_steps = delay;
    Tracker tracker(model.get(), data.get(), SixHingesLayout(model.get()), &traj, options);
    for (int k = 0; k < 50; ++k) {
      tracker.Step();
      // Step k computed u(k dt) and applied the one from step k - delay (the
      // first command until then).
      const double expected = std::max(0, k - delay) * kDtS;
      ASSERT_NEAR(data->ctrl[0], expected, 1e-12) << "step " << k << ", delay " << delay;
    }
  }
}

// Pure proportional control on a reading with white noise: the command's
// spread about Kp times the true error is Kp times the encoder's sigma.
TEST(TrackerTest, EncoderNoiseReachesTheCommandWithItsSigma) {
  std::string error;
  ModelPtr model = LoadModelFromString(kSixHingesXml, &error);
  ASSERT_NE(model, nullptr) << error;
  DataPtr data = MakeData(model.get());
  const KitchenLayout layout = SixHingesLayout(model.get());
  constexpr double kKp = 1000, kSigmaRad = 1e-4;
  JointTrajectory traj;
  traj.Append("hold", Constant(JointVec<double>::Zero(), 2.0));
  TrackerOptions options;
  options.kp_nm_per_rad.setConstant(kKp);
  options.kd_nm_s_per_rad.setConstant(60);
  options.feed_forward = false;
  options.sensing.encoder_noise_rad = kSigmaRad;
  options.sensing.seed = 7;
  Tracker tracker(model.get(), data.get(), layout, &traj, options);
  double sum = 0, sum_sq = 0;
  constexpr int kSteps = 2000;
  for (int k = 0; k < kSteps; ++k) {
    const double q = data->qpos[0], qd = data->qvel[0];
    tracker.Step();
    // What the command would be on exact readings; the rest is noise.
    const double noise = data->ctrl[0] - (kKp * (0 - q) + 60 * (0 - qd));
    sum += noise;
    sum_sq += noise * noise;
  }
  const double mean = sum / kSteps, sigma = std::sqrt(sum_sq / kSteps - mean * mean);
  // 2000 samples: the sample sigma is within 5 % of the true one (3.2 sigma
  // of its own spread), the mean within 4 standard errors of zero.
  EXPECT_NEAR(sigma, kKp * kSigmaRad, 0.05 * kKp * kSigmaRad);
  EXPECT_NEAR(mean, 0, 4 * kKp * kSigmaRad / std::sqrt(kSteps));
}

// Speeds from encoder differences follow the true speed of a moving joint
// within the low-pass filter's lag.
TEST(TrackerTest, VelocityFromTheEncoderFollowsTheTrueSpeed) {
  std::string error;
  ModelPtr model = LoadModelFromString(kSixHingesXml, &error);
  ASSERT_NE(model, nullptr) << error;
  const KitchenLayout layout = SixHingesLayout(model.get());
  // Tracks a 1 rad ramp over 1 s with a stiff PD on exact, then on
  // estimated speeds: the two runs end within a small fraction of each other.
  NodeTrajectory ramp = Constant(JointVec<double>::Zero(), 1.0);
  ramp.q.row(1).setConstant(1.0);
  ramp.qd.setConstant(1.0);
  JointTrajectory traj;
  traj.Append("ramp", ramp);
  // Run 0 reads exact speeds, run 1 estimates them through the default
  // filter, run 2 through a 2 Hz one (so slow that the damping acts late).
  double end_q[3] = {0, 0, 0};
  for (int run = 0; run < 3; ++run) {
    DataPtr data = MakeData(model.get());
    TrackerOptions options;
    options.kp_nm_per_rad.setConstant(400);
    options.kd_nm_s_per_rad.setConstant(30);
    options.sensing.velocity_from_encoder = run > 0;
    if (run == 2) options.sensing.velocity_filter_hz = 2;
    Tracker tracker(model.get(), data.get(), layout, &traj, options);
    tracker.RunUntil(0.3);
    end_q[run] = data->qpos[0];
  }
  constexpr double kLagTolRad = 0.002;
  EXPECT_NEAR(end_q[1], end_q[0], kLagTolRad);
  EXPECT_GT(std::abs(end_q[2] - end_q[0]), 5 * kLagTolRad);
  EXPECT_GT(end_q[0], 0.2);
}

TEST(TrackerTest, BadSensingIsRejectedWithTheValue) {
  TrackerOptions options;
  std::string error;
  options.sensing.control_delay_steps = -1;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("control_delay_steps = -1 must be in [0, 50]"));
  options.sensing = JointSensing{};
  options.sensing.encoder_noise_rad = 1;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("encoder_noise_rad = 1 rad must be in [0, 0.01]"));
}

TEST(TrackerTest, BadGainsAreRejectedWithTheValue) {
  TrackerOptions options;
  options.kp_nm_per_rad[2] = -5;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("kp[2] = -5"));
  options = TrackerOptions{};
  options.record_period_s = 0;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("record_period_s = 0"));
}

// A smooth (minimum-jerk) move from home with mj_inverse's torques as the
// plan, tracked in the kitchen: the blade must follow it closely.
TEST(TrackerTest, TracksASmoothMoveWithTheBladeWithinHalfAMillimetre) {
  std::string error;
  ModelPtr model = LoadModelFromFile(test::KitchenModelPath(), &error);
  ASSERT_NE(model, nullptr) << error;
  KitchenLayout layout;
  ASSERT_TRUE(ResolveKitchenLayout(model.get(), "kitchen.xml", &layout, &error)) << error;
  DataPtr data = MakeData(model.get());
  mj_resetDataKeyframe(model.get(), data.get(), layout.home_key_id);
  mj_forward(model.get(), data.get());

  JointVec<double> delta;
  delta << 0.4, -0.1, 0.15, 0.3, 0.3, 0.5;
  constexpr double kT = 1.0;
  const NodeTrajectory n = test::MinimumJerkMove(model.get(), layout, data.get(), delta, kT);
  JointTrajectory traj;
  traj.Append("go_to", n);
  Tracker tracker(model.get(), data.get(), layout, &traj, TrackerOptions{});
  const ContactClassifier contacts(model.get(), layout);
  BadContactLog bad;
  tracker.RunUntil(kT + 0.2, [&](const mjData* d) { bad.Add(contacts.Classify(d, tracker.time_s()).bad); });
  const TrackingResult r = tracker.Result();
  RecordProperty("max_blade_error_mm", std::to_string(1e3 * r.overall.max_site_error_m));
  RecordProperty("rms_blade_error_mm", std::to_string(1e3 * r.overall.rms_site_error_m));

  // Measured 0.024 mm max (0.015 mm RMS): Hermite interpolation of the
  // minimum-jerk nodes differs slightly from the quintic the torques were
  // computed for, and the feed-forward is linear between nodes. 0.5 mm
  // leaves a 20x margin and is half the ~1 mm the gains are chosen for.
  constexpr double kBladeTolM = 0.0005;
  EXPECT_LT(r.overall.max_site_error_m, kBladeTolM) << r.message;
  EXPECT_EQ(r.overall.saturated_steps, 0) << r.message;
  EXPECT_TRUE(bad.contacts().empty());
  EXPECT_EQ(r.records.size(), 120u);  // 1.2 s at 10 ms
}

}  // namespace
}  // namespace spatula::sim
