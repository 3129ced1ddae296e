#include "sim/servo_controller.h"

#include <cmath>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/demand.h"

#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "sim/tracker.h"
#include "test/sim/tracking_fixtures.h"
#include "test/test_models.h"

namespace spatula::sim {
namespace {

using ::testing::HasSubstr;

// The six hinges (0.6 kg m^2 each) with wrist-like gains: w_n = 150 rad/s,
// critically damped, so that the loop crosses over near 310 rad/s as the
// kitchen arm's wrist does, and a few milliseconds of delay matter.
constexpr double kHingeInertia = 0.6, kWn = 150;
TrackerOptions WristLikeOptions(int true_delay_steps, int told_delay_steps) {
  TrackerOptions options;
  options.kp_nm_per_rad.setConstant(kHingeInertia * kWn * kWn);
  options.kd_nm_s_per_rad.setConstant(2 * kHingeInertia * kWn);
  options.model_inertia_kg_m2.setConstant(kHingeInertia);
  options.sensing.control_delay_steps = true_delay_steps;
  options.compensated_delay_steps = told_delay_steps;
  return options;
}

// The largest joint error tracking a 0.5 rad minimum-jerk move of every
// hinge over 0.5 s and 0.2 s of hold, rad; the motors limited to +-100 N m
// (an unstable loop then cycles instead of diverging).
double MaxHingeError(const TrackerOptions& options) {
  std::string error;
  ModelPtr model = LoadModelFromString(test::kSixHingesXml, &error);
  SPATULA_DEMAND(model != nullptr);
  for (int a = 0; a < 6; ++a) {
    model->actuator_ctrllimited[a] = 1;
    model->actuator_ctrlrange[2 * a] = -100;
    model->actuator_ctrlrange[2 * a + 1] = 100;
  }
  DataPtr data = MakeData(model.get());
  const KitchenLayout layout = test::SixHingesLayout(model.get());
  JointTrajectory traj;
  traj.Append("move", test::MinimumJerkMove(model.get(), layout, data.get(), JointVec<double>::Constant(0.5), 0.5));
  Tracker tracker(model.get(), data.get(), layout, &traj, options);
  tracker.RunUntil(0.7);
  return tracker.Result().overall.max_joint_error_rad;
}

TEST(ServoControllerTest, ToldTheTrueDelayTheLoopTracksAsWithoutDelay) {
  const double none = MaxHingeError(WristLikeOptions(0, 0));
  const double uncompensated = MaxHingeError(WristLikeOptions(6, 0));
  const double compensated = MaxHingeError(WristLikeOptions(6, 6));
  RecordProperty("no_delay_rad", std::to_string(none));
  RecordProperty("uncompensated_rad", std::to_string(uncompensated));
  RecordProperty("compensated_rad", std::to_string(compensated));
  // 6 ms at w_c = 310 rad/s costs 107 degrees of a 76 degree margin: the
  // plain loop is unstable and cycles on the motors' limits, +-100 N m on
  // 0.6 kg m^2 at about 200 rad/s: some 100 / (0.6 200^2) = 4 mrad
  // (measured 7.3 mrad; 0.17 mrad compensated, detuned to w_n = 67 rad/s;
  // 0.07 mrad without delay).
  constexpr double kUnstableRad = 0.003;
  EXPECT_GT(uncompensated, kUnstableRad);
  // Compensated, the feed-forward meets the motion and the predictor keeps
  // the loop as damped as without delay: within a few times the delay-free
  // error (the feed-forward's linear interpolation between nodes).
  EXPECT_LT(compensated, 5 * none + 1e-4);
}

TEST(ServoControllerTest, ADelayThreeMillisecondsOffTheToldOneStaysStable) {
  // Told the middle of 2-8 ms, the truth at either end.
  const double told = MaxHingeError(WristLikeOptions(5, 5));
  // Measured 0.18 mrad at 2 ms, 0.20 mrad at 8 ms (0.51 mrad at 2 ms before
  // the detuning: lightly damped).
  for (int truth : {2, 8}) {
    const double off = MaxHingeError(WristLikeOptions(truth, 5));
    RecordProperty("true_" + std::to_string(truth) + "_rad", std::to_string(off));
    EXPECT_LT(off, 1e-3) << "true delay " << truth << " ms, told 5 ms; told the truth: " << told;
  }
}

// The law's command depends on the readings and on the latency it is told,
// never on the servo's true delay: a run with a true delay of 8 steps, told
// 5, replayed through a controller of its own from the same readings gives
// the very commands the motors applied, 8 steps later.
TEST(ServoControllerTest, CommandsDependOnTheReadingsAndTheToldLatencyOnly) {
  std::string error;
  ModelPtr model = LoadModelFromString(test::kSixHingesXml, &error);
  ASSERT_NE(model, nullptr) << error;
  DataPtr data = MakeData(model.get());
  const KitchenLayout layout = test::SixHingesLayout(model.get());
  JointTrajectory traj;
  traj.Append("move", test::MinimumJerkMove(model.get(), layout, data.get(), JointVec<double>::Constant(0.5), 0.3));
  constexpr int kTrueDelay = 8, kTold = 5, kSteps = 400;
  const TrackerOptions options = WristLikeOptions(kTrueDelay, kTold);
  Tracker tracker(model.get(), data.get(), layout, &traj, options);
  // Exact sensing: the reading is the state before the step.
  std::vector<JointVec<double>> q(kSteps), qd(kSteps), applied(kSteps);
  std::vector<double> t(kSteps);
  for (int k = 0; k < kSteps; ++k) {
    t[k] = tracker.time_s();
    for (int j = 0; j < 6; ++j) {
      q[k][j] = data->qpos[j];
      qd[k][j] = data->qvel[j];
    }
    tracker.Step();
    for (int j = 0; j < 6; ++j) applied[k][j] = data->ctrl[j];
  }
  const JointVec<double> unlimited = JointVec<double>::Constant(INFINITY);
  auto replay = [&](int told) {
    TrackerOptions o = options;
    o.compensated_delay_steps = told;
    ServoController law(o, &traj, -unlimited, unlimited, model->opt.timestep);
    std::vector<JointVec<double>> out;
    for (int k = 0; k < kSteps; ++k) out.push_back(law.Command(t[k], q[k], qd[k]));
    return out;
  };
  const std::vector<JointVec<double>> told = replay(kTold);
  for (int k = kTrueDelay; k < kSteps; ++k) {
    ASSERT_EQ(applied[k], told[k - kTrueDelay]) << "step " << k;
  }
  // A law told the true delay would have sent other commands.
  const std::vector<JointVec<double>> truth = replay(kTrueDelay);
  EXPECT_NE(applied[kSteps / 2], truth[kSteps / 2 - kTrueDelay]);
}

// The kitchen arm (its wrist crosses over near 300 rad/s) on a smooth move
// from home with mj_inverse's torques, behind a 6 ms servo.
double KitchenBladeError(int true_delay_steps, int told_delay_steps) {
  std::string error;
  ModelPtr model = LoadModelFromFile(test::KitchenModelPath(), &error);
  SPATULA_DEMAND(model != nullptr);
  KitchenLayout layout;
  SPATULA_DEMAND(ResolveKitchenLayout(model.get(), "kitchen.xml", &layout, &error));
  DataPtr data = MakeData(model.get());
  mj_resetDataKeyframe(model.get(), data.get(), layout.home_key_id);
  mj_forward(model.get(), data.get());
  JointVec<double> delta;
  delta << 0.4, -0.1, 0.15, 0.3, 0.3, 0.5;
  JointTrajectory traj;
  traj.Append("go_to", test::MinimumJerkMove(model.get(), layout, data.get(), delta, 1.0));
  TrackerOptions options;
  options.sensing.control_delay_steps = true_delay_steps;
  options.compensated_delay_steps = told_delay_steps;
  Tracker tracker(model.get(), data.get(), layout, &traj, options);
  tracker.RunUntil(1.2);
  return tracker.Result().overall.max_site_error_m;
}

TEST(ServoControllerTest, TheKitchenArmBehindASixMillisecondServoTracksWhenTold) {
  const double uncompensated = KitchenBladeError(6, 0);
  const double compensated = KitchenBladeError(6, 6);
  RecordProperty("uncompensated_mm", std::to_string(1e3 * uncompensated));
  RecordProperty("compensated_mm", std::to_string(1e3 * compensated));
  // The gains are chosen for a blade within about 1 mm (measured 0.025 mm
  // compensated, 11.7 mm without).
  constexpr double kBladeTolM = 0.001;
  EXPECT_LT(compensated, kBladeTolM);
  EXPECT_GT(uncompensated, 5 * kBladeTolM);
}

TEST(ServoControllerTest, BadCompensationIsRejectedWithTheValue) {
  TrackerOptions options;
  std::string error;
  options.compensated_delay_steps = 51;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("compensated_delay_steps = 51 must be in [0, 50]"));
  options = TrackerOptions{};
  options.model_inertia_kg_m2[4] = 0;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("model_inertia_kg_m2[4] = 0 kg m^2 must be finite and > 0"));
}

}  // namespace
}  // namespace spatula::sim
