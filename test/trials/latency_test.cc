// A flip behind a slow servo: the controller compensates the latency the
// robot is told (sim/servo_controller.h), and the landing aim's forward model
// runs behind it too. Each trial senses as `industrial` does (encoder noise
// 5e-5 rad, speeds from encoder differences); everything else is ideal.
#include "trials/flip_trial.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test/test_models.h"
#include "trials/trial_record.h"

namespace spatula::trials {
namespace {

// Table I, row 8.
const Eigen::Vector3d kBurger(0.73, -0.18, 0.072);

nlohmann::json Trial(int true_delay_steps, int told_delay_steps) {
  FlipTrialOptions options;
  options.burger_p_W = kBurger;
  options.belief.control_delay_steps = told_delay_steps;
  options.tracker.sensing.control_delay_steps = true_delay_steps;
  options.tracker.sensing.encoder_noise_rad = 5e-5;
  options.tracker.sensing.encoder_resolution_rad = 2 * M_PI / (1 << 20);
  options.tracker.sensing.velocity_from_encoder = true;
  options.tracker.sensing.seed = 3;
  const FlipTrialResult r = RunFlipTrial(test::KitchenModelPath(), options);
  EXPECT_EQ(r.status, FlipTrialResult::Status::kOk) << r.message;
  return TrialResultToJson(r);
}

bool Flipped(const nlohmann::json& j) { return j["chain"]["flip"].get<bool>(); }

// 6 ms costs the wrist's loop more phase than it has (it crosses over near
// 300 rad/s): untold, the arm shakes and the chain fails; told, it flips.
TEST(LatencyTest, BehindASixMillisecondServoTheFlipNeedsTheLatencyTold) {
  const nlohmann::json told = Trial(6, 6);
  EXPECT_TRUE(Flipped(told)) << told.dump(2);
  const nlohmann::json untold = Trial(6, 0);
  EXPECT_FALSE(Flipped(untold)) << untold.dump(2);
}

// Told industrial's nominal 5 ms, the truth anywhere in its 2-8 ms.
TEST(LatencyTest, ToldFiveMillisecondsTheFlipHoldsFromTwoToEight) {
  for (int truth : {2, 8}) {
    const nlohmann::json j = Trial(truth, 5);
    EXPECT_TRUE(Flipped(j)) << "true delay " << truth << " ms: " << j.dump(2);
    EXPECT_EQ(j["belief"]["control_delay_steps"], 5);
  }
}

}  // namespace
}  // namespace spatula::trials
