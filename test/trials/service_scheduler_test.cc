#include "trials/service_scheduler.h"

#include <cmath>

#include <gtest/gtest.h>

namespace spatula::trials {
namespace {

PendingTask Flip(int burger, double due_s) {
  PendingTask t;
  t.kind = ServiceTaskKind::kFlip;
  t.burger = burger;
  t.due_s = due_s;
  t.lead_s = 1.2;
  t.duration_s = 4.0;
  return t;
}

TEST(ServiceSchedulerTest, AloneATaskLeavesTheGrillOnItsDueTime) {
  const std::vector<ScheduledTask> s = ScheduleTasks({Flip(0, 90)}, 10, 0.5);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_DOUBLE_EQ(s[0].start_s, 90 - 1.2);
  EXPECT_DOUBLE_EQ(s[0].error_s(), 0);
}

TEST(ServiceSchedulerTest, TasksComeInDueOrder) {
  const std::vector<ScheduledTask> s = ScheduleTasks({Flip(0, 120), Flip(1, 90), Flip(2, 105)}, 0, 0.5);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0].burger, 1);
  EXPECT_EQ(s[1].burger, 2);
  EXPECT_EQ(s[2].burger, 0);
  for (const ScheduledTask& t : s) EXPECT_DOUBLE_EQ(t.error_s(), 0) << t.burger;
}

TEST(ServiceSchedulerTest, TwoDueAtOnceSplitTheErrorEvenly) {
  // 4.5 s of arm per task: due together, one -2.25 s and the other +2.25 s.
  const std::vector<ScheduledTask> s = ScheduleTasks({Flip(0, 100), Flip(1, 100)}, 0, 0.5);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_NEAR(s[0].error_s(), -2.25, 1e-9);
  EXPECT_NEAR(s[1].error_s(), 2.25, 1e-9);
  EXPECT_NEAR(s[1].start_s - s[0].start_s, 4.5, 1e-9);
}

TEST(ServiceSchedulerTest, TheSplitStopsShortOfTheNextTask) {
  // b0 and b1 packed; b2 due 6 s after b1: the block may move later only
  // by the 1.5 s of slack before b2, not the 2.25 s the split wants.
  const std::vector<ScheduledTask> s = ScheduleTasks({Flip(0, 100), Flip(1, 100), Flip(2, 106)}, 0, 0.5);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_NEAR(s[0].error_s(), -3.0, 1e-9);
  EXPECT_NEAR(s[1].error_s(), 1.5, 1e-9);
  EXPECT_NEAR(s[2].error_s(), 0.0, 1e-9);
}

TEST(ServiceSchedulerTest, NothingStartsInThePastOrOverlaps) {
  // Overdue at 95 s: the first starts now and the second waits for the arm.
  const std::vector<ScheduledTask> s = ScheduleTasks({Flip(0, 90), Flip(1, 92)}, 95, 0.5);
  ASSERT_EQ(s.size(), 2u);
  EXPECT_DOUBLE_EQ(s[0].start_s, 95);
  EXPECT_DOUBLE_EQ(s[1].start_s, 95 + 4.5);
  EXPECT_GT(s[0].error_s(), 3);  // late: the report shows it
}

}  // namespace
}  // namespace spatula::trials

