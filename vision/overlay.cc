#include "vision/overlay.h"

#include <cmath>
#include <cstdio>
#include <optional>

#include <opencv2/imgproc.hpp>

namespace spatula::vision {
namespace {

// Points on the drawn outline of a circle.
constexpr int kCirclePoints = 72;
// Colours, RGB (the image is RGB, not OpenCV's usual BGR).
const cv::Scalar kDetectionColour(0, 255, 255);
const cv::Scalar kTruthColour(40, 255, 40);
const cv::Scalar kTextColour(255, 255, 255);
const cv::Scalar kTextShadow(0, 0, 0);

void Text(cv::Mat* canvas, const std::string& text, cv::Point at) {
  constexpr double kScale = 0.45;
  cv::putText(*canvas, text, at + cv::Point(1, 1), cv::FONT_HERSHEY_SIMPLEX, kScale, kTextShadow,
              2, cv::LINE_AA);
  cv::putText(*canvas, text, at, cv::FONT_HERSHEY_SIMPLEX, kScale, kTextColour, 1, cv::LINE_AA);
}

std::optional<cv::Point> ToPixel(const CameraModel& camera, const Eigen::Vector3d& p_W) {
  const std::optional<Eigen::Vector2d> uv = camera.Project(p_W);
  if (!uv) return std::nullopt;
  return cv::Point(static_cast<int>(std::lround(uv->x())), static_cast<int>(std::lround(uv->y())));
}

}  // namespace

Image OverlayDetections(const Image& image, const CameraModel& camera,
                        const DetectionResult& detections,
                        const std::vector<Eigen::Vector3d>& truths_W) {
  Image out = image;
  out.depth_m.clear();
  if (out.empty() || out.rgb.size() != 3 * static_cast<std::size_t>(out.width) * out.height) {
    return out;
  }
  cv::Mat canvas(out.height, out.width, CV_8UC3, out.rgb.data());

  for (const BurgerDetection& det : detections.burgers) {
    // The fitted circle lies in the horizontal plane through p_W.
    std::vector<cv::Point> outline;
    for (int i = 0; i < kCirclePoints; ++i) {
      const double a = 2 * M_PI * i / kCirclePoints;
      const Eigen::Vector3d p_W =
          det.p_W + det.radius_m * Eigen::Vector3d(std::cos(a), std::sin(a), 0);
      if (std::optional<cv::Point> px = ToPixel(camera, p_W)) outline.push_back(*px);
    }
    if (outline.size() > 2) {
      cv::polylines(canvas, std::vector<std::vector<cv::Point>>{outline}, true, kDetectionColour,
                    1, cv::LINE_AA);
    }
    if (std::optional<cv::Point> c = ToPixel(camera, det.p_W)) {
      cv::drawMarker(canvas, *c, kDetectionColour, cv::MARKER_CROSS, 10, 1);
      char label[96];
      std::snprintf(label, sizeof(label), "%s (%.3f, %.3f, %.3f) m", det.colour.c_str(),
                    det.p_W.x(), det.p_W.y(), det.p_W.z());
      const int radius_px = outline.empty() ? 10 : static_cast<int>(cv::norm(outline[0] - *c));
      Text(&canvas, label, *c + cv::Point(radius_px + 4, 4));
    }
  }
  for (const Eigen::Vector3d& t_W : truths_W) {
    if (std::optional<cv::Point> t = ToPixel(camera, t_W)) {
      cv::circle(canvas, *t, 3, kTruthColour, 1, cv::LINE_AA);
    }
  }
  const std::string first_line = detections.message.substr(0, detections.message.find('\n'));
  Text(&canvas, first_line, cv::Point(6, 16));
  return out;
}

}  // namespace spatula::vision
