#include "vision/burger_detector.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include <Eigen/Cholesky>
#include <opencv2/imgproc.hpp>

namespace spatula::vision {
namespace {

// At most this many rejected blobs are described in a "no burger" message.
constexpr int kMaxReasons = 5;
// How far from an outline point to look for an occluder, px: the opening can
// pull the mask's edge a pixel inside the colour's, and the patty's own rim
// lies between its top face and anything beyond.
constexpr int kOcclusionSearchPx = 2;

std::string Printf(const char* fmt, double a, double b = 0, double c = 0) {
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer), fmt, a, b, c);
  return buffer;
}

// A circle in the plane: centre and radius, m, plus the RMS residual.
struct Circle {
  Eigen::Vector2d center;
  double radius = 0;
  double rms = 0;
};

// Algebraic (Kasa) least-squares circle through `points`: minimises
// sum (x^2 + y^2 + D x + E y + F)^2, on coordinates centred at their mean for
// conditioning. Exact for points on a circle; unbiased for a full outline.
std::optional<Circle> FitCircle(const std::vector<Eigen::Vector2d>& points) {
  if (points.size() < 3) return std::nullopt;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const Eigen::Vector2d& p : points) mean += p;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const Eigen::Vector2d& p : points) {
    const Eigen::Vector2d q = p - mean;
    const Eigen::Vector3d row(q.x(), q.y(), 1.0);
    A += row * row.transpose();
    b -= row * q.squaredNorm();
  }
  Eigen::LDLT<Eigen::Matrix3d> ldlt(A);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return std::nullopt;
  const Eigen::Vector3d def = ldlt.solve(b);
  Circle c;
  const Eigen::Vector2d center_q(-0.5 * def[0], -0.5 * def[1]);
  const double r2 = center_q.squaredNorm() - def[2];
  if (!(r2 > 0)) return std::nullopt;
  c.center = center_q + mean;
  c.radius = std::sqrt(r2);
  double sum = 0;
  for (const Eigen::Vector2d& p : points) {
    const double e = (p - c.center).norm() - c.radius;
    sum += e * e;
  }
  c.rms = std::sqrt(sum / static_cast<double>(points.size()));
  return c;
}

// Shoelace area and perimeter of a closed polygon, in its units.
void AreaAndPerimeter(const std::vector<Eigen::Vector2d>& poly, double* area, double* perimeter) {
  double a = 0, p = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& u = poly[i];
    const Eigen::Vector2d& v = poly[(i + 1) % poly.size()];
    a += u.x() * v.y() - v.x() * u.y();
    p += (v - u).norm();
  }
  *area = 0.5 * std::abs(a);
  *perimeter = p;
}

// One outer contour of the warm mask.
struct Blob {
  const std::vector<cv::Point>& contour;
  const cv::Mat& mask;
  const WarmthMap& warmth;
};

// Depth along the optical axis of the point where pixel `uv`'s ray meets the
// plane z_W = `z`, m; +inf if it does not.
double PlaneDepth(const CameraModel& camera, const Eigen::Vector2d& uv, double z) {
  const std::optional<Eigen::Vector3d> p_W = camera.BackProjectToPlaneZ(uv, z);
  if (!p_W) return std::numeric_limits<double>::infinity();
  return (camera.X_WC.inverse() * *p_W).z();
}

// True if the outline point `p` borders something nearer to the camera than
// the top-face plane (the spatula, the arm): there the blob's edge is the
// occluder's, not the patty's. Needs depth.
bool AtOccluder(const Image& image, const cv::Mat& mask, const CameraModel& camera,
                const cv::Point& p, const DetectorOptions& options) {
  const int r = kOcclusionSearchPx;
  for (int dv = -r; dv <= r; ++dv) {
    for (int du = -r; du <= r; ++du) {
      const int u = p.x + du, v = p.y + dv;
      if (u < 0 || v < 0 || u >= image.width || v >= image.height) continue;
      if (mask.at<std::uint8_t>(v, u) != 0) continue;
      const double plane = PlaneDepth(camera, Eigen::Vector2d(u, v), options.top_face_height_m);
      if (image.depth(u, v) < plane - options.occlusion_margin_m) return true;
    }
  }
  return false;
}

