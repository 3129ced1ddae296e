#include "sim/trajectory.h"

#include <cmath>

#include <gtest/gtest.h>

namespace spatula::sim {
namespace {


// Round-off of the Hermite basis evaluated in double precision.
constexpr double kExactTol = 1e-12;
// C1 check: one-sided values 1e-9 s either side of a node differ by about
// qdd * 1e-9 (values of order 10), so 1e-6 is a comfortable bound.
constexpr double kContinuityTol = 1e-6;

// Nodes of a trajectory with made-up, non-polynomial values.
NodeTrajectory MakeNodes(int num_nodes, double T, double phase) {
  NodeTrajectory n;
  n.T = T;
  n.q.resize(num_nodes, 6);
  n.qd.resize(num_nodes, 6);
  n.qdd.resize(num_nodes, 6);
  n.u.resize(num_nodes, 6);
  for (int i = 0; i < num_nodes; ++i) {
    for (int j = 0; j < 6; ++j) {
      n.q(i, j) = std::sin(0.7 * i + j + phase);
      n.qd(i, j) = std::cos(1.3 * i - j + phase);
      n.qdd(i, j) = 0;
      n.u(i, j) = 10.0 * i + j;
    }
  }
  return n;
}

// Samples q(t) = a + b t + c t^2 + d t^3 at the nodes of [0, T].
NodeTrajectory CubicNodes(int num_nodes, double T) {
  NodeTrajectory n = MakeNodes(num_nodes, T, 0);
  for (int i = 0; i < num_nodes; ++i) {
    const double t = i * T / (num_nodes - 1);
    for (int j = 0; j < 6; ++j) {
      const double a = 0.1 * j, b = 0.5 - j, c = 2.0 + j, d = -1.5 + 0.3 * j;
      n.q(i, j) = a + b * t + c * t * t + d * t * t * t;
      n.qd(i, j) = b + 2 * c * t + 3 * d * t * t;
      n.qdd(i, j) = 2 * c + 6 * d * t;
    }
  }
  return n;
}

TEST(JointTrajectoryTest, ReproducesNodeValuesExactly) {
  JointTrajectory traj;
  const NodeTrajectory a = MakeNodes(21, 1.5, 0), b = MakeNodes(11, 0.8, 2.0);
  traj.Append("go_to", a);
  traj.Append("scoop", b);
  // Node 20 of the first segment shares its time with node 0 of the second.
  for (int i = 0; i < 20; ++i) {
    const TrajectorySample s = traj.Sample(i * 1.5 / 20);
    EXPECT_LT((s.q - a.q.row(i).transpose()).cwiseAbs().maxCoeff(), kExactTol) << "node " << i;
    EXPECT_LT((s.qd - a.qd.row(i).transpose()).cwiseAbs().maxCoeff(), kExactTol) << "node " << i;
    EXPECT_LT((s.u - a.u.row(i).transpose()).cwiseAbs().maxCoeff(), 1e-9) << "node " << i;
  }
  // Node 0 of the second segment starts at 1.5 s and wins over a's last node.
  for (int i = 0; i < 10; ++i) {
    const TrajectorySample s = traj.Sample(1.5 + i * 0.8 / 10);
    EXPECT_LT((s.q - b.q.row(i).transpose()).cwiseAbs().maxCoeff(), kExactTol) << "node " << i;
  }
}

TEST(JointTrajectoryTest, IsContinuousInQAndQdAcrossNodesAndSegments) {
  JointTrajectory traj;
  NodeTrajectory a = MakeNodes(5, 1.0, 0), b = MakeNodes(5, 0.5, 1.0);
  // Constraint 16: the second segment starts in the first one's end state.
  b.q.row(0) = a.q.row(4);
  b.qd.row(0) = a.qd.row(4);
  traj.Append("first", a);
  traj.Append("second", b);
  const double kEps = 1e-9;
  for (double t : {0.25, 0.5, 0.75, 1.0, 1.125, 1.25}) {
    const TrajectorySample lo = traj.Sample(t - kEps), hi = traj.Sample(t + kEps);
    EXPECT_LT((lo.q - hi.q).cwiseAbs().maxCoeff(), kContinuityTol) << "t = " << t;
    EXPECT_LT((lo.qd - hi.qd).cwiseAbs().maxCoeff(), kContinuityTol) << "t = " << t;
  }
}

TEST(JointTrajectoryTest, IsExactBetweenNodesOnACubic) {
  JointTrajectory traj;
  const double T = 1.2;
  traj.Append("cubic", CubicNodes(7, T));
  for (double t = 0; t <= T; t += 0.0173) {
    for (int j = 0; j < 6; ++j) {
      const double a = 0.1 * j, b = 0.5 - j, c = 2.0 + j, d = -1.5 + 0.3 * j;
      const TrajectorySample s = traj.Sample(t);
      // Values of order 10, a few ulps of error from the basis.
      constexpr double kCubicTol = 1e-10;
      EXPECT_NEAR(s.q[j], a + b * t + c * t * t + d * t * t * t, kCubicTol);
      EXPECT_NEAR(s.qd[j], b + 2 * c * t + 3 * d * t * t, kCubicTol);
      EXPECT_NEAR(s.qdd[j], 2 * c + 6 * d * t, 1e-8);
    }
  }
}

TEST(JointTrajectoryTest, HoldsTheLastStateAtRestAfterTheEnd) {
  JointTrajectory traj;
  const NodeTrajectory a = CubicNodes(5, 1.0);
  traj.Append("cubic", a);
  const TrajectorySample s = traj.Sample(3.0);
  EXPECT_LT((s.q - a.q.row(4).transpose()).cwiseAbs().maxCoeff(), kExactTol);
  EXPECT_EQ(s.qd.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(s.qdd.cwiseAbs().maxCoeff(), 0.0);
}

TEST(JointTrajectoryTest, HoldFromStopsTheMotionShort) {
  JointTrajectory traj;
  traj.Append("cubic", CubicNodes(5, 1.0));
  const TrajectorySample at = traj.Sample(0.3);
  traj.HoldFrom(0.3);
  const TrajectorySample later = traj.Sample(0.8);
  EXPECT_LT((later.q - at.q).cwiseAbs().maxCoeff(), kExactTol);
  EXPECT_EQ(later.qd.cwiseAbs().maxCoeff(), 0.0);
}

TEST(JointTrajectoryTest, ReportsSegmentStartTimesAndNames) {
  JointTrajectory traj;
  traj.Append("go_to", MakeNodes(3, 1.5, 0));
  traj.Append("scoop", MakeNodes(3, 0.8, 0));
  ASSERT_EQ(traj.segments().size(), 2u);
  EXPECT_EQ(traj.segments()[1].name, "scoop");
  EXPECT_DOUBLE_EQ(traj.segments()[1].start_s, 1.5);
  EXPECT_DOUBLE_EQ(traj.duration_s(), 2.3);
  EXPECT_EQ(traj.SegmentAt(1.49), 0);
  EXPECT_EQ(traj.SegmentAt(1.5), 1);
  EXPECT_EQ(traj.FindSegment("scoop"), 1);
  EXPECT_EQ(traj.FindSegment("flip"), -1);
}

}  // namespace
}  // namespace spatula::sim
