// The motion figures against closed forms: the interpolant reproduces a
// cubic, a joint that goes out and back travels twice its amplitude for no
// net change, and a turn of the base joint moves the blade on a circle.
#include "planner/motion_metrics.h"

#include <cmath>

#include <gtest/gtest.h>

#include "test/planner/planner_fixture.h"

namespace spatula::planner {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A trajectory of `n` nodes over T sampling q(t), qd(t) exactly.
template <typename Q, typename QD>
NodeTrajectory Sampled(int n, double T, Q q_of_t, QD qd_of_t) {
  NodeTrajectory traj;
  traj.T = T;
  traj.q.resize(n, kNumJoints);
  traj.qd.resize(n, kNumJoints);
  traj.qdd.setZero(n, kNumJoints);
  traj.u.setZero(n, kNumJoints);
  traj.alpha.setZero();
  for (int i = 0; i < n; ++i) {
    const double t = T * i / (n - 1);
    traj.q.row(i) = q_of_t(t).transpose();
    traj.qd.row(i) = qd_of_t(t).transpose();
  }
  return traj;
}

TEST(MotionMetricsTest, InterpolantReproducesACubicBetweenNodes) {
  const JointVec<double> a = JointVec<double>::LinSpaced(0.1, 0.6), b = JointVec<double>::LinSpaced(-1, 1),
                         c = JointVec<double>::Constant(0.7), d = JointVec<double>::LinSpaced(2, -2);
  auto q = [&](double t) -> JointVec<double> { return a + b * t + c * t * t + d * t * t * t; };
  auto qd = [&](double t) -> JointVec<double> { return b + 2 * c * t + 3 * d * t * t; };
  const NodeTrajectory traj = Sampled(5, 1.2, q, qd);
  JointVec<double> qi, qdi;
  for (double t : {0.0, 0.07, 0.15, 0.31, 0.6, 0.95, 1.2}) {
    InterpolateNodeTrajectory(traj, t, &qi, &qdi);
    EXPECT_LT((qi - q(t)).cwiseAbs().maxCoeff(), 1e-12) << t;
    EXPECT_LT((qdi - qd(t)).cwiseAbs().maxCoeff(), 1e-11) << t;
  }
}

TEST(MotionMetricsTest, OutAndBackTravelsTwiceItsAmplitudeForNoNetChange) {
  test::KitchenPlanner k;
  ASSERT_NO_FATAL_FAILURE(k.Load());
  const double T = 1.0, amplitude = 0.8;
  const JointVec<double> q0 = k.world.q_home;
  // Joint 5 (a wrist joint) goes out by `amplitude` and back: path 2 A.
  auto q = [&](double t) -> JointVec<double> {
    JointVec<double> v = q0;
    v[4] += amplitude * std::sin(kPi * t / T) * std::sin(kPi * t / T);
    return v;
  };
  auto qd = [&](double t) -> JointVec<double> {
    JointVec<double> v = JointVec<double>::Zero();
    v[4] = amplitude * kPi / T * std::sin(2 * kPi * t / T);
    return v;
  };
  const SegmentMotion m = MeasureSegmentMotion(k.world.robot, Sampled(21, T, q, qd), 32);
  EXPECT_NEAR(m.wrist_path_rad, 2 * amplitude, 1e-3);
  EXPECT_NEAR(m.wrist_net_rad, 0.0, 1e-12);
  EXPECT_NEAR(m.arm_path_rad, 0.0, 1e-12);
  EXPECT_GT(m.WristExcessRad(), 0.5);  // 1.6 rad for nothing: wandering
  EXPECT_DOUBLE_EQ(m.duration_s, T);
}

TEST(MotionMetricsTest, BaseTurnMovesTheBladeOnACircle) {
  test::KitchenPlanner k;
  ASSERT_NO_FATAL_FAILURE(k.Load());
  const JointVec<double> q0 = k.world.q_home;
  const double turn = 1.2, T = 0.8;
  auto q = [&](double t) -> JointVec<double> {
    JointVec<double> v = q0;
    v[0] += turn * t / T;
    return v;
  };
  auto qd = [&](double) -> JointVec<double> {
    JointVec<double> v = JointVec<double>::Zero();
    v[0] = turn / T;
    return v;
  };
  Vec3<double> p;
  Mat3<double> R;
  k.world.robot.SitePose(q0, &p, &R);
  // Joint 1 turns about the vertical through the base (x = y = 0): the
  // blade's radius about it is its horizontal distance from the base.
  const double r = std::hypot(p.x(), p.y());
  ASSERT_GT(r, 0.2);
  const SegmentMotion m = MeasureSegmentMotion(k.world.robot, Sampled(21, T, q, qd), 32);
  EXPECT_NEAR(m.blade_path_m, r * turn, 1e-4 * r);
  EXPECT_NEAR(m.blade_straight_m, 2 * r * std::sin(turn / 2), 1e-9);
  EXPECT_NEAR(m.blade_max_z_m, p.z(), 1e-9);
  EXPECT_NEAR(m.arm_path_rad, turn, 1e-9);
  EXPECT_NEAR(m.arm_net_rad, turn, 1e-12);
  EXPECT_LE(m.BladeExcessM(), 0.0);
}

}  // namespace
}  // namespace spatula::planner
