// DetectBurgers on synthetic images drawn through a synthetic camera: no
// rendering, no MuJoCo.
#include <cmath>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "vision/burger_detector.h"

namespace spatula::vision {
namespace {

using ::testing::HasSubstr;

// The kitchen's numbers: grill top 0.072 m, patty 0.015 m thick, the raw
// top-face disc 0.040 m in radius.
constexpr double kTopFaceZ = 0.087;
constexpr double kDiscRadiusM = 0.040;
// Colours as the kitchen renders them (RGB): the raw top and the grill.
const cv::Scalar kRawRgb(255, 166, 159);
const cv::Scalar kGrillRgb(55, 55, 58);
// Anti-aliasing-free polygons drawn with 8 bits of sub-pixel precision are
// exact to ~1/256 px, and the circle fit is exact for a full outline: the
// remaining error is the pixel staircase, a few tenths of a millimetre.
constexpr double kSyntheticToleranceM = 0.5e-3;
// cv::fillPoly also fills the pixels an edge only grazes (~0.5-1 px), and
// the warmth threshold sits low on the smoothed edge (9 px kernel, sigma
// 1.7 px), about 1.5 px outside it: a disc comes out ~2.5 px (~5 mm) wider,
// evenly all round, so its centre does not move.
constexpr double kSyntheticRadiusToleranceM = 6e-3;
constexpr int kSubPixelBits = 8;
// A two-thirds arc places its centre with about twice the staircase noise of
// a full outline.
constexpr double kPartialArcToleranceM = 1e-3;

CameraModel Camera(double tilt_rad) {
  CameraModel c;
  c.width = 640;
  c.height = 480;
  c.fovy_deg = 45;
  Eigen::Matrix3d R_WC;
  R_WC.col(0) = Eigen::Vector3d(0, -1, 0);
  R_WC.col(1) = Eigen::Vector3d(-1, 0, 0);
  R_WC.col(2) = Eigen::Vector3d(0, 0, -1);
  c.X_WC.linear() = R_WC * Eigen::AngleAxisd(tilt_rad, Eigen::Vector3d::UnitX()).matrix();
  // Tilted cameras step back (toward -x) to keep looking at the origin.
  c.X_WC.translation() = Eigen::Vector3d(-1.2 * std::sin(tilt_rad), 0, 1.2 * std::cos(tilt_rad));
  return c;
}

struct Canvas {
  cv::Mat rgb;
  explicit Canvas(const CameraModel& c) : rgb(c.height, c.width, CV_8UC3, kGrillRgb) {}

  // Fills the circle of `radius_m` about p_W in its horizontal plane, as the
  // camera sees it (an ellipse when tilted), with an outer radius for rings.
  void Disc(const CameraModel& c, const Eigen::Vector3d& p_W, double radius_m,
            const cv::Scalar& colour) {
    std::vector<cv::Point> poly;
    for (int i = 0; i < 360; ++i) {
      const double a = 2 * M_PI * i / 360;
      const Eigen::Vector2d uv =
          *c.Project(p_W + radius_m * Eigen::Vector3d(std::cos(a), std::sin(a), 0));
      // fillPoly's integer vertices address pixel centres at (u, v) << shift.
      poly.emplace_back(static_cast<int>(std::lround(uv.x() * (1 << kSubPixelBits))),
                        static_cast<int>(std::lround(uv.y() * (1 << kSubPixelBits))));
    }
    cv::fillPoly(rgb, std::vector<std::vector<cv::Point>>{poly}, colour, cv::LINE_8,
                 kSubPixelBits);
  }

