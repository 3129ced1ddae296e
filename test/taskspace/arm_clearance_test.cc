// The arm's clearance to the grill (taskspace/arm_clearance.h): a
// trajectory that lowers the wrist into the grill is refused with the link,
// the sample and the segment named; the go_to, scoop and pickup of a Table I
// location, which keep the wrist above it, pass; and the flip's curve, which
// keeps the wrist's balls above the grill, passes too.
#include "taskspace/arm_clearance.h"

#include <cmath>
#include <optional>
#include <utility>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planner/inverse_kinematics.h"
#include "taskspace/task_space_plan.h"
#include "test/planner/planner_fixture.h"

namespace spatula::taskspace {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// The wrist sits 0.11 m above a blade lying flat (sim/models/kitchen.xml):
// a blade centre this far under the grill's top puts it about 2 cm in.
constexpr double kBladeBelowGrillTopM = 0.13;

ArmClearance KitchenClearance(const test::KitchenPlanner& k) {
  std::string error;
  std::optional<ArmClearance> clearance =
      ArmClearance::FromMjModel(k.model.get(), k.world.robot, "grill", ArmClearanceOptions{}, &error);
  EXPECT_TRUE(clearance.has_value()) << error;
  return std::move(*clearance);
}

TEST(TaskSpaceArmClearanceTest, TheArmsLinksAreCheckedAndTheSpatulaIsNot) {
  test::KitchenPlanner k;
  k.Load();
  const ArmClearance clearance = KitchenClearance(k);
  EXPECT_NEAR(clearance.grill_top_z_m(), k.layout.grill_height_m, 1e-12);
  bool has_hub = false;
  for (int g : clearance.link_geoms()) {
    const std::string name = mj_id2name(k.model.get(), mjOBJ_GEOM, g);
    EXPECT_THAT(name, StartsWith("link")) << name;
    has_hub = has_hub || name == "link5_hub";
  }
  EXPECT_TRUE(has_hub);
}

TEST(TaskSpaceArmClearanceTest, ATrajectoryThatPutsTheWristIntoTheGrillIsRefusedNamingTheLink) {
  test::KitchenPlanner k;
  k.Load();
  const ArmClearance clearance = KitchenClearance(k);
  // From the blade flat 0.2 m above the grill down to a pose whose wrist is
  // inside it, linearly in the joints over 1 s at 1 ms.
  const double top = clearance.grill_top_z_m();
  const BladePose high = planner::FlatFacingAway(Eigen::Vector3d(0.75, -0.10, top + 0.20));
  const BladePose low = planner::FlatFacingAway(Eigen::Vector3d(0.75, -0.10, top - kBladeBelowGrillTopM));
  const planner::IkResult ik_high = planner::SolveInverseKinematics(k.world.robot, {high.p_WS, high.R_WS}, k.world.q_home);
  ASSERT_TRUE(ik_high.success) << ik_high.message;
  const planner::IkResult ik_low = planner::SolveInverseKinematics(k.world.robot, {low.p_WS, low.R_WS}, ik_high.q);
  ASSERT_TRUE(ik_low.success) << ik_low.message;
  constexpr int kSamples = 1001;
  NodeTrajectory traj;
  traj.q.resize(kSamples, kNumJoints);
  traj.T = 1.0;
  for (int i = 0; i < kSamples; ++i) {
    const double s = static_cast<double>(i) / (kSamples - 1);
    traj.q.row(i) = ((1 - s) * ik_high.q + s * ik_low.q).transpose();
  }
  std::string lowest;
  EXPECT_GT(clearance.ClearanceAt(ik_high.q, &lowest), 0.05);
  EXPECT_LT(clearance.ClearanceAt(ik_low.q, &lowest), 0.0);
  EXPECT_THAT(lowest, StartsWith("link"));
  const ArmClearanceCheck check = clearance.Check(traj, "translate");
  ASSERT_FALSE(check.ok);
  EXPECT_THAT(check.geom, StartsWith("link"));
  EXPECT_LT(check.clearance_m, ArmClearanceOptions{}.margin_m);
  EXPECT_EQ(check.sample % ArmClearanceOptions{}.sample_stride, 0);
  EXPECT_GT(check.sample, 0);
  EXPECT_THAT(check.message, HasSubstr(check.geom + " comes "));
  EXPECT_THAT(check.message, HasSubstr("the grill"));
  EXPECT_THAT(check.message, HasSubstr("at sample " + std::to_string(check.sample) + " (t="));
  EXPECT_THAT(check.message, HasSubstr(", translate)"));
}

TEST(TaskSpaceArmClearanceTest, TheGoToScoopAndPickupOfATableOneLocationAreClear) {
  test::KitchenPlanner k;
  k.Load();
  const ArmClearance clearance = KitchenClearance(k);
  planner::PlannerOptions options;
  const BehaviorContext c{&k.world, &options, k.burger, Eigen::Vector3d(0.75, 0.0, 0.073)};
  SegmentChecks checks;
  checks.clearance = &clearance;
  const TaskSpacePlan plan = PlanPickupAndFlipInTaskSpace(c, k.world.q_home, Eigen::Vector2d::Zero(), {}, false, checks);
  ASSERT_GE(plan.segments.size(), 3u) << plan.message;
  for (int i = 0; i < 3; ++i) {
    EXPECT_TRUE(plan.segments[i].success) << plan.segments[i].message;
    EXPECT_TRUE(clearance.Check(plan.segments[i].tracking.samples, plan.segments[i].name).ok);
  }
}

TEST(TaskSpaceArmClearanceTest, TheWristsBallsAreTheGeomsOnJointSixsAxis) {
  test::KitchenPlanner k;
  k.Load();
  const ArmClearance clearance = KitchenClearance(k);
  for (const BladeFixedBall& ball : clearance.BladeFixedBalls(k.world.robot)) {
    EXPECT_GT(ball.radius_m, 0.0);
    // Above the blade: the wrist is 0.11 m over it (sim/models/kitchen.xml).
    EXPECT_NEAR(ball.p_S.z(), 0.11, 1e-9);
  }
  EXPECT_EQ(clearance.BladeFixedBalls(k.world.robot).size(), 3u);  // link5_hub, link5_neck, link6_flange
}

TEST(TaskSpaceArmClearanceTest, FlipsThatKeepTheWristsBallsAboveTheGrillPassTheArmCheck) {
  test::KitchenPlanner k;
  k.Load();
  const ArmClearance clearance = KitchenClearance(k);
  planner::PlannerOptions options;
  SegmentChecks checks;
  checks.clearance = &clearance;
  for (const Eigen::Vector3d& p_b : {Eigen::Vector3d(0.64, -0.33, 0.073), Eigen::Vector3d(0.75, 0.0, 0.073),
                                     Eigen::Vector3d(0.84, 0.12, 0.072)}) {
    BehaviorContext c{&k.world, &options, k.burger, p_b};
    c.wrist_balls_S = clearance.BladeFixedBalls(k.world.robot);
    const TaskSpacePlan plan = PlanPickupAndFlipInTaskSpace(c, k.world.q_home, Eigen::Vector2d::Zero(), {}, true, checks);
    EXPECT_TRUE(plan.success) << p_b.transpose() << ": " << plan.message;
  }
}

}  // namespace
}  // namespace spatula::taskspace
