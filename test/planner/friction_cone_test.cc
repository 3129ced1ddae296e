#include "planner/friction_cone.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "planner/robot_model.h"

namespace spatula::planner {
namespace {

constexpr double kMu = 0.4;
constexpr double kG = 9.81;
const Eigen::Vector3d kGravity(0, 0, -kG);

Eigen::Matrix3d Flat() { return Eigen::Matrix3d::Identity(); }
Eigen::Matrix3d UpsideDown() { return RotationFromEulerZYX<double>(Vec3<double>(M_PI, 0, 0)); }

TEST(FrictionConeTest, FlatBladeAtRestIsInsideEveryModelButThePapers) {
  const Eigen::Vector3d a = Eigen::Vector3d::Zero();
  EXPECT_TRUE(InsideFrictionCone(ConeModel::kPhysical, kMu, Flat(), a, kGravity));
  EXPECT_TRUE(InsideFrictionCone(ConeModel::kPyramid, kMu, Flat(), a, kGravity));
  // Eq. (20) ignores gravity and divides by |a| = 0: a documented defect.
  EXPECT_FALSE(InsideFrictionCone(ConeModel::kPaperEq20, kMu, Flat(), a, kGravity));
  EXPECT_NEAR(ContactForceAngle(Flat(), a, kGravity), 0.0, 1e-15);
}

TEST(FrictionConeTest, SidewaysAccelerationAboveMuGSlips) {
  // Hand-worked: a flat blade accelerating sideways at a needs a tangential
  // force m a against a normal force m g; it holds iff a <= mu g.
  const std::vector<Eigen::Vector3d> directions = {
      Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), Eigen::Vector3d(1, 1, 0).normalized()};
  for (const Eigen::Vector3d& dir : directions) {
    const Eigen::Vector3d below = 0.99 * kMu * kG * dir, above = 1.01 * kMu * kG * dir;
    EXPECT_TRUE(InsideFrictionCone(ConeModel::kPhysical, kMu, Flat(), below, kGravity));
    EXPECT_FALSE(InsideFrictionCone(ConeModel::kPhysical, kMu, Flat(), above, kGravity));
    EXPECT_NEAR(ContactForceAngle(Flat(), kMu * kG * dir, kGravity), std::atan(kMu), 1e-12);
  }
  // Along an axis the pyramid agrees with the circle; on the diagonal it is
  // sqrt(2) more permissive.
  const Eigen::Vector3d diagonal = 1.2 * kMu * kG * Eigen::Vector3d(1, 1, 0).normalized();
  EXPECT_FALSE(InsideFrictionCone(ConeModel::kPhysical, kMu, Flat(), diagonal, kGravity));
  EXPECT_TRUE(InsideFrictionCone(ConeModel::kPyramid, kMu, Flat(), diagonal, kGravity));
  EXPECT_FALSE(InsideFrictionCone(ConeModel::kPyramid, kMu, Flat(),
                                  1.01 * kMu * kG * Eigen::Vector3d::UnitX(), kGravity));
}

TEST(FrictionConeTest, UpsideDownBladeAtRestIsOutside) {
  const Eigen::Vector3d a = Eigen::Vector3d::Zero();
  EXPECT_FALSE(InsideFrictionCone(ConeModel::kPhysical, kMu, UpsideDown(), a, kGravity));
  EXPECT_FALSE(InsideFrictionCone(ConeModel::kPyramid, kMu, UpsideDown(), a, kGravity));
  EXPECT_NEAR(ContactForceAngle(UpsideDown(), a, kGravity), M_PI, 1e-12);
}

TEST(FrictionConeTest, UpsideDownBladeAcceleratingDownFasterThanGravityHolds) {
  // Pulling the burger down at more than g presses it onto an inverted blade.
  const Eigen::Vector3d a(0, 0, -2 * kG);
  EXPECT_TRUE(InsideFrictionCone(ConeModel::kPhysical, kMu, UpsideDown(), a, kGravity));
}

TEST(FrictionConeTest, TiltedBladeHoldsUpToTheFrictionAngle) {
  // At rest on a blade pitched by theta, the burger stays iff tan(theta) <= mu.
  const double limit = std::atan(kMu);
  for (double theta : {0.9 * limit, 1.1 * limit}) {
    const Eigen::Matrix3d R = RotationFromEulerZYX<double>(Vec3<double>(0, theta, 0));
    EXPECT_EQ(InsideFrictionCone(ConeModel::kPhysical, kMu, R, Eigen::Vector3d::Zero(), kGravity),
              theta < limit);
    EXPECT_EQ(InsideFrictionCone(ConeModel::kPyramid, kMu, R, Eigen::Vector3d::Zero(), kGravity),
              theta < limit);
  }
}

TEST(FrictionConeTest, PhysicalConeRowIsTheSecondOrderConeMargin) {
  // sqrt(1 + mu^2) f_n - sqrt(|f|^2 + s^2): zero on the cone's surface (up to
  // the apex smoothing s), and positive inside by the distance to it times a
  // constant.
  const Eigen::Vector3d a(1.0, -2.0, 3.0);
  double rows[2];
  FrictionConeRows<double>(ConeModel::kPhysical, kMu, Flat(), a, kGravity, rows);
  const Eigen::Vector3d f = a - kGravity;
  EXPECT_NEAR(rows[0], f.z(), 1e-12);
  EXPECT_NEAR(rows[1], std::sqrt(1 + kMu * kMu) * f.z() - std::sqrt(f.squaredNorm() + kConeApexSmoothing2), 1e-12);
  // On the surface: |f_t| = mu f_n.
  const double f_n = 5.0;
  const Eigen::Vector3d on_surface = Eigen::Vector3d(kMu * f_n * 0.6, kMu * f_n * 0.8, f_n) + kGravity;
  FrictionConeRows<double>(ConeModel::kPhysical, kMu, Flat(), on_surface, kGravity, rows);
  EXPECT_NEAR(rows[1], 0.0, 1e-5);
  EXPECT_LT(rows[1], 0.0);  // the smoothing cuts into the cone, never widens it
}

TEST(FrictionConeTest, ParsesModelNames) {
  ConeModel m;
  ASSERT_TRUE(ParseConeModel("pyramid", &m));
  EXPECT_EQ(m, ConeModel::kPyramid);
  EXPECT_STREQ(ConeModelName(ConeModel::kPaperEq20), "paper");
  EXPECT_FALSE(ParseConeModel("circular", &m));
}

}  // namespace
}  // namespace spatula::planner