// Why `blob` (moments `mu`) cannot be a top face from the image alone: too
// small, cut by the image border (the patty partly out of view), or hollow
// (a ring of this colour); "" for a speck too small to mention; nullopt if
// none of these.
std::optional<std::string> ImageProblem(const Blob& blob, const cv::Moments& mu, const Image& image,
                                        const DetectorOptions& options) {
  const std::vector<cv::Point>& contour = blob.contour;
  if (mu.m00 < options.min_area_px) {
    if (mu.m00 < 0.25 * options.min_area_px) return std::string();  // noise: not worth a word
    return Printf("area %.0f px < %.0f px", mu.m00, options.min_area_px);
  }
  const cv::Rect box = cv::boundingRect(contour);
  if (options.reject_at_border &&
      (box.x <= 0 || box.y <= 0 || box.x + box.width >= image.width ||
       box.y + box.height >= image.height)) {
    return std::string("touches the image border (patty partly out of view)");
  }
  // Hollow blobs (a ring of this colour) are not a top face.
  cv::Mat inside = cv::Mat::zeros(blob.mask.size(), CV_8U);
  cv::drawContours(inside, std::vector<std::vector<cv::Point>>{contour}, 0, 255, cv::FILLED);
  const double inside_px = cv::countNonZero(inside);
  cv::bitwise_and(inside, blob.mask, inside);
  const double fill = inside_px > 0 ? cv::countNonZero(inside) / inside_px : 0;
  if (fill < options.min_fill) {
    return Printf("fill %.2f < %.2f (hollow)", fill, options.min_fill);
  }
  return std::nullopt;
}

// The blob's outline on the plane z_W = `z`, m, world x-y, and the part of
// it that no occluder borders (the points to fit). False if a point's ray
// misses the plane.
bool OutlineOnPlane(const Blob& blob, const Image& image, const CameraModel& camera, const DetectorOptions& options,
                    double z, std::vector<Eigen::Vector2d>* outline_W, std::vector<Eigen::Vector2d>* visible_W) {
  outline_W->reserve(blob.contour.size());
  for (const cv::Point& p : blob.contour) {
    const std::optional<Eigen::Vector3d> p_W =
        camera.BackProjectToPlaneZ(Eigen::Vector2d(p.x, p.y), z);
    if (!p_W) return false;
    outline_W->emplace_back(p_W->x(), p_W->y());
    if (!image.has_depth() || !AtOccluder(image, blob.mask, camera, p, options)) {
      visible_W->push_back(outline_W->back());
    }
  }
  return true;
}

// A pixel's footprint on the plane z_W = `z` at the point c_W, m (the mean
// of its width and height there); 0 if c_W is not in view.
double PixelFootprintM(const CameraModel& camera, const Eigen::Vector3d& c_W, double z) {
  double m_per_px = 0;
  if (std::optional<Eigen::Vector2d> c_px = camera.Project(c_W)) {
    const auto a = camera.BackProjectToPlaneZ(*c_px + Eigen::Vector2d(0.5, 0), z);
    const auto b = camera.BackProjectToPlaneZ(*c_px - Eigen::Vector2d(0.5, 0), z);
    const auto c = camera.BackProjectToPlaneZ(*c_px + Eigen::Vector2d(0, 0.5), z);
    const auto d = camera.BackProjectToPlaneZ(*c_px - Eigen::Vector2d(0, 0.5), z);
    if (a && b && c && d) m_per_px = 0.5 * ((*a - *b).norm() + (*c - *d).norm());
  }
  return m_per_px;
}

// Why the fitted circle is not a patty's top face: its radius (m) outside
// the allowed range, an unoccluded outline not round enough, or a poor fit;
// nullopt if none.
std::optional<std::string> FitProblem(const Circle& circle, double radius, double circularity, double occluded,
                                      const DetectorOptions& options) {
  if (radius < options.min_radius_m || radius > options.max_radius_m) {
    return Printf("radius %.1f mm outside [%.1f, %.1f] mm", 1e3 * radius,
                  1e3 * options.min_radius_m, 1e3 * options.max_radius_m);
  }
  // An occluded outline is not round; its visible arc still has to fit.
  if (occluded == 0 && circularity < options.min_circularity) {
    return Printf("circularity %.2f < %.2f", circularity, options.min_circularity);
  }
  if (circle.rms > options.max_fit_rms_ratio * circle.radius) {
    return Printf("circle fit RMS %.1f mm > %.2f x radius", 1e3 * circle.rms,
                  options.max_fit_rms_ratio);
  }
  return std::nullopt;
}

