// The transfer trial: a patty from the grill to the tray, right side up, in
// the nominal and a perturbed world; a patty lost on the way and one left on
// the blade are caught.
#include "trials/transfer_trial.h"

#include <cmath>
#include <cstdio>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "test/test_models.h"

namespace spatula::trials {
namespace {

using ::testing::HasSubstr;

// The grill location of a transfer, its bottom centre at the grill's top.
Eigen::Vector3d OnGrill(double x, double y) { return Eigen::Vector3d(x, y, 0.072); }

// One line of figures for the record (the test's pass/fail never uses them).
void PrintFigures(const TransferTrialResult& r) {
  std::string per_segment;
  for (const PlanningReport& p : r.planning) {
    char s[96];
    std::snprintf(s, sizeof s, " %s %.2fs/%.2fs", p.name.c_str(), p.solve_time_s, p.duration_s);
    per_segment += s;
  }
  std::printf("[figures] over the wall: blade %.1f mm, patty %.1f mm%s%s\n", 1e3 * r.blade_min_over_wall_m,
              1e3 * r.patty_min_over_wall_m, r.blade_touched_wall ? ", blade touched it" : "",
              r.patty_touched_wall ? ", patty touched it" : "");
  std::printf("[figures] set-down error (%+.4f, %+.4f) m, |xy| %.1f mm; planning %.2f s, motion %.2f s;%s\n",
              r.set_down_error_W.x(), r.set_down_error_W.y(), 1e3 * r.set_down_error_W.head<2>().norm(),
              r.plan_solve_time_s, r.motion_time_s, per_segment.c_str());
  // The withdraw's drag: how far the patty moved between the ends of the
  // set-down and the whole plan, along the blade's direction at the spot.
  const PattyAtSegmentEnd* set = nullptr;
  for (const PattyAtSegmentEnd& at : r.patty_at_segment_end) {
    if (at.segment == kSetDown) set = &at;
  }
  if (set != nullptr && r.judged) {
    const Eigen::Vector2d along = r.spot_W.head<2>().normalized();
    std::printf("[figures] withdraw drag %+.1f mm along the blade, set-down (before it) %+.1f mm\n",
                1e3 * (r.p_WB_final - set->p_WB).head<2>().dot(along),
                1e3 * (set->p_WB.head<2>() - r.spot_W.head<2>()).dot(along));
  }
  for (const PattyAtSegmentEnd& at : r.patty_at_segment_end) {
    std::printf("[figures]   after %-9s patty (%.3f, %.3f, %.3f) m, on blade (%+.3f, %+.3f, %+.3f) m\n",
                at.segment.c_str(), at.p_WB.x(), at.p_WB.y(), at.p_WB.z(), at.p_SB.x(), at.p_SB.y(), at.p_SB.z());
  }
}

TransferTrialResult Transfer(const Eigen::Vector3d& p_b, const TransferTrialOptions& base = {}) {
  TransferTrialOptions options = base;
  options.burger_p_W = p_b;
  TransferTrialResult r = RunTransferTrial(test::KitchenModelPath(), options);
  PrintFigures(r);
  return r;
}

void ExpectSetDown(const TransferTrialResult& r) {
  ASSERT_EQ(r.status, FlipTrialResult::Status::kOk) << r.message;
  ASSERT_TRUE(r.judged);
  EXPECT_TRUE(r.verdict.success) << r.verdict.message;
  EXPECT_TRUE(r.bad_contacts.empty()) << sim::DescribeBadContact(r.bad_contacts.front());
  // The segments, in order, each planned.
  std::vector<std::string> names;
  for (const PlanningReport& p : r.planning) {
    EXPECT_TRUE(p.success) << p.name;
    names.push_back(p.name);
  }
  EXPECT_THAT(names, ::testing::ElementsAre(kGoTo, kScoop, kPickup, "carry1", "carry2", kSetDown, kWithdraw,
                                            kTurnBack));
  EXPECT_LE(r.set_down_error_W.head<2>().norm(), TransferTrialOptions{}.judge.spot_tolerance_m);
  // Over the side wall with a few cm to spare (the blade's corners and the
  // patty's bottom), never touching it.
  constexpr double kWallClearanceM = 0.02;
  EXPECT_GE(r.blade_min_over_wall_m, kWallClearanceM);
  EXPECT_GE(r.patty_min_over_wall_m, kWallClearanceM);
  EXPECT_FALSE(r.blade_touched_wall);
  EXPECT_FALSE(r.patty_touched_wall);
}

// Table I's row 2 and three locations no scenario file uses, to the tray's centre.
class TransferAtLocationTest : public ::testing::TestWithParam<Eigen::Vector2d> {};

TEST_P(TransferAtLocationTest, PattyEndsRightSideUpAtRestOnTheTraySpot) {
  ExpectSetDown(Transfer(OnGrill(GetParam().x(), GetParam().y())));
}

INSTANTIATE_TEST_SUITE_P(GrillLocations, TransferAtLocationTest,
                         ::testing::Values(Eigen::Vector2d(0.75, 0.0), Eigen::Vector2d(0.62, -0.40),
                                           Eigen::Vector2d(0.85, 0.05), Eigen::Vector2d(0.70, -0.15)));

// A greasier blade and a heavier patty than the robot believes, and a spot
// off the tray's centre.
TEST(TransferTrialTest, PerturbedWorldStillSetsThePattyDown) {
  TransferTrialOptions options;
  options.perturbation.blade_friction = 0.35;
  options.perturbation.burger_mass_kg = 0.13;
  options.tray_spot_xy_W = Eigen::Vector2d(0.45, 0.60);
  const TransferTrialResult r = Transfer(OnGrill(0.70, -0.15), options);
  ExpectSetDown(r);
  EXPECT_NEAR(r.spot_W.x(), 0.45, 1e-12);
  EXPECT_NEAR(r.spot_W.z(), 0.06, 1e-12);
}

// The patty's centre in the blade frame says it lies on the blade: at the
// blade's top face plus half its thickness along the normal (8 mm), within a
// millimetre or two, and over the blade.
bool OnTheBlade(const PattyAtSegmentEnd& at) {
  return std::abs(at.p_SB.z() - 0.008) < 0.002 && std::abs(at.p_SB.x()) < 0.07 && std::abs(at.p_SB.y()) < 0.06;
}

// A blade half as grippy as believed (0.2 against 0.4): the scoop and the
// pickup still hold the patty, but the carry's accelerations, planned for
// the believed cone, make it slide off the blade on the first leg. It is
// not on the tray, and the judge says so.
TEST(TransferTrialTest, APattySlidingOffDuringTheCarryIsNotSetDown) {
  TransferTrialOptions options;
  options.perturbation.blade_friction = 0.2;
  const TransferTrialResult r = Transfer(OnGrill(0.75, 0.0), options);
  ASSERT_EQ(r.status, FlipTrialResult::Status::kOk) << r.message;
  ASSERT_TRUE(r.judged);
  ASSERT_GE(r.patty_at_segment_end.size(), 4u);
  EXPECT_EQ(r.patty_at_segment_end[2].segment, kPickup);
  EXPECT_TRUE(OnTheBlade(r.patty_at_segment_end[2])) << r.patty_at_segment_end[2].p_SB.transpose();
  EXPECT_EQ(r.patty_at_segment_end[3].segment, "carry1");
  EXPECT_FALSE(OnTheBlade(r.patty_at_segment_end[3])) << r.patty_at_segment_end[3].p_SB.transpose();
  EXPECT_FALSE(r.verdict.success) << r.verdict.message;
  EXPECT_FALSE(r.verdict.on_tray);
  EXPECT_THAT(r.verdict.message, HasSubstr("not set down"));
  EXPECT_THAT(r.verdict.message, HasSubstr("not over the tray's top face"));
  EXPECT_GT(r.verdict.spot_error_m, options.judge.spot_tolerance_m) << r.verdict.message;
}

// Tracked only up to the set-down, the blade stays under the patty: it lies
// on the tray's spot right side up, but on the blade, not set down.
TEST(TransferTrialTest, WithoutTheWithdrawThePattyIsNotSetDown) {
  TransferTrialOptions options;
  options.truncate_after = kSetDown;
  const TransferTrialResult r = Transfer(OnGrill(0.75, 0.0), options);
  ASSERT_EQ(r.status, FlipTrialResult::Status::kOk) << r.message;
  ASSERT_TRUE(r.judged);
  EXPECT_FALSE(r.verdict.success) << r.verdict.message;
  EXPECT_TRUE(r.verdict.touches_blade);
  EXPECT_FALSE(r.verdict.on_tray);
  EXPECT_THAT(r.verdict.message, HasSubstr("still on the blade"));
  ASSERT_FALSE(r.segments.empty());
  EXPECT_EQ(r.segments.back().name, kSetDown);
}

TEST(TransferTrialTest, BadInputIsAResultNamingTheValue) {
  TransferTrialOptions options;
  options.tray_spot_xy_W = Eigen::Vector2d(0.50, 0.95);
  TransferTrialResult r = RunTransferTrial(test::KitchenModelPath(), options);
  EXPECT_EQ(r.status, FlipTrialResult::Status::kBadInput);
  EXPECT_THAT(r.message, HasSubstr("tray spot y = 0.95 m is outside"));
  options = {};
  options.burger_p_W = Eigen::Vector3d(1.90, 0.0, 0.072);
  r = RunTransferTrial(test::KitchenModelPath(), options);
  EXPECT_EQ(r.status, FlipTrialResult::Status::kBadInput);
  EXPECT_THAT(r.message, HasSubstr("x = 1.9 m is outside the grill"));
  options = {};
  options.truncate_after = "no_such_segment";
  options.carry_friction_safety = 1.5;
  r = RunTransferTrial(test::KitchenModelPath(), options);
  EXPECT_EQ(r.status, FlipTrialResult::Status::kBadInput);
  EXPECT_THAT(r.message, HasSubstr("carry_friction_safety = 1.5 must be in (0, 1]"));
}

}  // namespace
}  // namespace spatula::trials