namespace spatula::trials {
namespace {

TEST(ServiceApproachTest, TheFootprintIsTheBladesPathStraightInOrTurned) {
  // Scenario service.yaml's b2 (0.75, 0.00) and b5 (0.66, 0.10): the blade,
  // 12 cm wide on the line y = 0 and free to stray 5 mm to either side of it
  // as it comes down (the descent band), passes 1.5 cm into b5's rim.
  const ApproachGeometry g;
  ASSERT_EQ(g.descent_band_m, 0.005);
  const Eigen::Vector2d b2(0.75, 0.0), b5(0.66, 0.10);
  EXPECT_NEAR(ApproachClearance(b2, 0, {b5}, g), -0.015, 1e-9);
  // Stepped 2 cm away from it: 5 mm clear.
  EXPECT_NEAR(ApproachClearance(b2, -0.02, {b5}, g), 0.005, 1e-9);
  // Without the band, the blade's own width.
  ApproachGeometry exact = g;
  exact.descent_band_m = 0;
  EXPECT_NEAR(ApproachClearance(b2, 0, {b5}, exact), -0.01, 1e-9);
  // A neighbour 20 cm to the left: straight in, its rim is 8.5 cm beside the
  // band's side (6.5 cm from the centre line); turned a quarter turn toward
  // it, 5 cm past the footprint's front end (10 cm ahead of the patty).
  const Eigen::Vector2d left = b2 + Eigen::Vector2d(0, 0.20);
  EXPECT_NEAR(ApproachClearance(b2, 0, {left}, g), 0.20 - 0.065 - 0.05, 1e-9);
  EXPECT_NEAR(ApproachClearance(b2, 0, {left}, g, M_PI / 2), 0.20 - 0.10 - 0.05, 1e-9);
  // Turned, the offset is across the turned approach.
  EXPECT_NEAR(ApproachClearance(b2, 0.05, {left}, g, M_PI / 2), ApproachClearance(b2, 0, {left}, g, M_PI / 2), 1e-12);
}

TEST(ServiceApproachTest, ANeighbourBesideTheBladesPathIsClearedByTurningAway) {
  const ApproachGeometry g;
  const Eigen::Vector2d b2(0.75, 0.0), b5(0.66, 0.10);
  const ApproachChoice choice = ChooseApproach(b2, {b5}, g);
  EXPECT_GE(choice.clearance_m, g.enough_m);
  EXPECT_NEAR(ApproachClearance(b2, choice.offset_m, {b5}, g, choice.yaw_rad), choice.clearance_m, 1e-12);
  // Away from b5 (+y, behind): the blade comes in from the -y side, turned
  // toward +y, and any sideways step is toward -y.
  EXPECT_GT(choice.yaw_rad, 0);
  EXPECT_LE(choice.offset_m, 0);
  EXPECT_LE(std::abs(choice.yaw_rad), g.max_yaw_rad + 1e-12);
  EXPECT_LE(std::abs(choice.offset_m), g.max_offset_m + 1e-12);
  // The offset is across the approach direction.
  const Eigen::Vector2d u(std::cos(choice.yaw_rad), std::sin(choice.yaw_rad));
  EXPECT_NEAR(choice.offset_W().dot(u), 0, 1e-12);
  EXPECT_NEAR(choice.offset_W().norm(), std::abs(choice.offset_m), 1e-12);
  // Sideways steps alone cannot clear it by enough.
  ApproachGeometry no_turn = g;
  no_turn.max_yaw_rad = 0;
  const ApproachChoice straight = ChooseApproach(b2, {b5}, no_turn);
  EXPECT_EQ(straight.yaw_rad, 0);
  EXPECT_NEAR(straight.offset_m, -0.02, 1e-12);
  EXPECT_LT(straight.clearance_m, g.enough_m);
}

TEST(ServiceApproachTest, TurnedFarTheBladeIsBarelyShifted) {
  // A patty among four others, as a shift saw them (a layout of five, its
  // neighbours a centimetre or two from where they were put down, where the
  // clearest approach turns farthest): whatever wins, a turn of 0.3 rad or
  // more comes with at most 7.5 mm of sideways shift.
  const ApproachGeometry g;
  const Eigen::Vector2d b3(0.85, -0.20);
  const std::vector<Eigen::Vector2d> others = {{0.60, -0.46}, {0.74, -0.285}, {0.69, 0.065}, {0.81, 0.17}};
  const ApproachChoice choice = ChooseApproach(b3, others, g);
  if (std::abs(choice.yaw_rad) >= g.turned_yaw_rad - 1e-12) {
    EXPECT_LE(std::abs(choice.offset_m), g.max_offset_when_turned_m + 1e-12);
  }
  // Without the rule this patty's best approach is turned and shifted both.
  ApproachGeometry free = g;
  free.max_offset_when_turned_m = free.max_offset_m;
  const ApproachChoice unlimited = ChooseApproach(b3, others, free);
  EXPECT_GE(std::abs(unlimited.yaw_rad), g.turned_yaw_rad - 1e-12);
  EXPECT_GT(std::abs(unlimited.offset_m), g.max_offset_when_turned_m);
  EXPECT_GE(unlimited.clearance_m, choice.clearance_m);
}

TEST(ServiceApproachTest, NoNeighbourStraightIn) {
  ApproachChoice choice = ChooseApproach({0.75, 0}, {}, ApproachGeometry{});
  EXPECT_EQ(choice.yaw_rad, 0);
  EXPECT_EQ(choice.offset_m, 0);
  EXPECT_TRUE(std::isinf(choice.clearance_m));
  // One far off: straight in too.
  choice = ChooseApproach({0.75, 0}, {{0.75, -0.40}}, ApproachGeometry{});
  EXPECT_EQ(choice.yaw_rad, 0);
  EXPECT_EQ(choice.offset_m, 0);
  EXPECT_GT(choice.clearance_m, 0.2);
}

TEST(ServiceApproachTest, APattyInThePathCannotBeCleared) {
  // Straight behind, where the blade comes down: no turn or step helps.
  EXPECT_LT(ChooseApproach({0.80, 0}, {{0.68, 0.0}}, ApproachGeometry{}).clearance_m, 0);
}

}  // namespace
}  // namespace spatula::trials