// The patty that `blob` shows, or empty with the reason in `*why` (left empty
// for specks too small to mention).
std::optional<BurgerDetection> Measure(const Blob& blob, const Image& image,
                                       const CameraModel& camera, const DetectorOptions& options,
                                       std::string* why) {
  const std::vector<cv::Point>& contour = blob.contour;
  const cv::Moments mu = cv::moments(contour);
  const cv::Point2d centroid = mu.m00 > 0 ? cv::Point2d(mu.m10 / mu.m00, mu.m01 / mu.m00)
                                          : cv::Point2d(contour[0]);
  auto reject = [&](const std::string& reason) {
    *why = "blob at px (" + Printf("%.0f, %.0f", centroid.x, centroid.y) +
           "): " + reason;
    return std::nullopt;
  };
  // Specks, blobs cut by the border and rings are ruled out in the image.
  if (const std::optional<std::string> problem = ImageProblem(blob, mu, image, options)) {
    if (problem->empty()) return std::nullopt;
    return reject(*problem);
  }

  // The outline on the plane of the patty's widest point, in world metres:
  // a circle there whatever the camera's tilt. Where the depth shows an
  // occluder in front, the outline is the occluder's edge: leave those
  // points out of the fit.
  const double z = options.top_face_height_m - options.outline_drop_m;
  std::vector<Eigen::Vector2d> outline_W, visible_W;
  if (!OutlineOnPlane(blob, image, camera, options, z, &outline_W, &visible_W)) {
    return reject(Printf("outline does not meet the plane z = %.3f m", z));
  }
  const double occluded = 1.0 - static_cast<double>(visible_W.size()) / outline_W.size();
  if (occluded > options.max_occluded_fraction) {
    return reject(Printf("%.0f%% of its outline is hidden by something nearer (> %.0f%%)",
                         100 * occluded, 100 * options.max_occluded_fraction));
  }
  double area_m2 = 0, perimeter_m = 0;
  AreaAndPerimeter(outline_W, &area_m2, &perimeter_m);
  const double circularity =
      perimeter_m > 0 ? 4 * M_PI * area_m2 / (perimeter_m * perimeter_m) : 0;
  const std::optional<Circle> circle = FitCircle(visible_W);
  if (!circle) return reject("no circle fits its outline");

  // Half a pixel back: the outline runs through the outermost pixels'
  // centres.
  const Eigen::Vector3d c_W(circle->center.x(), circle->center.y(), z);
  const double radius = circle->radius + 0.5 * PixelFootprintM(camera, c_W, z);
  // A patty's size, roundness and a good fit.
  if (const std::optional<std::string> problem = FitProblem(*circle, radius, circularity, occluded, options)) {
    return reject(*problem);
  }

  BurgerDetection det;
  det.p_W = Eigen::Vector3d(c_W.x(), c_W.y(), options.top_face_height_m);
  det.radius_m = radius;
  det.centroid_px = Eigen::Vector2d(centroid.x, centroid.y);
  if (contour.size() >= 5) {
    const cv::RotatedRect ellipse = cv::fitEllipse(contour);
    det.ellipse_center_px = Eigen::Vector2d(ellipse.center.x, ellipse.center.y);
  } else {
    det.ellipse_center_px = det.centroid_px;
  }
  det.area_px = mu.m00;
  det.circularity = circularity;
  det.fit_rms_m = circle->rms;
  det.occluded_fraction = occluded;
  // Which face is up, from the middle of the blob (away from its side and
  // rim): a raw face is pale, a seared one saturated.
  cv::Mat inside = cv::Mat::zeros(blob.mask.size(), CV_8U);
  cv::drawContours(inside, std::vector<std::vector<cv::Point>>{contour}, 0, 255, cv::FILLED);
  cv::bitwise_and(inside, blob.mask, inside);
  const int shrink = std::max(1, static_cast<int>(0.3 * std::sqrt(mu.m00 / M_PI)));
  cv::erode(inside, inside, cv::getStructuringElement(cv::MORPH_ELLIPSE, cv::Size(2 * shrink + 1, 2 * shrink + 1)));
  det.saturation = MedianSaturation(blob.warmth.balanced, inside);
  det.colour = det.saturation >= options.seared_min_saturation ? "seared" : "raw";
  return det;
}

