#include "vision/camera_model.h"

#include <cmath>
#include <random>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace spatula::vision {
namespace {

using ::testing::HasSubstr;

// Double-precision projection and back-projection round-trip to ~1e-12 m;
// 1e-9 leaves room for the conditioning of steep rays.
constexpr double kRoundTripToleranceM = 1e-9;
constexpr double kPixelTolerancePx = 1e-9;

// A synthetic 640 x 480 camera 1.2 m above the origin looking straight down,
// image right = world -y, image down = world -x (the kitchen's overhead view).
CameraModel StraightDown() {
  CameraModel c;
  c.width = 640;
  c.height = 480;
  c.fovy_deg = 45;
  Eigen::Matrix3d R_WC;
  R_WC.col(0) = Eigen::Vector3d(0, -1, 0);  // x_C: image right
  R_WC.col(1) = Eigen::Vector3d(-1, 0, 0);  // y_C: image down
  R_WC.col(2) = Eigen::Vector3d(0, 0, -1);  // z_C: forward, down
  c.X_WC.linear() = R_WC;
  c.X_WC.translation() = Eigen::Vector3d(0, 0, 1.2);
  return c;
}

// The same camera tilted by 35 degrees about its x axis and moved off-centre.
CameraModel Oblique() {
  CameraModel c = StraightDown();
  c.X_WC.linear() = c.X_WC.linear() * Eigen::AngleAxisd(0.61, Eigen::Vector3d::UnitX()).matrix();
  c.X_WC.translation() = Eigen::Vector3d(-0.3, 0.1, 1.0);
  return c;
}

TEST(CameraModelTest, IntrinsicsFollowFromTheVerticalFieldOfView) {
  const CameraModel c = StraightDown();
  const double f = 240 / std::tan(22.5 * M_PI / 180);
  EXPECT_NEAR(c.fx(), f, 1e-12);
  EXPECT_NEAR(c.fy(), f, 1e-12);
  // Pixel centres at integers: the image spans [-0.5, 639.5] x [-0.5, 479.5].
  EXPECT_DOUBLE_EQ(c.cx(), 319.5);
  EXPECT_DOUBLE_EQ(c.cy(), 239.5);
  EXPECT_EQ(c.K()(0, 2), c.cx());
  EXPECT_EQ(c.K()(1, 1), c.fy());
}

TEST(CameraModelTest, TopEdgeOfTheImageIsHalfTheFieldOfViewUp) {
  const CameraModel c = StraightDown();
  // The top edge of the top row (v = -0.5) is fovy / 2 from the axis.
  const Eigen::Vector3d ray = c.RayDirection_W(Eigen::Vector2d(c.cx(), -0.5));
  const double angle = std::acos(ray.dot(c.X_WC.linear().col(2)));
  EXPECT_NEAR(angle, 22.5 * M_PI / 180, 1e-12);
  // Up in the image is world +x for this camera.
  EXPECT_GT(ray.x(), 0);
}

TEST(CameraModelTest, BackProjectionOntoAPlaneInvertsProjection) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 639), v(0, 479), z(-0.1, 0.3);
  for (const CameraModel& c : {StraightDown(), Oblique()}) {
    for (int i = 0; i < 200; ++i) {
      const Eigen::Vector2d uv(u(rng), v(rng));
      const double plane_z = z(rng);
      const std::optional<Eigen::Vector3d> p_W = c.BackProjectToPlaneZ(uv, plane_z);
      ASSERT_TRUE(p_W.has_value());
      EXPECT_NEAR(p_W->z(), plane_z, kRoundTripToleranceM);
      const std::optional<Eigen::Vector2d> back = c.Project(*p_W);
      ASSERT_TRUE(back.has_value());
      EXPECT_NEAR(back->x(), uv.x(), kPixelTolerancePx);
      EXPECT_NEAR(back->y(), uv.y(), kPixelTolerancePx);
    }
  }
}

TEST(CameraModelTest, PrincipalPointSeesStraightDownToTheNadir) {
  const CameraModel c = StraightDown();
  const std::optional<Eigen::Vector3d> p_W =
      c.BackProjectToPlaneZ(Eigen::Vector2d(c.cx(), c.cy()), 0.087);
  ASSERT_TRUE(p_W.has_value());
  EXPECT_NEAR(p_W->x(), 0, kRoundTripToleranceM);
  EXPECT_NEAR(p_W->y(), 0, kRoundTripToleranceM);
  // One pixel right moves f^-1 * height-above-plane toward world -y.
  const std::optional<Eigen::Vector3d> q_W =
      c.BackProjectToPlaneZ(Eigen::Vector2d(c.cx() + 1, c.cy()), 0.087);
  ASSERT_TRUE(q_W.has_value());
  EXPECT_NEAR(q_W->y(), -(1.2 - 0.087) / c.fx(), kRoundTripToleranceM);
}

TEST(CameraModelTest, PointsBehindTheCameraDoNotProject) {
  const CameraModel c = StraightDown();
  EXPECT_FALSE(c.Project(Eigen::Vector3d(0, 0, 2.0)).has_value());
  // A plane above the camera is behind a downward ray.
  EXPECT_FALSE(c.BackProjectToPlaneZ(Eigen::Vector2d(320, 240), 2.0).has_value());
}

TEST(CameraModelTest, InvalidCamerasSayWhatIsWrong) {
  std::string error;
  CameraModel c = StraightDown();
  EXPECT_TRUE(c.IsValid(&error)) << error;
  c.fovy_deg = 180;
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("fovy = 180 deg must be in (0, 180)"));
  c = StraightDown();
  c.width = 0;
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("0 x 480 px must be positive"));
  c = StraightDown();
  c.X_WC.linear() *= 2;
  EXPECT_FALSE(c.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("not a rotation"));
}

}  // namespace
}  // namespace spatula::vision