  Image ToImage() const {
    Image image;
    image.width = rgb.cols;
    image.height = rgb.rows;
    image.rgb.assign(rgb.data, rgb.data + rgb.total() * 3);
    return image;
  }
};

DetectorOptions Options() {
  DetectorOptions o;
  o.top_face_height_m = kTopFaceZ;
  o.outline_drop_m = 0;  // a flat disc: its outline is the top face's
  return o;
}

TEST(DetectorOptionsTest, TopFaceHeightMustBeGiven) {
  DetectorOptions o;
  std::string error;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("top_face_height_m is not set"));
  o.top_face_height_m = kTopFaceZ;
  EXPECT_TRUE(o.IsValid(&error)) << error;
}

TEST(DetectorOptionsTest, BadValuesAreNamedWithTheirLimits) {
  std::string error;
  DetectorOptions o = Options();
  o.morphology_kernel_px = 4;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("morphology_kernel_px = 4 must be odd"));
  o = Options();
  o.min_radius_m = 0.08;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("radius range [0.08, 0.07] m"));
  o = Options();
  o.seared_min_saturation = 1.5;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("seared_min_saturation = 1.5 must be in (0, 1)"));
  o = Options();
  o.warmth.smoothing_kernel_px = 4;
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("smoothing_kernel_px = 4 must be odd"));
  o = Options();
  o.region_W = {Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX()};
  EXPECT_FALSE(o.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("region_W has 2 points"));
}

TEST(BurgerDetectorTest, InvalidInputIsAMessageNotACrash) {
  const CameraModel c = Camera(0);
  Canvas canvas(c);
  DetectionResult r = DetectBurgers(canvas.ToImage(), c, DetectorOptions{});
  EXPECT_TRUE(r.burgers.empty());
  EXPECT_THAT(r.message, HasSubstr("invalid input: detector top_face_height_m"));
  CameraModel smaller = c;
  smaller.width = 320;
  r = DetectBurgers(canvas.ToImage(), smaller, Options());
  EXPECT_THAT(r.message, HasSubstr("does not match the camera model's 320 x 480 px"));
}

TEST(BurgerDetectorTest, EmptyGrillHasNoBurger) {
  const CameraModel c = Camera(0);
  const DetectionResult r = DetectBurgers(Canvas(c).ToImage(), c, Options());
  EXPECT_TRUE(r.burgers.empty());
  EXPECT_EQ(r.message, "no burger found");
}

TEST(BurgerDetectorTest, SyntheticDiscIsFoundAtItsCentreStraightDownAndTilted) {
  for (const double tilt : {0.0, 0.35, 0.6}) {
    SCOPED_TRACE("tilt " + std::to_string(tilt) + " rad");
    const CameraModel c = Camera(tilt);
    const Eigen::Vector3d truth_W(0.13, -0.21, kTopFaceZ);
    Canvas canvas(c);
    canvas.Disc(c, truth_W, kDiscRadiusM, kRawRgb);
    const DetectionResult r = DetectBurgers(canvas.ToImage(), c, Options());
    ASSERT_EQ(r.burgers.size(), 1u) << r.message;
    const BurgerDetection& b = r.burgers[0];
    EXPECT_LT((b.p_W - truth_W).norm(), kSyntheticToleranceM);
    EXPECT_NEAR(b.radius_m, kDiscRadiusM, kSyntheticRadiusToleranceM);
    EXPECT_EQ(b.colour, "raw");
    EXPECT_GT(b.circularity, Options().min_circularity);
  }
}

TEST(BurgerDetectorTest, TiltedViewBiasesTheImageEllipseCentreButNotTheFit) {
  // Under perspective the centre of a circle's image is not the image of its
  // centre: back-projecting the ellipse centre is off, the plane fit is not.
  const CameraModel c = Camera(0.6);
  const Eigen::Vector3d truth_W(0.25, 0.30, kTopFaceZ);
  Canvas canvas(c);
  canvas.Disc(c, truth_W, kDiscRadiusM, kRawRgb);
  const DetectionResult r = DetectBurgers(canvas.ToImage(), c, Options());
  ASSERT_EQ(r.burgers.size(), 1u) << r.message;
  const Eigen::Vector3d from_ellipse_W =
      *c.BackProjectToPlaneZ(r.burgers[0].ellipse_center_px, kTopFaceZ);
  EXPECT_LT((r.burgers[0].p_W - truth_W).norm(), (from_ellipse_W - truth_W).norm());
  EXPECT_LT((r.burgers[0].p_W - truth_W).norm(), kSyntheticToleranceM);
}