// The mask split into one mask per patty: touching patties make one warm
// blob with a narrow neck between two discs. Each blob's cores (pixels at
// least 0.6 of the blob's largest distance from its edge) are the seeds, and
// every pixel of the blob goes to its nearest seed; a single disc, whole or
// partly covered, keeps one core and comes back whole.
std::vector<cv::Mat> SplitTouching(const cv::Mat& mask) {
  cv::Mat dist, blobs;
  cv::distanceTransform(mask, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  const int n = cv::connectedComponents(mask, blobs, 8, CV_32S);
  std::vector<float> peak(n, 0.f);
  for (int r = 0; r < mask.rows; ++r) {
    for (int c = 0; c < mask.cols; ++c) {
      float& p = peak[blobs.at<int>(r, c)];
      p = std::max(p, dist.at<float>(r, c));
    }
  }
  cv::Mat not_seed(mask.size(), CV_8U, cv::Scalar(255));
  for (int r = 0; r < mask.rows; ++r) {
    for (int c = 0; c < mask.cols; ++c) {
      const int b = blobs.at<int>(r, c);
      if (b > 0 && dist.at<float>(r, c) >= 0.6f * peak[b]) not_seed.at<std::uint8_t>(r, c) = 0;
    }
  }
  // The label of every pixel's nearest seed (each connected seed one label).
  cv::Mat nearest_dist, nearest;
  cv::distanceTransform(not_seed, nearest_dist, nearest, cv::DIST_L2, cv::DIST_MASK_5, cv::DIST_LABEL_CCOMP);
  double max_label = 0;
  cv::minMaxLoc(nearest, nullptr, &max_label);
  std::vector<cv::Mat> parts;
  for (int label = 1; label <= static_cast<int>(max_label); ++label) {
    cv::Mat part = (nearest == label) & mask;
    if (cv::countNonZero(part) > 0) parts.push_back(part);
  }
  return parts;
}

}  // namespace

bool DetectorOptions::IsValid(std::string* error) const {
  std::string message;
  if (!std::isfinite(top_face_height_m)) {
    message = "detector top_face_height_m is not set: give the world z of the patty's top "
              "face, m (grill height + burger thickness)";
  } else if (!(outline_drop_m >= 0 && outline_drop_m < 0.05)) {
    message = Printf("detector outline_drop_m = %g m must be in [0, 0.05) (half the patty's thickness)",
                     outline_drop_m);
  } else if (!region_W.empty() && region_W.size() < 3) {
    message = Printf("detector region_W has %.0f points: give at least 3 (a polygon) or none (the whole image)",
                     static_cast<double>(region_W.size()));
  } else if (warmth.smoothing_kernel_px < 1 || warmth.smoothing_kernel_px % 2 == 0 ||
             warmth.smoothing_kernel_px > 15) {
    message = Printf("detector smoothing_kernel_px = %.0f must be odd and in [1, 15] (1: none)",
                     static_cast<double>(warmth.smoothing_kernel_px));
  } else if (!(warmth.dark_level >= 0 && warmth.dark_level <= 255)) {
    message = Printf("detector dark_level = %g must be in [0, 255] grey levels", warmth.dark_level);
  } else if (!(warmth.min_warmth > 0 && warmth.min_warmth < 1) || !(warmth.warmth_sigmas >= 0)) {
    message = Printf("detector min_warmth = %g must be in (0, 1) and warmth_sigmas = %g >= 0", warmth.min_warmth,
                     warmth.warmth_sigmas);
  } else if (!(seared_min_saturation > 0 && seared_min_saturation < 1)) {
    message = Printf("detector seared_min_saturation = %g must be in (0, 1)", seared_min_saturation);
  } else if (morphology_kernel_px < 1 || morphology_kernel_px % 2 == 0) {
    message = Printf("detector morphology_kernel_px = %.0f must be odd and >= 1 (1: none)",
                     morphology_kernel_px);
  } else if (!(min_area_px >= 0)) {
    message = Printf("detector min_area_px = %g must be >= 0", min_area_px);
  } else if (!(min_radius_m > 0) || !(max_radius_m > min_radius_m)) {
    message = Printf("detector radius range [%g, %g] m must satisfy 0 < min < max",
                     min_radius_m, max_radius_m);
  } else if (!(min_circularity >= 0 && min_circularity <= 1)) {
    message = Printf("detector min_circularity = %g must be in [0, 1]", min_circularity);
  } else if (!(max_fit_rms_ratio > 0)) {
    message = Printf("detector max_fit_rms_ratio = %g must be > 0", max_fit_rms_ratio);
  } else if (!(min_fill >= 0 && min_fill <= 1)) {
    message = Printf("detector min_fill = %g must be in [0, 1]", min_fill);
  } else if (!(occlusion_margin_m > 0)) {
    message = Printf("detector occlusion_margin_m = %g m must be > 0", occlusion_margin_m);
  } else if (!(max_occluded_fraction >= 0 && max_occluded_fraction < 1)) {
    message = Printf("detector max_occluded_fraction = %g must be in [0, 1)",
                     max_occluded_fraction);
  }
  for (const Eigen::Vector3d& p : region_W) {
    if (message.empty() && !p.allFinite()) message = "detector region_W holds a point that is not finite";
  }
  if (message.empty()) return true;
  if (error != nullptr) *error = message;
  return false;
}

