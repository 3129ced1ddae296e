// Solved plans checked with code independent of the NLP's constraint
// functions: MuJoCo's mj_inverse, site kinematics and object acceleration,
// and a separate implementation of the Hermite-Simpson defects.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "planner/behaviors.h"
#include "planner/bezier.h"
#include "planner/dense_kkt.h"
#include "common/quantities.h"
#include "planner/sequence_planner.h"
#include "test/planner/planner_fixture.h"

namespace spatula::planner {
namespace {

// Ipopt's constr_viol_tol is 1e-6 on rows of unit O(1..100): residuals of the
// solution, recomputed by MuJoCo, must be of that order.
constexpr double kTorqueResidualTolNm = 1e-4;
constexpr double kDefectTol = 1e-5;
constexpr double kPositionTolM = 1e-3;       // the 1 mm
constexpr double kOrientationTolRad = 1e-3;  // and 1 mrad
constexpr double kConeAngleTolRad = 1e-3;
constexpr double kLandingTolM = 1e-4;       // Ipopt's 1e-6 through a ~0.4 s flight
constexpr double kNormalTol = 1e-4;
constexpr double kForceTolMS2 = 1e-3;

// The paper's Table I locations (p_b, m).
const std::vector<Eigen::Vector3d>& TableOneLocations() {
  static const std::vector<Eigen::Vector3d> kLocations = {
      {0.64, -0.33, 0.073}, {0.75, 0.00, 0.073}, {0.76, 0.09, 0.072}, {0.64, -0.33, 0.072},
      {0.68, -0.31, 0.072}, {0.69, -0.16, 0.072}, {0.73, -0.13, 0.072}, {0.73, -0.18, 0.072},
      {0.75, -0.45, 0.072}, {0.84, 0.12, 0.072}};
  return kLocations;
}

class PlanVerificationTest : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    ASSERT_NO_FATAL_FAILURE(kitchen_.Load());
    model_ = kitchen_.model.get();
    model_->opt.disableflags |= mjDSBL_CONSTRAINT;  // eq. (1) only
    data_ = sim::MakeData(model_);
  }

  void SetState(const NodeTrajectory& tr, int i) {
    mj_resetData(model_, data_.get());
    for (int j = 0; j < kNumJoints; ++j) {
      data_->qpos[kitchen_.layout.qpos_adr[j]] = tr.q(i, j);
      data_->qvel[kitchen_.layout.dof_adr[j]] = tr.qd(i, j);
      data_->qacc[kitchen_.layout.dof_adr[j]] = tr.qdd(i, j);
    }
  }

  // The specific contact force a - g at the point p_S of the blade (blade
  // frame, m): MuJoCo's site acceleration, which includes -g, carried to the
  // point rigidly (+ alpha x r + w x (w x r)). Also the blade normal, the
  // point's position and velocity and the blade's angular velocity, world.
  struct PointMotion {
    Eigen::Vector3d f, n, p, v, w;
  };
  PointMotion MotionAt(const NodeTrajectory& tr, int i, const Eigen::Vector3d& p_S) {
    SetState(tr, i);
    mj_inverse(model_, data_.get());
    mj_rnePostConstraint(model_, data_.get());
    mjtNum acc[6], vel[6];
    mj_objectAcceleration(model_, data_.get(), mjOBJ_SITE, kitchen_.layout.site_id, acc, 0);
    mj_objectVelocity(model_, data_.get(), mjOBJ_SITE, kitchen_.layout.site_id, vel, 0);
    const mjtNum* R = data_->site_xmat + 9 * kitchen_.layout.site_id;
    const mjtNum* x = data_->site_xpos + 3 * kitchen_.layout.site_id;
    Eigen::Matrix3d R_WS;
    R_WS << R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8];
    const Eigen::Vector3d r = R_WS * p_S, w(vel[0], vel[1], vel[2]), alpha(acc[0], acc[1], acc[2]);
    PointMotion m;
    m.f = Eigen::Vector3d(acc[3], acc[4], acc[5]) + alpha.cross(r) + w.cross(w.cross(r));
    m.n = R_WS.col(2);
    m.p = Eigen::Vector3d(x[0], x[1], x[2]) + r;
    m.v = Eigen::Vector3d(vel[3], vel[4], vel[5]) + w.cross(r);
    m.w = w;
    return m;
  }

  // Angle between that force and the blade normal.
  double ConeAngle(const NodeTrajectory& tr, int i, const Eigen::Vector3d& p_S = Eigen::Vector3d::Zero()) {
    const PointMotion m = MotionAt(tr, i, p_S);
    // The cone's apex (f = 0: blade and burger in free fall together) is in
    // the cone, and the optimizer does use it where the burger is released;
    // the angle is undefined there.
    constexpr double kFreeFallTolMS2 = 0.05;
    if (m.f.norm() < kFreeFallTolMS2) return 0.0;
    return std::acos(std::clamp(m.n.dot(m.f) / m.f.norm(), -1.0, 1.0));
  }

  void ExpectPose(const NodeTrajectory& tr, const SitePoseTarget& target, const std::string& what) {
    SetState(tr, tr.num_nodes() - 1);
    mj_kinematics(model_, data_.get());
    const mjtNum* p = data_->site_xpos + 3 * kitchen_.layout.site_id;
    const mjtNum* R = data_->site_xmat + 9 * kitchen_.layout.site_id;
    Eigen::Matrix3d R_WS;
    R_WS << R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8];
    EXPECT_LT((Eigen::Vector3d(p[0], p[1], p[2]) - target.p_WS).norm(), kPositionTolM) << what;
    const double angle =
        std::acos(std::clamp(((R_WS * target.R_WS.transpose()).trace() - 1) / 2, -1.0, 1.0));
    EXPECT_LT(angle, kOrientationTolRad) << what;
  }

  test::KitchenPlanner kitchen_;
  mjModel* model_ = nullptr;
  sim::DataPtr data_;
};

