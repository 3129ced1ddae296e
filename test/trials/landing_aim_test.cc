#include "trials/landing_aim.h"
#include "trials/collocation_planner.h"

#include <cmath>
#include <memory>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "sim/model_loader.h"
#include "trials/planner_world.h"
#include "trials/flip_trial.h"
#include "sim/track_and_judge.h"
#include "test/test_models.h"

namespace spatula::trials {
namespace {
using namespace spatula::sim;

using ::testing::HasSubstr;

// Table I, row 2, at the nominal grill height (as in trial_test.cc).
const Eigen::Vector3d kTableIBurger(0.75, 0.0, 0.072);

void ExpectLandedUpsideDownWithinTheMargin(const FlipTrialResult& r) {
  ASSERT_EQ(r.status, FlipTrialResult::Status::kOk) << r.message;
  EXPECT_TRUE(r.scoop.success) << r.scoop.message;
  EXPECT_TRUE(r.pickup.success) << r.pickup.message;
  ASSERT_TRUE(r.judged_flip);
  EXPECT_LT(r.flip.top_face_z, FlipCriteria{}.max_top_face_z) << r.flip.message;
  EXPECT_LE(std::abs(r.flip.offset_x_m), FlipCriteria{}.landing_margin_m) << r.flip.message;
  EXPECT_LE(std::abs(r.flip.offset_y_m), FlipCriteria{}.landing_margin_m) << r.flip.message;
  EXPECT_TRUE(r.flip.success) << r.flip.message;
  EXPECT_TRUE(r.flip.paper_success) << r.flip.paper_message;
}

// The whole loop as a trial runs it: plan, aim with the forward model, track
// in MuJoCo, judge. Measured: lands 1-2 mm from the spot after one replan.
TEST(LandingAimTest, FullTrialAtTableILocationLandsUpsideDownWithinTheMargin) {
  FlipTrialOptions options;
  options.burger_p_W = kTableIBurger;
  const FlipTrialResult r = RunFlipTrial(test::KitchenModelPath(), options);
  ExpectLandedUpsideDownWithinTheMargin(r);

  const LandingAimReport& aim = r.landing_aim;
  ASSERT_TRUE(aim.ran) << aim.message;
  ASSERT_EQ(aim.predicted_miss_W.size(), static_cast<size_t>(aim.replans) + 1);
  ASSERT_EQ(aim.predicted_flipped.size(), aim.predicted_miss_W.size());
  EXPECT_LE(aim.replans, options.landing_aim.max_replans);
  EXPECT_GT(aim.wall_time_s, 0.0);
  // Replans and forward simulations are timed apart, and the trial's total
  // planning time counts the replans.
  EXPECT_GT(aim.forward_model_s, 0.0);
  EXPECT_NEAR(aim.forward_model_s + aim.solve_time_s, aim.wall_time_s, 1e-9);
  if (aim.replans > 0) {
    EXPECT_GT(aim.solve_time_s, 0.0);
  }
  EXPECT_DOUBLE_EQ(r.total_solve_time_s(), r.plan_solve_time_s + aim.solve_time_s);
  // The nominal world is this trial's world (no perturbation): the miss of
  // the kept plan, predicted there, is within the tolerance, and the trial
  // lands near the prediction (the simulations differ only by solver warm
  // starts: measured 1 mm apart).
  Eigen::Vector2d best = aim.predicted_miss_W.front();
  for (const Eigen::Vector2d& m : aim.predicted_miss_W) {
    if (m.cwiseAbs().maxCoeff() < best.cwiseAbs().maxCoeff()) best = m;
  }
  EXPECT_LE(best.cwiseAbs().maxCoeff(), options.landing_aim.tolerance_m);
  constexpr double kPredictionTolM = 0.01;
  EXPECT_NEAR(r.flip.offset_x_m, best.x(), kPredictionTolM);
  EXPECT_NEAR(r.flip.offset_y_m, best.y(), kPredictionTolM);
  // The burger sits about where the planner assumes it rides: within 1 cm
  // sideways and along the blade (over Table I it seats 2.5-4.1 cm ahead of
  // the blade centre; the planner assumes 3; the forward model's aim
  // absorbs the difference).
  constexpr double kSeatTolM = 0.01, kSeatAlongTolM = 0.01;
  EXPECT_NEAR(aim.p_SB_after_pickup.x(), planner::PlannerOptions{}.flip_burger_on_blade_S.x(), kSeatAlongTolM);
  EXPECT_NEAR(aim.p_SB_after_pickup.y(), 0.0, kSeatTolM);
}

// The planner's ballistic aim alone (no forward model) already lands within
// the margin here (measured 1.2 and 2.3 cm in x and y).
TEST(LandingAimTest, PlannersBallisticAimAloneLandsWithinTheMargin) {
  FlipTrialOptions options;
  options.burger_p_W = kTableIBurger;
  options.landing_aim.enabled = false;
  const FlipTrialResult r = RunFlipTrial(test::KitchenModelPath(), options);
  ExpectLandedUpsideDownWithinTheMargin(r);
  EXPECT_FALSE(r.landing_aim.ran);
  EXPECT_EQ(r.landing_aim.replans, 0);
  EXPECT_TRUE(r.landing_aim.predicted_miss_W.empty());
}

// The kitchen model, its layout, the planner's world and a collocation
// planner in it: what the forward-model tests aim with.
class AimKitchenTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    model = LoadModelFromFile(test::KitchenModelPath(), &error);
    ASSERT_NE(model, nullptr) << error;
    ASSERT_TRUE(ResolveKitchenLayout(model.get(), "kitchen.xml", &layout, &error)) << error;
    ASSERT_TRUE(MakePlannerWorld(model.get(), layout, &world, &error)) << error;
    planner = std::make_unique<CollocationPlanner>(world, planner::PlannerOptions{}, BurgerParamsFromModel(model.get()));
    thickness = BurgerParamsFromModel(model.get()).thickness_m;
  }
  ModelPtr model;
  KitchenLayout layout;
  planner::PlannerWorld world;
  std::unique_ptr<CollocationPlanner> planner;
  double thickness = 0;  // m
};

