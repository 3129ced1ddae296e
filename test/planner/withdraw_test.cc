// The withdraw sub-behaviour: the bare blade pulled back along its own -x
// from a pose pressed on a surface, straight, flat, not below the floor, and
// at rest at the goal.
#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "planner/behaviors.h"
#include "planner/inverse_kinematics.h"
#include "planner/sequence_planner.h"
#include "test/planner/planner_fixture.h"

namespace spatula::planner {
namespace {

// The end constraints are solved to Ipopt's tolerance; a tenth of a
// millimetre is far below anything the tracker resolves.
constexpr double kPoseTolM = 1e-4;
constexpr double kRestTolRadS = 1e-3;

// The blade flat, its x axis pointing away from the robot's base.
SitePoseTarget FlatAt(const Eigen::Vector3d& p_WS) {
  SitePoseTarget t;
  t.p_WS = p_WS;
  t.R_WS = Eigen::AngleAxisd(std::atan2(p_WS.y(), p_WS.x()), Eigen::Vector3d::UnitZ()).matrix();
  return t;
}

TEST(WithdrawTest, ConvergesStraightBackAlongTheBladeAndEndsAtRestAtThePose) {
  test::KitchenPlanner k;
  ASSERT_NO_FATAL_FAILURE(k.Load());
  const PlannerOptions options;
  // The blade pressed 2 mm into the tray's top (z = 0.06 m) at a tray spot,
  // as the transfer's set-down leaves it.
  const double floor_m = 0.06 - options.scoop_press_m;
  const SitePoseTarget from = FlatAt(Eigen::Vector3d(0.47, 0.54, floor_m + 0.5 * k.world.blade_thickness_m));
  const IkResult ik = SolveInverseKinematics(k.world.robot, from, k.world.q_home);
  ASSERT_TRUE(ik.success) << ik.message;
  const Eigen::Vector3d back_W = -from.R_WS.col(0);
  SitePoseTarget goal = from;
  goal.p_WS = from.p_WS + 0.14 * back_W;

  const PlannedSegment seg = SolveProblem(
      k.world, options, MakeWithdrawProblem(k.world, options, SegmentStart{ik.q, JointVec<double>::Zero()}, goal,
                                            floor_m));
  ASSERT_TRUE(seg.result.success) << seg.message;
  EXPECT_EQ(seg.name, kWithdraw);
  const NodeTrajectory& traj = seg.result.trajectory;
  const int last = traj.num_nodes() - 1;
  Vec3<double> p_end;
  Mat3<double> R_end;
  k.world.robot.SitePose<double>(traj.q.row(last).transpose(), &p_end, &R_end);
  EXPECT_LT((p_end - goal.p_WS).norm(), kPoseTolM) << p_end.transpose();
  EXPECT_LT((R_end - goal.R_WS).norm(), 1e-3);
  EXPECT_LT(traj.qd.row(last).norm(), kRestTolRadS);
  // Fast: within the builder's upper bound, 0.15 s, the blade's
  // acceleration is far beyond mu g and the patty slips on it.
  EXPECT_LE(traj.T, 0.15 + 1e-9);
  // Every node: within 5 mm of the straight line sideways and in its
  // corridor (5 mm up), no corner below the floor (beyond Ipopt's tolerance).
  for (int i = 0; i < traj.num_nodes(); ++i) {
    Vec3<double> p;
    Mat3<double> R;
    k.world.robot.SitePose<double>(traj.q.row(i).transpose(), &p, &R);
    const Eigen::Vector3d d = p - from.p_WS;
    const Eigen::Vector3d off_line = d - d.dot(back_W) * back_W;
    EXPECT_LE(off_line.head<2>().norm(), 0.005 + 1e-6) << "node " << i;
    EXPECT_LE(d.z(), 0.005 + 1e-6) << "node " << i;
    for (double sx : {-1.0, 1.0}) {
      for (double sy : {-1.0, 1.0}) {
        const Eigen::Vector3d corner =
            p + R * Eigen::Vector3d(sx * 0.5 * k.world.blade_length_m, sy * 0.5 * k.world.blade_width_m, 0);
        EXPECT_GE(corner.z(), floor_m - 1e-6) << "node " << i;
      }
    }
  }
}

}  // namespace
}  // namespace spatula::planner