TEST_P(PlanVerificationTest, PickupAndFlipSolvesAndMuJoCoAgrees) {
  const Eigen::Vector3d p_b = TableOneLocations()[GetParam()];
  const PlannerWorld& world = kitchen_.world;
  // Every other location with MUMPS alone, which plans the flip in the
  // paper's transcription; the default (with the dense KKT solver) plans
  // every segment condensed. Both transcriptions are checked below.
  PlannerOptions options;
  if (GetParam() % 2 == 1) options.solver.linear_solver = LinearSolver::kMumps;
  const Plan plan = PlanPickupAndFlip(world, options, kitchen_.burger, p_b,
                                      SegmentStart{world.q_home, JointVec<double>::Zero()});
  ASSERT_TRUE(plan.success) << plan.message;
  ASSERT_EQ(plan.segments.size(), 5u);
  const BurgerTargets targets = ComputeBurgerTargets(world, options, kitchen_.burger, p_b);

  double worst_between_nodes_rad = 0;
  for (size_t k = 0; k < plan.segments.size(); ++k) {
    const PlannedSegment& seg = plan.segments[k];
    const NodeTrajectory& tr = seg.result.trajectory;
    const int n = tr.num_nodes();
    // Dynamics residual (eq. 7) by mj_inverse; limits.
    for (int i = 0; i < n; ++i) {
      SetState(tr, i);
      mj_inverse(model_, data_.get());
      for (int j = 0; j < kNumJoints; ++j) {
        EXPECT_NEAR(data_->qfrc_inverse[kitchen_.layout.dof_adr[j]], tr.u(i, j), kTorqueResidualTolNm)
            << seg.name << " node " << i << " joint " << j;
        EXPECT_LE(std::abs(tr.u(i, j)), world.u_limit_nm[j] + 1e-6);
        EXPECT_LE(std::abs(tr.qd(i, j)), world.qd_limit_rad_s[j] + 1e-6);
        EXPECT_GE(tr.q(i, j), world.robot.q_min()[j] - 1e-6);
        EXPECT_LE(tr.q(i, j), world.robot.q_max()[j] + 1e-6);
      }
    }
    const bool paper_flip = options.solver.linear_solver == LinearSolver::kMumps || !DenseKktAvailable();
    EXPECT_EQ(seg.transcription,
              seg.name == kFlip && paper_flip ? Transcription::kPaper : Transcription::kCondensed)
        << seg.name;
    // The condensed transcription's nodes are the Bezier path itself:
    // q_i = P(s_i), qd_i = P'(s_i) / T, qdd_i = P''(s_i) / T^2.
    if (seg.transcription == Transcription::kCondensed) {
      for (int i = 0; i < n; ++i) {
        const BernsteinBasis B = EvaluateBernstein(static_cast<double>(i) / (n - 1));
        for (int j = 0; j < kNumJoints; ++j) {
          double P = 0, dP = 0, ddP = 0;
          for (int c = 0; c < kBezierCoeffs; ++c) {
            P += tr.alpha(c, j) * B.b[c];
            dP += tr.alpha(c, j) * B.db[c];
            ddP += tr.alpha(c, j) * B.ddb[c];
          }
          EXPECT_NEAR(tr.q(i, j), P, 1e-12) << seg.name;
          EXPECT_NEAR(tr.qd(i, j), dP / tr.T, 1e-10) << seg.name;
          EXPECT_NEAR(tr.qdd(i, j), ddP / (tr.T * tr.T), 1e-9) << seg.name;
        }
      }
    }
    // Hermite-Simpson defects, implemented again here: the paper's
    // transcription satisfies them (eqs. 8-9).
    const double h = 2 * tr.T / (n - 1);
    for (int a = 0; seg.transcription == Transcription::kPaper && a + 2 < n; a += 2) {
      const int m = a + 1, b = a + 2;
      for (int j = 0; j < kNumJoints; ++j) {
        const double q_mid = 0.5 * (tr.q(a, j) + tr.q(b, j)) + h / 8 * (tr.qd(a, j) - tr.qd(b, j));
        const double qd_mid = 0.5 * (tr.qd(a, j) + tr.qd(b, j)) + h / 8 * (tr.qdd(a, j) - tr.qdd(b, j));
        EXPECT_NEAR(tr.q(m, j), q_mid, kDefectTol) << seg.name;
        EXPECT_NEAR(tr.qd(m, j), qd_mid, kDefectTol) << seg.name;
        EXPECT_NEAR(tr.q(b, j) - tr.q(a, j), h / 6 * (tr.qd(a, j) + 4 * tr.qd(m, j) + tr.qd(b, j)), kDefectTol);
        EXPECT_NEAR(tr.qd(b, j) - tr.qd(a, j), h / 6 * (tr.qdd(a, j) + 4 * tr.qdd(m, j) + tr.qdd(b, j)),
                    kDefectTol);
      }
    }
    // Continuity (Constraint 16).
    if (k > 0) {
      const NodeTrajectory& prev = plan.segments[k - 1].result.trajectory;
      EXPECT_LT((prev.q.row(prev.num_nodes() - 1) - tr.q.row(0)).norm(), 1e-9) << seg.name;
      EXPECT_LT((prev.qd.row(prev.num_nodes() - 1) - tr.qd.row(0)).norm(), 1e-9) << seg.name;
    }
    // The cone where the burger rides: every node of the pickup (at the
    // blade centre), the first 60 % of the flip's (at the burger's centre,
    // flip_burger_on_blade_S raised by the half thicknesses).
    int cone_last = -1;
    Eigen::Vector3d p_S = Eigen::Vector3d::Zero();
    if (seg.name == kPickup) cone_last = n - 1;
    if (seg.name == kFlip) {
      cone_last = static_cast<int>(std::floor(options.flip_contact_fraction * (n - 1)));
      p_S = options.flip_burger_on_blade_S +
            Eigen::Vector3d(0, 0, 0.5 * world.blade_thickness_m + 0.5 * kitchen_.burger.thickness_m);
    }
    for (int i = 0; i <= cone_last; ++i) {
      EXPECT_LE(ConeAngle(tr, i, p_S), std::atan(options.mu) + kConeAngleTolRad) << seg.name << " node " << i;
    }
    // The landing aim, from MuJoCo's kinematics at the release node: the
    // burger flies from there with its point's velocity and the blade's
    // angular velocity; its centre comes down to the grill plus half its
    // thickness within the margin of p_b, its top face down; the blade barely
    // presses it at the release and falls away from it afterwards.
    if (seg.name == kFlip) {
      const PointMotion rel = MotionAt(tr, cone_last, p_S);
      const double g = -model_->opt.gravity[2], drop = rel.p.z() - (p_b.z() + 0.5 * kitchen_.burger.thickness_m);
      const double t = (rel.v.z() + std::sqrt(rel.v.z() * rel.v.z() + 2 * g * drop)) / g;
      const Eigen::Vector2d land = rel.p.head<2>() + t * rel.v.head<2>();
      const Eigen::Vector3d n_land = Eigen::AngleAxisd(rel.w.norm() * t, rel.w.normalized()) * rel.n;
      EXPECT_LE((land - p_b.head<2>()).cwiseAbs().maxCoeff(), options.flip_aim_margin_m + kLandingTolM)
          << "predicted landing (" << land.x() << ", " << land.y() << ")";
      EXPECT_LE(n_land.z(), options.flip_landing_top_face_z + kNormalTol);
      EXPECT_LE(rel.n.dot(rel.f), options.flip_release_push_m_s2 + kForceTolMS2);
      for (int i = cone_last + 1; i < n; ++i) {
        const PointMotion after = MotionAt(tr, i, p_S);
        EXPECT_LE(after.n.dot(after.f), -options.flip_fall_away_m_s2 + kForceTolMS2) << "node " << i;
      }
    }
    // Between nodes, on the cubic Hermite interpolant of each sub-interval.
    for (int i = 0; i < cone_last; ++i) {
      const double dt = tr.T / (n - 1);
      for (double s : {0.25, 0.5, 0.75}) {
        NodeTrajectory mid = tr;
        for (int j = 0; j < kNumJoints; ++j) {
          const double q0 = tr.q(i, j), q1 = tr.q(i + 1, j), v0 = tr.qd(i, j) * dt, v1 = tr.qd(i + 1, j) * dt;
          // Cubic Hermite basis and its derivatives in s.
          const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s;
          const double h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
          const double d00 = 6 * s * s - 6 * s, d10 = 3 * s * s - 4 * s + 1, d01 = -d00, d11 = 3 * s * s - 2 * s;
          const double e00 = 12 * s - 6, e10 = 6 * s - 4, e01 = -e00, e11 = 6 * s - 2;
          mid.q(i, j) = h00 * q0 + h10 * v0 + h01 * q1 + h11 * v1;
          mid.qd(i, j) = (d00 * q0 + d10 * v0 + d01 * q1 + d11 * v1) / dt;
          mid.qdd(i, j) = (e00 * q0 + e10 * v0 + e01 * q1 + e11 * v1) / (dt * dt);
        }
        worst_between_nodes_rad =
            std::max(worst_between_nodes_rad, ConeAngle(mid, i, p_S) - std::atan(options.mu));
      }
    }
  }
  ExpectPose(plan.segments[0].result.trajectory, targets.scoop_ready, "go_to end (Constraint 10)");
  ExpectPose(plan.segments[1].result.trajectory, targets.under_burger, "scoop end (Constraint 11)");
  ExpectPose(plan.segments[2].result.trajectory, targets.lifted, "pickup end (Constraint 13)");
  const NodeTrajectory& back = plan.segments[4].result.trajectory;
  EXPECT_LT((back.q.row(back.num_nodes() - 1).transpose() - world.q_home).norm(), 1e-6);
  // Between nodes the cone is not imposed; measured 0.016-0.032 rad beyond
  // atan(mu) over Table I. A bound that catches a coarser grid or a worse fit.
  constexpr double kBetweenNodesBoundRad = 0.05;
  EXPECT_LT(worst_between_nodes_rad, kBetweenNodesBoundRad);
  std::printf("location (%.2f, %.2f, %.3f): solve %.2f s; cone excess between nodes %.4f rad\n", p_b.x(),
              p_b.y(), p_b.z(), plan.total_solve_time_s, std::max(0.0, worst_between_nodes_rad));
}

