#include "trials/translate_trial.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test/test_models.h"
#include "trials/trial_record.h"

namespace spatula::trials {
namespace {

using ::testing::HasSubstr;

// Fig. 6-style key points over the grill, blade flat, 5 cm up.
const Eigen::Vector3d kFrom(0.65, -0.30, 0.122);
const Eigen::Vector3d kTo(0.80, -0.10, 0.122);

// The production translate trial (the one `spatula run` uses): plans
// kFrom -> kTo on a blade of friction 0.4, seats the burger, tracks, judges.
TranslateTrialResult Carry(const planner::PlannerOptions& planner, double friction_safety) {
  TranslateTrialOptions options;
  options.waypoints = {kFrom, kTo};
  options.perturbation.blade_friction = 0.4;
  options.planner = planner;
  options.friction_safety = friction_safety;
  return RunTranslateTrial(test::KitchenModelPath(), options);
}

TEST(TranslateTrialTest, WithTheConeTheBurgerRidesToTheTarget) {
  // Planned at the blade's own friction 0.4 the carry rides the cone's
  // boundary and the burger creeps 17 mm in MuJoCo's soft contact; a cone
  // 15 % inside it (0.34, the default share) holds.
  const TranslateTrialResult r = Carry(planner::PlannerOptions{}, TranslateTrialOptions{}.friction_safety);
  ASSERT_EQ(r.status, FlipTrialResult::Status::kOk) << r.message;
  EXPECT_DOUBLE_EQ(r.planner_mu, 0.4 * TranslateTrialOptions{}.friction_safety);
  ASSERT_EQ(r.legs.size(), 1u);
  EXPECT_TRUE(r.legs[0].verdict.success) << r.legs[0].verdict.message;
  EXPECT_LT(r.legs[0].verdict.slip_m, r.legs[0].verdict.max_slip_m) << r.legs[0].verdict.message;
  EXPECT_EQ(r.legs_passed, 1);
  EXPECT_TRUE(r.bad_contacts.empty());
  EXPECT_TRUE(TranslateTrialResultToJson(r)["failed_stage"].is_null());
  // Each leg's planning report names the NLP that solved it.
  ASSERT_EQ(r.planning.size(), 1u);
  EXPECT_FALSE(r.planning[0].transcription.empty());
  EXPECT_FALSE(r.planning[0].warm_started);
}

TEST(TranslateTrialTest, AFastCarryWithoutTheConeMakesTheBurgerSlip) {
  planner::PlannerOptions options;
  options.translate_cone = false;
  options.time_weight = 1e6;  // as fast as the arm allows
  const TranslateTrialResult r = Carry(options, 1.0);
  ASSERT_EQ(r.status, FlipTrialResult::Status::kOk) << r.message;
  ASSERT_EQ(r.legs.size(), 1u);
  EXPECT_FALSE(r.legs[0].verdict.success) << r.legs[0].verdict.message;
  EXPECT_GT(r.legs[0].verdict.slip_m, r.legs[0].verdict.max_slip_m) << r.legs[0].verdict.message;
  EXPECT_EQ(r.legs_passed, 0);
}

// Seated 2 cm back from the blade's centre, the patty's rim is against the
// handle's leg (it comes down to 3 mm above the blade's back part): a bad
// contact, in leg 1, and the trial fails as a collision.
TEST(TranslateTrialTest, ABurgerAgainstTheHandleFailsTheLegAsACollision) {
  TranslateTrialOptions options;
  options.waypoints = {kFrom, kTo};
  options.perturbation.blade_friction = 0.4;
  options.burger_offset_S = Eigen::Vector2d(-0.02, 0);
  const TranslateTrialResult r = RunTranslateTrial(test::KitchenModelPath(), options);
  ASSERT_EQ(r.status, FlipTrialResult::Status::kOk) << r.message;
  ASSERT_FALSE(r.bad_contacts.empty());
  EXPECT_EQ(r.bad_contacts[0].robot_geom, "handle_leg");
  EXPECT_EQ(r.bad_contacts[0].segment, "leg1");
  ASSERT_EQ(r.legs.size(), 1u);
  EXPECT_TRUE(r.legs[0].verdict.collision);
  EXPECT_FALSE(r.legs[0].verdict.success);
  EXPECT_EQ(r.legs_passed, 0);
  const nlohmann::json j = TranslateTrialResultToJson(r);
  EXPECT_EQ(j["failed_stage"], "collision");
  EXPECT_THAT(j["failure"].get<std::string>(), HasSubstr("in leg 1: handle_leg touches burger_"));
}

TEST(TranslateTrialTest, BadInputIsAResultNamingTheValue) {
  TranslateTrialOptions options;
  options.waypoints = {kFrom};
  TranslateTrialResult r = RunTranslateTrial(test::KitchenModelPath(), options);
  EXPECT_EQ(r.status, FlipTrialResult::Status::kBadInput);
  EXPECT_THAT(r.message, HasSubstr("at least 2 waypoints, got 1"));
  options.waypoints = {kFrom, kTo};
  options.friction_safety = 1.5;
  r = RunTranslateTrial(test::KitchenModelPath(), options);
  EXPECT_EQ(r.status, FlipTrialResult::Status::kBadInput);
  EXPECT_THAT(r.message, HasSubstr("friction_safety = 1.5 must be in (0, 1]"));
}

}  // namespace
}  // namespace spatula::trials