TEST_F(AimKitchenTest, DisabledOrWithoutAFlipLeavesThePlanAlone) {
  PlannedMotion plan;  // failed: no segments
  FlipRequest request;
  request.p_b_W = kTableIBurger;
  LandingAimOptions aim;
  LandingAimReport report =
      AimLandingWithForwardModel(model.get(), layout, planner.get(), request, thickness, TrackerOptions{}, aim, &plan);
  EXPECT_FALSE(report.ran);
  EXPECT_THAT(report.message, HasSubstr("no pickup-and-flip plan"));
  EXPECT_TRUE(plan.segments.empty());
  aim.enabled = false;
  report = AimLandingWithForwardModel(model.get(), layout, planner.get(), request, thickness, TrackerOptions{}, aim, &plan);
  EXPECT_FALSE(report.ran);
  EXPECT_EQ(report.message, "off");
}

// A landing spot moved off where the patty lies (FlipRequest::land_offset_W,
// as a grill service asks to clear a neighbour): the forward model measures
// its misses from that spot, so the kept flip is predicted to land there, and
// a flip that lands where the patty lay is a miss by the offset.
TEST_F(AimKitchenTest, AMovedLandingSpotIsWhereTheMissesAreMeasuredFrom) {
  FlipRequest request;
  request.p_b_W = kTableIBurger;
  request.q_start = world.q_home;
  request.land_offset_W = Eigen::Vector2d(0.0, 0.03);
  request.aim_offset_W = request.land_offset_W;
  PlannedMotion plan = planner->PlanPickupAndFlip(request);
  ASSERT_TRUE(plan.success) << plan.message;
  const LandingAimReport report =
      AimLandingWithForwardModel(model.get(), layout, planner.get(), request, thickness, TrackerOptions{}, {}, &plan);
  ASSERT_TRUE(report.ran) << report.message;
  // The kept flip's predicted miss from the moved spot: the smallest one.
  double best = 1;
  for (size_t k = 0; k < report.predicted_miss_W.size(); ++k) {
    if (report.predicted_flipped[k]) best = std::min(best, report.predicted_miss_W[k].cwiseAbs().maxCoeff());
  }
  EXPECT_LT(best, 0.015) << report.message;
  // Aimed 3 cm to +y of the patty, less the few mm the aim corrects.
  EXPECT_GT(report.aim_offset_W.y(), 0.015) << report.message;
}

// The forward model judges a landing 0.3 s after the flip (more while the
// patty still slides); the trial's judge waits 1 s. At three Table I
// locations both see the same landing: flipped alike, misses within 2 mm.
TEST_F(AimKitchenTest, AShortSettlePredictsTheLandingTheTrialsLongOneSees) {
  for (const Eigen::Vector3d& p_b : {kTableIBurger, Eigen::Vector3d(0.64, -0.33, 0.072), Eigen::Vector3d(0.84, 0.12, 0.072)}) {
    FlipRequest request;
    request.p_b_W = p_b;
    request.q_start = world.q_home;
    const PlannedMotion plan = planner->PlanPickupAndFlip(request);
    ASSERT_TRUE(plan.success) << plan.message;
    std::vector<LandingAimReport> reports;
    for (double settle_s : {LandingAimOptions{}.settle_s, 1.0}) {
      LandingAimOptions aim;
      aim.max_replans = 0;  // the plan's own flip, predicted once
      aim.settle_s = settle_s;
      PlannedMotion copy = plan;
      reports.push_back(
          AimLandingWithForwardModel(model.get(), layout, planner.get(), request, thickness, TrackerOptions{}, aim, &copy));
      ASSERT_TRUE(reports.back().ran) << reports.back().message;
      ASSERT_EQ(reports.back().predicted_miss_W.size(), 1u) << reports.back().message;
    }
    EXPECT_EQ(reports[0].predicted_flipped[0], reports[1].predicted_flipped[0]) << p_b.transpose();
    EXPECT_LT((reports[0].predicted_miss_W[0] - reports[1].predicted_miss_W[0]).cwiseAbs().maxCoeff(), 0.002)
        << p_b.transpose() << ": " << reports[0].message << " | " << reports[1].message;
  }
}

TEST(LandingAimTest, BadOptionsAreRejectedWithTheValueAndTheBound) {
  LandingAimOptions aim;
  std::string error;
  EXPECT_TRUE(aim.IsValid(&error)) << error;
  aim.max_replans = -1;
  EXPECT_FALSE(aim.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("max_replans = -1 must be in [0, 5]"));
  aim = LandingAimOptions{};
  aim.tolerance_m = 0;
  EXPECT_FALSE(aim.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("tolerance_m = 0 m must be in (0, 0.05)"));
  aim = LandingAimOptions{};
  aim.settle_s = 0.01;
  EXPECT_FALSE(aim.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("settle_s = 0.01 s must be in [0.05, 2]"));

  // And through a trial, before anything is planned.
  FlipTrialOptions options;
  options.landing_aim.max_replans = 9;
  const FlipTrialResult r = RunFlipTrial(test::KitchenModelPath(), options);
  EXPECT_EQ(r.status, FlipTrialResult::Status::kBadInput);
  EXPECT_THAT(r.message, HasSubstr("max_replans = 9 must be in [0, 5]"));
}

}  // namespace
}  // namespace spatula::trials
