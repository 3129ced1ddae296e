// The task-space planner (taskspace/): its curves reproduced through inverse
// kinematics, a joint range that blocks a plan reported with the joint and
// the sample, and the blade curve's derivatives against an analytic answer.
#include "taskspace/task_space_plan.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planner/inverse_kinematics.h"
#include "taskspace/joint_limit_check.h"
#include "test/planner/planner_fixture.h"
#include "trials/planner_world.h"

namespace spatula::taskspace {
namespace {

using ::testing::HasSubstr;

// The tracking's own IK tolerances (JointTrackingOptions): every sample
// must meet them, so forward kinematics must match the curve to them.
constexpr double kPositionToleranceM = 1e-4;
constexpr double kOrientationToleranceRad = 1e-3;

double AngleBetween(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  return std::acos(std::clamp(((A * B.transpose()).trace() - 1) / 2, -1.0, 1.0));
}

TEST(TaskSpaceTest, MinJerkMotionMatchesItsAnalyticDerivatives) {
  // A straight line of length L along x walked by the quintic: v = L sd and
  // a = L sdd exactly, no rotation.
  const BladePose a = planner::FlatFacingAway(Eigen::Vector3d(0.6, 0.0, 0.2));
  BladePose b = a;
  b.p_WS.x() += 0.2;
  const BladePath path = StraightPath(a, b);
  constexpr double kT = 0.8;
  // Central differences of step 1e-4 in s on a line: exact up to round-off
  // of about 1e-16 / 1e-8.
  constexpr double kDerivativeTolerance = 1e-6;
  for (double t : {0.0, 0.1, 0.33, 0.4, 0.79}) {
    const planner::SiteMotion<double> m = BladeMotionAt(path, kT, t);
    const TimeScaling ts = MinJerk(t, kT);
    EXPECT_NEAR(m.v_WS.x(), 0.2 * ts.sd, kDerivativeTolerance) << t;
    EXPECT_NEAR(m.a_WS.x(), 0.2 * ts.sdd, 1e3 * kDerivativeTolerance) << t;
    EXPECT_NEAR(m.w_WS.norm(), 0.0, kDerivativeTolerance) << t;
  }
}

TEST(TaskSpaceTest, StraightLineCurveIsReproducedThroughIk) {
  test::KitchenPlanner k;
  k.Load();
  // A reachable straight move of the flat blade over the grill, with a yaw
  // of the blade on the way (the geodesic of the two flat poses).
  const BladePose start = planner::FlatFacingAway(Eigen::Vector3d(0.65, -0.20, 0.20));
  const BladePose goal = planner::FlatFacingAway(Eigen::Vector3d(0.80, 0.05, 0.25));
  const planner::IkResult ik0 = planner::SolveInverseKinematics(k.world.robot, {start.p_WS, start.R_WS}, k.world.q_home);
  ASSERT_TRUE(ik0.success) << ik0.message;
  const BladePath path = StraightPath(start, goal);
  constexpr double kT = 1.0;
  const JointTracking tracking = TrackBladeCurve(k.world, path, kT, ik0.q, "translate");
  ASSERT_TRUE(tracking.success) << tracking.message;
  EXPECT_EQ(tracking.num_samples, 1001);  // 1 ms steps over 1 s
  // Forward kinematics of every sample's joints is on the curve.
  for (int i = 0; i < tracking.num_samples; ++i) {
    const double t = kT * i / (tracking.num_samples - 1);
    const BladePose want = path(MinJerk(t, kT).s);
    const BladePose got = SitePoseAt(k.world, tracking.samples.q.row(i).transpose());
    ASSERT_LE((got.p_WS - want.p_WS).norm(), kPositionToleranceM) << "sample " << i;
    ASSERT_LE(AngleBetween(got.R_WS, want.R_WS), kOrientationToleranceRad) << "sample " << i;
  }
  EXPECT_TRUE(CheckJointLimits(k.world, tracking.samples, "translate").ok);
  // And the joint speeds the differences give move the blade as the curve
  // does (J qd = v), to the differences' accuracy at 1 ms.
  constexpr double kSpeedToleranceMs = 2e-3;
  for (int i : {100, 500, 900}) {
    const double t = kT * i / (tracking.num_samples - 1);
    const Eigen::Matrix<double, 6, kNumJoints> J = k.world.robot.SiteJacobian(tracking.samples.q.row(i).transpose());
    const Eigen::Vector3d v = J.topRows<3>() * tracking.samples.qd.row(i).transpose();
    EXPECT_LE((v - BladeMotionAt(path, kT, t).v_WS).norm(), kSpeedToleranceMs) << "sample " << i;
  }
}

TEST(TaskSpaceTest, TheScoopPickupAndGoToOfATableOneLocationTrackWithinTheLimits) {
  test::KitchenPlanner k;
  k.Load();
  planner::PlannerOptions options;
  const BehaviorContext c{&k.world, &options, k.burger, Eigen::Vector3d(0.75, 0.0, 0.073)};
  const TaskSegment go_to = PlanTaskSegment(k.world, GoToCurve(c, SitePoseAt(k.world, k.world.q_home)),
                                            k.world.q_home, {});
  ASSERT_TRUE(go_to.success) << go_to.message;
  const TaskSegment scoop = PlanTaskSegment(k.world, ScoopCurve(c), EndAngles(go_to.trajectory), {});
  ASSERT_TRUE(scoop.success) << scoop.message;
  // The scoop ends where the collocation's does: flat under the burger.
  const planner::BurgerTargets targets = planner::ComputeBurgerTargets(k.world, options, k.burger, c.p_b_W);
  const BladePose end = SitePoseAt(k.world, EndAngles(scoop.trajectory));
  EXPECT_LE((end.p_WS - targets.under_burger.p_WS).norm(), kPositionToleranceM);
  // Nodes at every node_stride-th servo step, uniform over T.
  EXPECT_EQ((scoop.tracking.num_samples - 1) % JointTrackingOptions{}.node_stride, 0);
  EXPECT_EQ(scoop.trajectory.num_nodes(), (scoop.tracking.num_samples - 1) / JointTrackingOptions{}.node_stride + 1);
}

TEST(TaskSpaceTest, AJointRangeThatBlocksThePlanIsReportedWithTheJointAndTheSample) {
  // The kitchen with joint 1 (the base's yaw) narrowed to +-0.3 rad: the
  // patty at y = -0.33 m lies at a yaw of about -0.48 rad from the base,
  // which the blade cannot reach without it.
  test::KitchenPlanner k;
  k.Load();
  const int j1 = mj_name2id(k.model.get(), mjOBJ_JOINT, "joint1");
  ASSERT_GE(j1, 0);
  k.model->jnt_range[2 * j1] = -0.3;
  k.model->jnt_range[2 * j1 + 1] = 0.3;
  planner::PlannerWorld narrow;
  std::string error;
  ASSERT_TRUE(trials::MakePlannerWorld(k.model.get(), k.layout, &narrow, &error)) << error;
  planner::PlannerOptions options;
  const BehaviorContext c{&narrow, &options, k.burger, Eigen::Vector3d(0.64, -0.33, 0.073)};
  const TaskSpacePlan plan = PlanPickupAndFlipInTaskSpace(c, narrow.q_home, Eigen::Vector2d::Zero(), {});
  ASSERT_FALSE(plan.success);
  ASSERT_FALSE(plan.segments.empty());
  EXPECT_EQ(plan.segments.back().name, planner::kGoTo);
  EXPECT_EQ(plan.segments.back().status, kIkFailed);
  EXPECT_THAT(plan.message, HasSubstr("task_space: IK failed at sample "));
  EXPECT_THAT(plan.message, HasSubstr("go_to"));
  EXPECT_THAT(plan.message, HasSubstr("the pose needs joint 1 at"));
  EXPECT_THAT(plan.message, HasSubstr("outside its range [-0.300, 0.300] rad"));
  EXPECT_GT(plan.segments.back().tracking.failed_sample, 0);
}

TEST(TaskSpaceTest, ASpeedLimitBrokenAlongTheCurveIsReportedWithTheJointAndTheSample) {
  test::KitchenPlanner k;
  k.Load();
  // The reachable move above, on an arm whose joints are limited to 0.3
  // rad/s (the jump check, which the speed limit scales, let through).
  planner::PlannerWorld slow = k.world;
  slow.qd_limit_rad_s.setConstant(0.3);
  JointTrackingOptions options;
  options.max_jump_factor = 1e3;
  const BladePose start = planner::FlatFacingAway(Eigen::Vector3d(0.65, -0.20, 0.20));
  const BladePose goal = planner::FlatFacingAway(Eigen::Vector3d(0.80, 0.05, 0.25));
  const planner::IkResult ik0 = planner::SolveInverseKinematics(k.world.robot, {start.p_WS, start.R_WS}, k.world.q_home);
  ASSERT_TRUE(ik0.success) << ik0.message;
  const JointTracking tracking = TrackBladeCurve(slow, StraightPath(start, goal), 1.0, ik0.q, "translate", options);
  ASSERT_TRUE(tracking.success) << tracking.message;
  const LimitCheck check = CheckJointLimits(slow, tracking.samples, "translate");
  ASSERT_FALSE(check.ok);
  EXPECT_EQ(check.limit, "speed");
  ASSERT_GE(check.joint, 1);
  ASSERT_LE(check.joint, 6);
  // The first sample over the limit: the one before it is within it.
  ASSERT_GT(check.sample, 0);
  EXPECT_GT(std::abs(tracking.samples.qd(check.sample, check.joint - 1)), 0.3);
  for (int j = 0; j < kNumJoints; ++j) EXPECT_LE(std::abs(tracking.samples.qd(check.sample - 1, j)), 0.3);
  EXPECT_THAT(check.message, HasSubstr("joint " + std::to_string(check.joint) + " speed"));
  EXPECT_THAT(check.message, HasSubstr("over its limit 0.30 rad/s"));
  EXPECT_THAT(check.message, HasSubstr("at sample " + std::to_string(check.sample) + " of 1000 (t="));
}

}  // namespace
}  // namespace spatula::taskspace