TEST(BurgerDetectorTest, TwoDiscsAreTwoBurgers) {
  const CameraModel c = Camera(0);
  Canvas canvas(c);
  const Eigen::Vector3d a_W(0.1, 0.2, kTopFaceZ), b_W(-0.15, -0.1, kTopFaceZ);
  canvas.Disc(c, a_W, kDiscRadiusM, kRawRgb);
  canvas.Disc(c, b_W, kDiscRadiusM, kRawRgb);
  const DetectionResult r = DetectBurgers(canvas.ToImage(), c, Options());
  ASSERT_EQ(r.burgers.size(), 2u) << r.message;
  EXPECT_EQ(r.message, "found 2 burgers");
  const bool a_first = (r.burgers[0].p_W - a_W).norm() < (r.burgers[0].p_W - b_W).norm();
  EXPECT_LT((r.burgers[a_first ? 0 : 1].p_W - a_W).norm(), kSyntheticToleranceM);
  EXPECT_LT((r.burgers[a_first ? 1 : 0].p_W - b_W).norm(), kSyntheticToleranceM);
}

TEST(BurgerDetectorTest, DepthTellsAnOccludersEdgeFromThePattys) {
  const CameraModel c = Camera(0);
  const Eigen::Vector3d truth_W(0.05, -0.08, kTopFaceZ);
  Canvas canvas(c);
  canvas.Disc(c, truth_W, kDiscRadiusM, kRawRgb);
  // A grey blade 0.2 m above the patty hides a third of it.
  const cv::Point2d centre_px(c.Project(truth_W)->x(), c.Project(truth_W)->y());
  const cv::Rect blade(static_cast<int>(centre_px.x + 8), 0, 200, 480);
  canvas.rgb(blade).setTo(cv::Scalar(230, 232, 235));
  Image image = canvas.ToImage();
  image.depth_m.resize(static_cast<std::size_t>(c.width) * c.height);
  const double plane_depth = c.X_WC.translation().z() - kTopFaceZ;
  for (int v = 0; v < c.height; ++v) {
    for (int u = 0; u < c.width; ++u) {
      image.depth_m[v * c.width + u] =
          static_cast<float>(blade.contains(cv::Point(u, v)) ? plane_depth - 0.2 : plane_depth);
    }
  }
  const DetectionResult with_depth = DetectBurgers(image, c, Options());
  ASSERT_EQ(with_depth.burgers.size(), 1u) << with_depth.message;
  EXPECT_GT(with_depth.burgers[0].occluded_fraction, 0.2);
  EXPECT_LT((with_depth.burgers[0].p_W - truth_W).norm(), kPartialArcToleranceM);

  // Without depth the blade's straight edge is taken for the patty's.
  image.depth_m.clear();
  const DetectionResult without = DetectBurgers(image, c, Options());
  for (const BurgerDetection& b : without.burgers) {
    EXPECT_GT((b.p_W - truth_W).norm(), kPartialArcToleranceM);
  }
}

TEST(BurgerDetectorTest, SpecksAndCutOffDiscsAreRejectedWithReasons) {
  const CameraModel c = Camera(0);
  Canvas canvas(c);
  // (Rings are no longer told from discs: smoothed and thresholded low, a
  // ring fills more than min_fill; a patty's warm rim round a pale face is
  // one.)
  // A disc half out of the image (its left edge).
  const Eigen::Vector3d left_edge_W = *c.BackProjectToPlaneZ(Eigen::Vector2d(0, 240), kTopFaceZ);
  canvas.Disc(c, left_edge_W, kDiscRadiusM, kRawRgb);
  // A disc far too small to be a patty (a red marker).
  canvas.Disc(c, Eigen::Vector3d(-0.2, 0.0, kTopFaceZ), 0.012, kRawRgb);
  const DetectionResult r = DetectBurgers(canvas.ToImage(), c, Options());
  EXPECT_TRUE(r.burgers.empty());
  EXPECT_THAT(r.message, HasSubstr("no burger found; rejected 2 blob(s)"));
  EXPECT_THAT(r.message, HasSubstr("touches the image border"));
  EXPECT_THAT(r.message, HasSubstr("radius"));
}

}  // namespace
}  // namespace spatula::vision