DetectionResult DetectBurgers(const Image& image, const CameraModel& camera,
                              const DetectorOptions& options) {
  DetectionResult result;
  std::string error;
  if (!options.IsValid(&error) || !camera.IsValid(&error)) {
    result.message = "invalid input: " + error;
    return result;
  }
  if (image.empty() ||
      image.rgb.size() != 3 * static_cast<std::size_t>(image.width) * image.height) {
    result.message = "invalid input: the image is empty or its pixel buffer has the wrong size";
    return result;
  }
  if (image.width != camera.width || image.height != camera.height) {
    result.message = "invalid input: image " + std::to_string(image.width) + " x " +
                     std::to_string(image.height) + " px does not match the camera model's " +
                     std::to_string(camera.width) + " x " + std::to_string(camera.height) +
                     " px";
    return result;
  }

  const cv::Mat rgb(image.height, image.width, CV_8UC3,
                    const_cast<std::uint8_t*>(image.rgb.data()));
  // The region to look in, and to balance the colours against.
  cv::Mat region;
  if (!options.region_W.empty()) {
    std::vector<cv::Point> polygon;
    for (const Eigen::Vector3d& p_W : options.region_W) {
      const std::optional<Eigen::Vector2d> uv = camera.Project(p_W);
      if (!uv) {
        result.message = "invalid input: a point of region_W is behind the camera";
        return result;
      }
      polygon.emplace_back(static_cast<int>(std::lround(uv->x())), static_cast<int>(std::lround(uv->y())));
    }
    region = cv::Mat::zeros(rgb.size(), CV_8U);
    cv::fillConvexPoly(region, polygon, 255);
  }
  const WarmthMap warmth = ComputeWarmth(rgb, region, options.warmth);
  cv::Mat mask = warmth.mask.clone();
  if (options.morphology_kernel_px > 1) {
    const cv::Mat kernel = cv::getStructuringElement(
        cv::MORPH_RECT, cv::Size(options.morphology_kernel_px, options.morphology_kernel_px));
    cv::morphologyEx(mask, mask, cv::MORPH_OPEN, kernel);
    cv::morphologyEx(mask, mask, cv::MORPH_CLOSE, kernel);
  }
  std::vector<std::string> reasons;
  int rejected = 0;
  for (const cv::Mat& part : SplitTouching(mask)) {
    std::vector<std::vector<cv::Point>> contours;
    cv::findContours(part, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    for (const std::vector<cv::Point>& contour : contours) {
      const Blob blob{contour, part, warmth};
      std::string why;
      std::optional<BurgerDetection> det = Measure(blob, image, camera, options, &why);
      if (det) {
        result.burgers.push_back(*det);
      } else if (!why.empty()) {
        ++rejected;
        if (static_cast<int>(reasons.size()) < kMaxReasons) reasons.push_back(why);
      }
    }
  }

  std::sort(result.burgers.begin(), result.burgers.end(),
            [](const BurgerDetection& a, const BurgerDetection& b) { return a.area_px > b.area_px; });
  if (result.burgers.empty()) {
    result.message = "no burger found";
  } else {
    result.message = "found " + std::to_string(result.burgers.size()) +
                     (result.burgers.size() == 1 ? " burger" : " burgers");
  }
  if (rejected > 0) {
    result.message += "; rejected " + std::to_string(rejected) + " blob(s):";
    for (const std::string& r : reasons) result.message += "\n  - " + r;
    if (rejected > kMaxReasons) result.message += "\n  - ...";
  }
  return result;
}

}  // namespace spatula::vision
