// The default (natural) cost gives direct motions, a low flip and a short
// cycle at grill locations none of the defaults were tuned on; the paper's
// cost (eq. 6) stays selectable and is what it says.
#include <gtest/gtest.h>

#include "common/random.h"
#include "planner/motion_metrics.h"
#include "planner/sequence_planner.h"
#include "test/planner/planner_fixture.h"

namespace spatula::planner {
namespace {

struct PlannedMotion {
  Plan plan;
  std::vector<SegmentMotion> motion;
  double total_s = 0;
};

PlannedMotion PlanAndMeasure(const test::KitchenPlanner& k, const PlannerOptions& options, const Eigen::Vector3d& p_b) {
  PlannedMotion out;
  out.plan = PlanPickupAndFlip(k.world, options, k.burger, p_b, SegmentStart{k.world.q_home, JointVec<double>::Zero()});
  for (const PlannedSegment& s : out.plan.segments) {
    out.motion.push_back(MeasureSegmentMotion(k.world.robot, s.result.trajectory));
    out.motion.back().name = s.name;
    out.total_s += s.result.trajectory.T;
  }
  return out;
}

TEST(NaturalMotionTest, DirectLowAndQuickAtRandomGrillLocations) {
  test::KitchenPlanner k;
  ASSERT_NO_FATAL_FAILURE(k.Load());
  const PlannerOptions options;  // the defaults
  RandomStream random(20261218);
  for (int trial = 0; trial < 4; ++trial) {
    // Inside the reachable part of the grill (scenarios/grid.yaml's box).
    const Eigen::Vector3d p_b(random.Uniform(0.58, 0.91), random.Uniform(-0.52, 0.22), k.world.grill_height_m);
    SCOPED_TRACE(::testing::Message() << "p_b = " << p_b.transpose());
    const PlannedMotion m = PlanAndMeasure(k, options, p_b);
    ASSERT_TRUE(m.plan.success) << m.plan.message;
    for (const SegmentMotion& s : m.motion) {
      SCOPED_TRACE(s.name);
      if (s.name == kGoTo || s.name == kTurnBack) {
        // The review limits: wrist joints 4-6 travel at most 1.5x their net
        // change + 0.5 rad, the blade at most 1.5x its straight line + 0.1 m.
        EXPECT_LE(s.WristExcessRad(), 0.0) << s.wrist_path_rad << " rad for a net " << s.wrist_net_rad;
        EXPECT_LE(s.BladeExcessM(), 0.0) << s.blade_path_m << " m for a line of " << s.blade_straight_m;
      }
      if (s.name == kFlip) {
        EXPECT_LE(s.blade_max_z_m - p_b.z(), options.flip_max_height_m + 0.005);
      }
    }
    EXPECT_LE(m.total_s, 3.6);
  }
}

TEST(NaturalMotionTest, PaperCostIsTorqueAloneAndRunsToTMax) {
  test::KitchenPlanner k;
  ASSERT_NO_FATAL_FAILURE(k.Load());
  PlannerOptions paper;
  paper.cost = CostModel::kPaper;
  const Eigen::Vector3d p_b(0.71, -0.22, k.world.grill_height_m);
  const PlannedMotion natural = PlanAndMeasure(k, PlannerOptions(), p_b);
  const PlannedMotion torque = PlanAndMeasure(k, paper, p_b);
  ASSERT_TRUE(natural.plan.success) << natural.plan.message;
  ASSERT_TRUE(torque.plan.success) << torque.plan.message;
  const SolveResult& go_to = torque.plan.segments.front().result;
  // sum u^2 alone falls as T grows (eq. 6 sums over nodes): go_to takes its
  // T_max, 1.5 s; the natural cost's time term stops it well short.
  EXPECT_NEAR(go_to.trajectory.T, 1.5, 1e-3);
  EXPECT_LT(natural.plan.segments.front().result.trajectory.T, 1.3);
  // Its cost is exactly sum u^2 over the nodes.
  EXPECT_NEAR(go_to.cost, go_to.trajectory.u.squaredNorm(), 1e-6 * go_to.cost);
  EXPECT_GT(torque.total_s, natural.total_s + 0.5);
}

}  // namespace
}  // namespace spatula::planner