INSTANTIATE_TEST_SUITE_P(TableOne, PlanVerificationTest, ::testing::Range(0, 10));

// A turned approach (PlannerOptions::approach_yaw_rad): the blade goes to,
// scoops and lifts along the turned direction, checked on MuJoCo's site
// kinematics. Yaw +-0.3 rad at Table I's second location (the grill
// service's b2, whose straight approach brushes a neighbour).
class YawedApproachTest : public PlanVerificationTest {};

TEST_P(YawedApproachTest, TheScoopRunsAlongTheTurnedDirection) {
  const Eigen::Vector3d p_b(0.75, 0.0, 0.072);
  const PlannerWorld& world = kitchen_.world;
  PlannerOptions options;
  options.approach_yaw_rad = GetParam() == 0 ? 0.3 : -0.3;
  options.approach_line_band_m = 0.005;  // as the grill service plans
  const double yaw = options.approach_yaw_rad;
  const Eigen::Vector2d u(std::cos(yaw), std::sin(yaw)), n(-u.y(), u.x());
  const BurgerTargets targets = ComputeBurgerTargets(world, options, kitchen_.burger, p_b);
  // The scoop-ready blade centre is back from p_b along u, on its line.
  const Eigen::Vector2d back = targets.scoop_ready.p_WS.head<2>() - p_b.head<2>();
  EXPECT_NEAR(n.dot(back), 0, 1e-12);
  EXPECT_LT(u.dot(back), -0.5 * kitchen_.burger.diameter_m);
  const Plan plan = PlanPickupAndFlip(world, options, kitchen_.burger, p_b,
                                      SegmentStart{world.q_home, JointVec<double>::Zero()});
  ASSERT_TRUE(plan.success) << plan.message;
  ExpectPose(plan.segments[0].result.trajectory, targets.scoop_ready, "go_to end, turned");
  ExpectPose(plan.segments[1].result.trajectory, targets.under_burger, "scoop end, turned");
  ExpectPose(plan.segments[2].result.trajectory, targets.lifted, "pickup end, turned");
  // go_to's descent (its last quarter of nodes): the blade centre within the
  // band across the approach line through the scoop-ready pose, at the
  // approach's yaw (0.02 rad).
  const NodeTrajectory& go_to = plan.segments[0].result.trajectory;
  const int descent = std::max(2, go_to.num_nodes() / 4);
  for (int i = go_to.num_nodes() - descent; i < go_to.num_nodes(); ++i) {
    SetState(go_to, i);
    mj_kinematics(model_, data_.get());
    const mjtNum* p = data_->site_xpos + 3 * kitchen_.layout.site_id;
    const mjtNum* R = data_->site_xmat + 9 * kitchen_.layout.site_id;
    const Eigen::Vector2d d(p[0] - targets.scoop_ready.p_WS.x(), p[1] - targets.scoop_ready.p_WS.y());
    EXPECT_LE(std::abs(n.dot(d)), 0.005 + 1e-5) << "go_to node " << i;
    EXPECT_LE(std::abs(std::atan2(R[3], R[0]) - yaw), 0.02 + 1e-5) << "go_to node " << i;
  }
  // Every scoop node: the blade centre on the line through p_b along u
  // (3 mm, the planner's band, and the solver's tolerance), its x axis
  // pointing along u (0.02 rad), and it advances along u.
  const NodeTrajectory& scoop = plan.segments[1].result.trajectory;
  double last_along = -1e9;
  for (int i = 0; i < scoop.num_nodes(); ++i) {
    SetState(scoop, i);
    mj_kinematics(model_, data_.get());
    const mjtNum* p = data_->site_xpos + 3 * kitchen_.layout.site_id;
    const mjtNum* R = data_->site_xmat + 9 * kitchen_.layout.site_id;
    const Eigen::Vector2d d(p[0] - p_b.x(), p[1] - p_b.y());
    EXPECT_LE(std::abs(n.dot(d)), 0.003 + 1e-5) << "node " << i;
    const Eigen::Vector2d x_axis(R[0], R[3]);  // the blade's x axis, world (x, y)
    EXPECT_LE(std::abs(std::atan2(x_axis.y(), x_axis.x()) - yaw), 0.02 + 1e-5) << "node " << i;
    EXPECT_GE(u.dot(d), last_along - 0.02) << "node " << i;  // the ramp's 1 cm band either side
    last_along = u.dot(d);
  }
}

