// Retiming a task-space segment (taskspace/retiming.h): a segment whose
// joints are too fast for their limits is walked slower on the same curve,
// by the factor the worst ratio gives, and passes; a flip, whose duration
// the task pins, still fails and says why.
#include "taskspace/retiming.h"

#include <algorithm>
#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planner/inverse_kinematics.h"
#include "taskspace/task_space_plan.h"
#include "test/planner/planner_fixture.h"

namespace spatula::taskspace {
namespace {

using ::testing::HasSubstr;

// The ratio the slowed arm's limit is set at: its joints' peak speed on the
// curve is this many times the limit.
constexpr double kSpeedRatio = 1.25;
// The stretch is computed from that one ratio, so it is exact to round-off.
constexpr double kStretchTolerance = 1e-9;

// The peak joint speed of any joint along `samples`, rad/s.
double PeakSpeed(const NodeTrajectory& samples) { return samples.qd.cwiseAbs().maxCoeff(); }

// An arm as `world` but with every joint's speed limit at 1 / kSpeedRatio
// of `peak_rad_s`, the jump check let through.
planner::PlannerWorld SlowedTo(const planner::PlannerWorld& world, double peak_rad_s) {
  planner::PlannerWorld slow = world;
  slow.qd_limit_rad_s.setConstant(peak_rad_s / kSpeedRatio);
  return slow;
}

TEST(TaskSpaceRetimingTest, TheFactorIsTheWorstOfSpeedAndTheRootsOfAccelerationAndTorque) {
  EXPECT_DOUBLE_EQ(RetimingFactor({1.3, 1.0, 1.0}, 1.02), 1.3 * 1.02);
  EXPECT_DOUBLE_EQ(RetimingFactor({1.1, 2.25, 1.0}, 1.02), 1.5 * 1.02);
  EXPECT_DOUBLE_EQ(RetimingFactor({0.5, 0.5, 4.0}, 1.0), 2.0);
  EXPECT_DOUBLE_EQ(RetimingFactor({0.5, 0.5, 0.5}, 1.02), 1.02);
}

TEST(TaskSpaceRetimingTest, ASegmentTooFastForItsJointsIsStretchedByTheWorstRatioAndPasses) {
  test::KitchenPlanner k;
  k.Load();
  planner::PlannerOptions options;
  const BladePose start = planner::FlatFacingAway(Eigen::Vector3d(0.65, -0.20, 0.20));
  const BladePose goal = planner::FlatFacingAway(Eigen::Vector3d(0.80, 0.05, 0.25));
  const planner::IkResult ik0 = planner::SolveInverseKinematics(k.world.robot, {start.p_WS, start.R_WS}, k.world.q_home);
  ASSERT_TRUE(ik0.success) << ik0.message;
  JointTrackingOptions tracking;
  tracking.max_jump_factor = 1e3;
  // The translate as planned on the arm as it is, then on an arm whose
  // speed limit its peak speed breaks by kSpeedRatio. The curve's NLP does
  // not see the joint limits, so it chooses the same curve and duration.
  const TaskSegment fast = PlanTaskSegment(k.world, TranslateCurve(k.world, options, start, goal), ik0.q, tracking);
  ASSERT_TRUE(fast.success) << fast.message;
  ASSERT_EQ(fast.retimings, 0);
  const planner::PlannerWorld slow = SlowedTo(k.world, PeakSpeed(fast.tracking.samples));
  const TaskSegment retimed = PlanTaskSegment(slow, TranslateCurve(slow, options, start, goal), ik0.q, tracking);
  ASSERT_TRUE(retimed.success) << retimed.message;
  EXPECT_EQ(retimed.status, kPlanned);
  EXPECT_EQ(retimed.retimings, 1);
  EXPECT_NEAR(retimed.curve_T_s, fast.T_s, kStretchTolerance);
  const double k_expected = kSpeedRatio * RetimingOptions{}.safety_factor;
  EXPECT_NEAR(retimed.T_s / retimed.curve_T_s, k_expected, kStretchTolerance);
  EXPECT_LE(PeakSpeed(retimed.tracking.samples), slow.qd_limit_rad_s[0]);
  EXPECT_THAT(retimed.message, HasSubstr("retimed 1 time(s)"));
}

TEST(TaskSpaceRetimingTest, AFlipTooFastForItsJointsIsNotRetimedAndFailsSayingWhy) {
  test::KitchenPlanner k;
  k.Load();
  planner::PlannerOptions options;
  const BehaviorContext c{&k.world, &options, k.burger, Eigen::Vector3d(0.75, 0.0, 0.073)};
  const TaskSpacePlan plan = PlanPickupAndFlipInTaskSpace(c, k.world.q_home, Eigen::Vector2d::Zero(), {}, false);
  ASSERT_TRUE(plan.success) << plan.message;
  ASSERT_EQ(plan.segments.back().name, planner::kFlip);
  const TaskSegment& pickup = plan.segments[plan.segments.size() - 2];
  const JointVec<double> q = EndAngles(pickup.tracking.samples);
  // The flip again, on an arm its peak speed is too fast for.
  const planner::PlannerWorld slow = SlowedTo(k.world, PeakSpeed(plan.segments.back().tracking.samples));
  const BehaviorContext c_slow{&slow, &options, k.burger, c.p_b_W};
  const CurveNlp flip = FlipCurve(c_slow, SitePoseAt(slow, q), Eigen::Vector2d::Zero());
  EXPECT_EQ(flip.max_retimed_T_s, 0.0);
  JointTrackingOptions tracking;
  tracking.max_jump_factor = 1e3;
  const TaskSegment s = PlanTaskSegment(slow, flip, q, tracking);
  ASSERT_FALSE(s.success);
  EXPECT_EQ(s.status, kLimitBroken);
  EXPECT_EQ(s.retimings, 0);
  EXPECT_THAT(s.message, HasSubstr("speed"));
  EXPECT_THAT(s.message, HasSubstr("flip"));
  EXPECT_THAT(s.message, HasSubstr("not retimed: its duration is pinned by the task"));
}

TEST(TaskSpaceRetimingTest, AStretchThatWouldPassTheScoopsLongestDurationIsRefused) {
  test::KitchenPlanner k;
  k.Load();
  planner::PlannerOptions options;
  const BehaviorContext c{&k.world, &options, k.burger, Eigen::Vector3d(0.75, 0.0, 0.073)};
  const CurveNlp scoop = ScoopCurve(c);
  EXPECT_EQ(scoop.max_retimed_T_s, options.scoop_max_duration_s);
  std::string why;
  const BladePath path = scoop.make_path(scoop.x0);
  EXPECT_TRUE(MayRetime(scoop, scoop.x0, path, options.scoop_max_duration_s, &why)) << why;
  EXPECT_FALSE(MayRetime(scoop, scoop.x0, path, 1.1 * options.scoop_max_duration_s, &why));
  EXPECT_THAT(why, HasSubstr("would pass its longest duration"));
}

}  // namespace
}  // namespace spatula::taskspace
