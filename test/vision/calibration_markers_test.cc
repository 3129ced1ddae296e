// The camera's self-calibration against markers, on synthetic images: each
// marker's texture warped into the image through the true camera (a plane
// homography, so this checks the pose against an independent projection,
// not against itself), then the pose solved from a camera that is off.
#include "vision/calibration_markers.h"

#include <cmath>

#include <Eigen/Geometry>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "sim/model_loader.h"

namespace spatula::vision {
namespace {

using ::testing::HasSubstr;

constexpr double kTileHalfM = 0.05;  // as the kitchen's tiles

// The overhead camera of the kitchen: 1.30 m above the counter, looking down.
CameraModel Overhead() {
  CameraModel c;
  c.width = 640;
  c.height = 480;
  c.fovy_deg = 45;
  Eigen::Matrix3d R;  // camera x = -y world, y = -x world, z = -z world
  R << 0, -1, 0, -1, 0, 0, 0, 0, -1;
  c.X_WC.linear() = R;
  c.X_WC.translation() = Eigen::Vector3d(0.75, -0.15, 1.30);
  return c;
}

CalibrationMarker Marker(int id, double x, double y) {
  const double h = kMarkerSideFraction * kTileHalfM;
  return {id, {Eigen::Vector3d(x - h, y - h, 0.001), Eigen::Vector3d(x + h, y - h, 0.001),
               Eigen::Vector3d(x + h, y + h, 0.001), Eigen::Vector3d(x - h, y + h, 0.001)}};
}

std::vector<CalibrationMarker> KitchenMarkers() {
  return {Marker(0, 0.32, -0.55), Marker(1, 0.32, -0.30), Marker(2, 0.82, 0.50), Marker(3, 1.04, 0.50)};
}

// A grey counter with each marker's tile warped in through `truth`.
Image Render(const CameraModel& truth, const std::vector<CalibrationMarker>& markers) {
  cv::Mat grey(truth.height, truth.width, CV_8U, cv::Scalar(90));
  for (const CalibrationMarker& m : markers) {
    const std::vector<unsigned char> pixels = MarkerTexture(m.id);
    const cv::Mat texture(kMarkerTexturePx, kMarkerTexturePx, CV_8U, const_cast<unsigned char*>(pixels.data()));
    // The tile's corners (the texture's) in the world, then in the image.
    const Eigen::Vector3d centre = 0.25 * (m.corners_W[0] + m.corners_W[1] + m.corners_W[2] + m.corners_W[3]);
    std::vector<cv::Point2f> from, to;
    const double s = kMarkerTexturePx;
    const cv::Point2f tex[4] = {{0, 0}, {float(s), 0}, {float(s), float(s)}, {0, float(s)}};
    // Texture right and down to world +y and +x: seen from above (image up
    // +x, right -y) that is the marker itself, not its mirror image.
    for (int k : {0, 3, 2, 1}) {
      const Eigen::Vector3d tile = centre + (m.corners_W[k] - centre) / kMarkerSideFraction;
      const Eigen::Vector2d uv = *truth.Project(tile);
      const cv::Point2f t = tex[from.size()];
      from.emplace_back(t.x - 0.5f, t.y - 0.5f);
      to.emplace_back(float(uv.x()), float(uv.y()));
    }
    cv::Mat warped, mask;
    const cv::Mat H = cv::getPerspectiveTransform(from, to);
    cv::warpPerspective(texture, warped, H, grey.size(), cv::INTER_LINEAR);
    cv::warpPerspective(cv::Mat(texture.size(), CV_8U, cv::Scalar(255)), mask, H, grey.size(), cv::INTER_NEAREST);
    warped.copyTo(grey, mask);
  }
  Image image;
  image.width = truth.width;
  image.height = truth.height;
  cv::Mat rgb;
  cv::cvtColor(grey, rgb, cv::COLOR_GRAY2RGB);
  image.rgb.assign(rgb.data, rgb.data + rgb.total() * 3);
  return image;
}

// The camera knocked by (dx, dy, dz) m and a rotation of `angle_rad` about `axis_W`.
CameraModel Knocked(const CameraModel& c, const Eigen::Vector3d& d, const Eigen::Vector3d& axis_W, double angle_rad) {
  CameraModel k = c;
  k.X_WC.linear() = Eigen::AngleAxisd(angle_rad, axis_W.normalized()).toRotationMatrix() * c.X_WC.linear();
  k.X_WC.translation() += d;
  return k;
}

// The largest distance between where `a` and `b` put the same pixels on the
// plane z = 0.087 m (a patty's top on the grill), m, over the grill.
double PlaneDisagreement(const CameraModel& a, const CameraModel& b) {
  double worst = 0;
  for (double x = 0.45; x <= 1.05; x += 0.1) {
    for (double y = -0.65; y <= 0.35; y += 0.1) {
      const Eigen::Vector2d uv = *a.Project(Eigen::Vector3d(x, y, 0.087));
      worst = std::max(worst, (*b.BackProjectToPlaneZ(uv, 0.087) - Eigen::Vector3d(x, y, 0.087)).norm());
    }
  }
  return worst;
}

TEST(MarkerCalibrationTest, RecoversAKnockedCameraFromTheMarkers) {
  const CameraModel installed = Overhead();
  const CameraModel truth = Knocked(installed, {0.004, -0.003, 0.005}, {1, 0.7, 0.2}, 0.6 * M_PI / 180);
  ASSERT_GT(PlaneDisagreement(truth, installed), 0.010);  // the knock puts patties a centimetre off
  const MarkerCalibration c =
      CalibrateAgainstMarkers(Render(truth, KitchenMarkers()), installed, KitchenMarkers(), MarkerCalibrationOptions());
  ASSERT_TRUE(c.ok) << c.message;
  EXPECT_EQ(c.seen.size(), 4u);
  EXPECT_LT(c.rms_px, 0.5);
  EXPECT_LT(PlaneDisagreement(truth, c.camera), 0.0015) << c.message;
  EXPECT_THAT(c.message, HasSubstr("self-calibrated against 4 markers"));
}

TEST(MarkerCalibrationTest, AnUnknockedCameraStaysPut) {
  const CameraModel installed = Overhead();
  const MarkerCalibration c =
      CalibrateAgainstMarkers(Render(installed, KitchenMarkers()), installed, KitchenMarkers(), MarkerCalibrationOptions());
  ASSERT_TRUE(c.ok) << c.message;
  EXPECT_LT(PlaneDisagreement(installed, c.camera), 0.001);
}

TEST(MarkerCalibrationTest, TooFewMarkersKeepTheInstalledCamera) {
  const CameraModel installed = Overhead();
  const CameraModel truth = Knocked(installed, {0.004, 0, 0}, {1, 0, 0}, 0.005);
  const std::vector<CalibrationMarker> one = {KitchenMarkers()[0]};
  const MarkerCalibration c = CalibrateAgainstMarkers(Render(truth, one), installed, KitchenMarkers(), {});
  EXPECT_FALSE(c.ok);
  EXPECT_THAT(c.message, HasSubstr("saw 1 of the 4 surveyed markers (needs 2)"));
  EXPECT_TRUE(c.camera.X_WC.isApprox(installed.X_WC));
}

TEST(MarkerCalibrationTest, AMarkerSurveyedElsewhereIsNotMatched) {
  // Markers 0 and 1 are where the survey says; 2 and 3 lie 10 cm from it.
  const CameraModel installed = Overhead();
  std::vector<CalibrationMarker> placed = KitchenMarkers();
  placed[2] = Marker(2, 0.72, 0.50);
  placed[3] = Marker(3, 0.94, 0.50);
  const MarkerCalibration c = CalibrateAgainstMarkers(Render(installed, placed), installed, KitchenMarkers(), {});
  ASSERT_TRUE(c.ok) << c.message;
  EXPECT_EQ(c.seen, (std::vector<int>{0, 1}));
}

TEST(MarkerCalibrationTest, BadInputIsRefusedNotCrashedOn) {
  const CameraModel installed = Overhead();
  EXPECT_FALSE(CalibrateAgainstMarkers(Image{}, installed, KitchenMarkers(), {}).ok);
  MarkerCalibrationOptions o;
  o.min_markers = 0;
  std::string error;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("min_markers = 0 must be in [1, 50]"));
  const MarkerCalibration c = CalibrateAgainstMarkers(Render(installed, KitchenMarkers()), installed, {}, {});
  EXPECT_FALSE(c.ok);
}

TEST(MarkerCalibrationTest, TheCommittedTexturesAreTheGeneratorsOutput) {
  for (int id = 0; id < 4; ++id) {
    const std::string path = sim::ResolveRepoPath("sim/models/marker_" + std::to_string(id) + ".png");
    const cv::Mat file = cv::imread(path, cv::IMREAD_GRAYSCALE);
    ASSERT_FALSE(file.empty()) << path;
    ASSERT_EQ(file.rows, kMarkerTexturePx);
    ASSERT_EQ(file.cols, kMarkerTexturePx);
    const std::vector<unsigned char> made = MarkerTexture(id);
    EXPECT_TRUE(std::equal(made.begin(), made.end(), file.begin<unsigned char>())) << path;
  }
}

}  // namespace
}  // namespace spatula::vision