INSTANTIATE_TEST_SUITE_P(TurnedEitherWay, YawedApproachTest, ::testing::Range(0, 2));


// The edge of the approach's range (kApproachYawRad, +-0.6 rad): which yaws
// the planner can plan, at the near, middle and far rows of a full grill.
// The pickup-and-flip is planned from home and its scoop ends under the
// patty turned as asked.
class EdgeOfYawRangeTest : public PlanVerificationTest {};

TEST_P(EdgeOfYawRangeTest, ThePlannerPlansTurnedAsFarAsTheRangeAllows) {
  const Eigen::Vector3d locations[3] = {{0.62, -0.40, 0.072}, {0.75, 0.0, 0.072}, {0.86, -0.14, 0.072}};
  const Eigen::Vector3d p_b = locations[GetParam() / 2];
  PlannerOptions options;
  options.approach_yaw_rad = (GetParam() % 2 == 0 ? 1 : -1) * kApproachYawRad.hi;
  options.approach_line_band_m = 0.005;
  const PlannerWorld& world = kitchen_.world;
  const BurgerTargets targets = ComputeBurgerTargets(world, options, kitchen_.burger, p_b);
  const Plan plan = PlanPickupAndFlip(world, options, kitchen_.burger, p_b,
                                      SegmentStart{world.q_home, JointVec<double>::Zero()});
  std::printf("yaw %+.2f rad at (%.2f, %.2f): %s, solve %.2f s\n", options.approach_yaw_rad, p_b.x(), p_b.y(),
              plan.success ? "planned" : plan.message.c_str(), plan.total_solve_time_s);
  ASSERT_TRUE(plan.success) << plan.message;
  ExpectPose(plan.segments[1].result.trajectory, targets.under_burger, "scoop end, turned to the range's edge");
}

INSTANTIATE_TEST_SUITE_P(NearMiddleFar, EdgeOfYawRangeTest, ::testing::Range(0, 6));

}  // namespace
}  // namespace spatula::planner
