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

TEST(ServiceApproachTest, ANeighbourBesideTheBladesPathIsClearedBySteppingAside) {
  // Scenario service.yaml's b2 (0.75, 0.00) and b5 (0.66, 0.10): the blade,
  // 12 cm wide on the line y = 0, passes 1 cm into b5's rim.
  const ApproachGeometry g;
  const Eigen::Vector2d b2(0.75, 0.0), b5(0.66, 0.10);
  EXPECT_NEAR(ApproachClearance(b2, 0, {b5}, g), -0.01, 1e-9);
  double clearance = 0;
  const double offset = ChooseApproachOffset(b2, {b5}, g, &clearance);
  EXPECT_NEAR(offset, -0.02, 1e-12);  // away from b5, the least offset that clears by 1 cm
  EXPECT_NEAR(clearance, 0.01, 1e-9);
  EXPECT_NEAR(ApproachClearance(b2, offset, {b5}, g), clearance, 1e-12);
}

TEST(ServiceApproachTest, NoNeighbourNoOffset) {
  double clearance = 0;
  EXPECT_EQ(ChooseApproachOffset({0.75, 0}, {}, ApproachGeometry{}, &clearance), 0);
  EXPECT_TRUE(std::isinf(clearance));
  // One far off: no offset either.
  EXPECT_EQ(ChooseApproachOffset({0.75, 0}, {{0.75, -0.40}}, ApproachGeometry{}, &clearance), 0);
  EXPECT_GT(clearance, 0.2);
}

TEST(ServiceApproachTest, APattyInThePathCannotBeCleared) {
  // Straight behind, where the blade comes down: no sideways step helps.
  double clearance = 0;
  ChooseApproachOffset({0.80, 0}, {{0.68, 0.0}}, ApproachGeometry{}, &clearance);
  EXPECT_LT(clearance, 0);
}

}  // namespace
}  // namespace spatula::trials
