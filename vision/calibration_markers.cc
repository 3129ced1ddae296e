#include "vision/calibration_markers.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include <Eigen/Geometry>
#include <opencv2/aruco.hpp>
#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/imgproc.hpp>

namespace spatula::vision {
namespace {

// A detected marker's corners further than this (mean, px) from where the
// installed camera puts the surveyed ones are not that marker: the
// calibration's error is a few pixels, a marker about 35 px across.
constexpr double kMatchGatePx = 20;

cv::Ptr<cv::aruco::Dictionary> Dictionary() {
  return cv::aruco::getPredefinedDictionary(cv::aruco::DICT_4X4_50);
}

std::string Format(const char* fmt, double a, double b = 0, double c = 0, double d = 0) {
  char buffer[256];
  std::snprintf(buffer, sizeof(buffer), fmt, a, b, c, d);
  return buffer;
}

// The surveyed corners of `marker` in the order the detector reports its
// image corners: of the four rotations of either winding, the one the
// installed camera projects nearest to them. False if even that is farther
// than the gate (or a corner is behind the camera).
bool MatchCorners(const std::vector<cv::Point2f>& detected, const CalibrationMarker& marker,
                  const CameraModel& installed, std::array<Eigen::Vector3d, 4>* ordered) {
  std::array<Eigen::Vector2d, 4> projected;
  for (int k = 0; k < 4; ++k) {
    const std::optional<Eigen::Vector2d> uv = installed.Project(marker.corners_W[k]);
    if (!uv) return false;
    projected[k] = *uv;
  }
  double best = std::numeric_limits<double>::infinity();
  for (int winding = 0; winding < 2; ++winding) {
    for (int shift = 0; shift < 4; ++shift) {
      std::array<int, 4> order;
      for (int k = 0; k < 4; ++k) order[k] = winding == 0 ? (k + shift) % 4 : (4 + shift - k) % 4;
      double sum = 0;
      for (int k = 0; k < 4; ++k) {
        sum += (Eigen::Vector2d(detected[k].x, detected[k].y) - projected[order[k]]).norm();
      }
      if (sum < best) {
        best = sum;
        for (int k = 0; k < 4; ++k) (*ordered)[k] = marker.corners_W[order[k]];
      }
    }
  }
  return best / 4 <= kMatchGatePx;
}

// Rodrigues vector and translation of X_CW (world to camera), as OpenCV's
// solvePnP takes and returns them.
void ToOpenCv(const Eigen::Isometry3d& X_WC, cv::Mat* rvec, cv::Mat* tvec) {
  const Eigen::Isometry3d X_CW = X_WC.inverse();
  cv::Mat R;
  cv::eigen2cv(Eigen::Matrix3d(X_CW.linear()), R);
  cv::Rodrigues(R, *rvec);
  cv::eigen2cv(Eigen::Vector3d(X_CW.translation()), *tvec);
}

Eigen::Isometry3d FromOpenCv(const cv::Mat& rvec, const cv::Mat& tvec) {
  cv::Mat R;
  cv::Rodrigues(rvec, R);
  Eigen::Matrix3d R_CW;
  Eigen::Vector3d t_CW;
  cv::cv2eigen(R, R_CW);
  cv::cv2eigen(tvec, t_CW);
  Eigen::Isometry3d X_CW = Eigen::Isometry3d::Identity();
  X_CW.linear() = R_CW;
  X_CW.translation() = t_CW;
  return X_CW.inverse();
}

double RmsReprojection(const CameraModel& camera, const std::vector<cv::Point3d>& object,
                       const std::vector<cv::Point2d>& image) {
  double sum = 0;
  for (size_t i = 0; i < object.size(); ++i) {
    const std::optional<Eigen::Vector2d> uv = camera.Project(Eigen::Vector3d(object[i].x, object[i].y, object[i].z));
    if (!uv) return std::numeric_limits<double>::infinity();
    sum += (*uv - Eigen::Vector2d(image[i].x, image[i].y)).squaredNorm();
  }
  return std::sqrt(sum / static_cast<double>(object.size()));
}

// Detects the markers in `image` and pairs each surveyed one seen once with
// its image corners: `object` (m, world) and `pixels` (px) in step, `seen`
// their ids.
void FindSurveyedCorners(const Image& image, const CameraModel& installed,
                         const std::vector<CalibrationMarker>& markers, std::vector<cv::Point3d>* object,
                         std::vector<cv::Point2d>* pixels, std::vector<int>* seen) {
  cv::Mat rgb(image.height, image.width, CV_8UC3, const_cast<std::uint8_t*>(image.rgb.data()));
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  cv::Ptr<cv::aruco::DetectorParameters> params = cv::aruco::DetectorParameters::create();
  // Sub-pixel corners in a 3 px window: a marker's cell is about 5 px here,
  // and the default 5 px window reaches the bits next to each corner (which
  // biased corners by up to a pixel on rendered markers; contour fitting did
  // worse on a few).
  params->cornerRefinementMethod = cv::aruco::CORNER_REFINE_SUBPIX;
  params->cornerRefinementWinSize = 3;
  std::vector<std::vector<cv::Point2f>> corners;
  std::vector<int> ids;
  cv::aruco::detectMarkers(grey, Dictionary(), corners, ids, params);

  for (const CalibrationMarker& marker : markers) {
    const auto it = std::find(ids.begin(), ids.end(), marker.id);
    if (it == ids.end() || std::count(ids.begin(), ids.end(), marker.id) != 1) continue;
    const std::vector<cv::Point2f>& found = corners[static_cast<size_t>(it - ids.begin())];
    std::array<Eigen::Vector3d, 4> ordered;
    if (found.size() != 4 || !MatchCorners(found, marker, installed, &ordered)) continue;
    seen->push_back(marker.id);
    for (int k = 0; k < 4; ++k) {
      object->emplace_back(ordered[k].x(), ordered[k].y(), ordered[k].z());
      pixels->emplace_back(found[k].x, found[k].y);
    }
  }
}

}  // namespace

bool MarkerCalibrationOptions::IsValid(std::string* error) const {
  std::string message;
  if (min_markers < 1 || min_markers > 50) message = Format("min_markers = %g must be in [1, 50]", min_markers);
  else if (!(max_rms_px > 0)) message = Format("max_rms_px = %g must be positive", max_rms_px);
  else if (!(max_moved_m > 0) || !(max_turned_rad > 0)) message = "max_moved_m and max_turned_rad must be positive";
  if (message.empty()) return true;
  if (error != nullptr) *error = "marker calibration: " + message;
  return false;
}

MarkerCalibration CalibrateAgainstMarkers(const Image& image, const CameraModel& installed,
                                          const std::vector<CalibrationMarker>& markers,
                                          const MarkerCalibrationOptions& options) {
  MarkerCalibration out;
  out.camera = installed;
  std::string error;
  if (!options.IsValid(&error) || !installed.IsValid(&error)) {
    out.message = error;
    return out;
  }
  if (image.empty() || image.rgb.size() != 3u * image.width * image.height) {
    out.message = "marker calibration: the image is empty or its size does not match its pixels";
    return out;
  }
  std::vector<cv::Point3d> object;
  std::vector<cv::Point2d> pixels;
  FindSurveyedCorners(image, installed, markers, &object, &pixels, &out.seen);
  if (static_cast<int>(out.seen.size()) < options.min_markers) {
    out.message = Format("marker calibration: saw %g of the %g surveyed markers (needs %g); kept the installed camera",
                         static_cast<double>(out.seen.size()), static_cast<double>(markers.size()), options.min_markers);
    return out;
  }
  cv::Mat K, rvec, tvec;
  cv::eigen2cv(installed.K(), K);
  ToOpenCv(installed.X_WC, &rvec, &tvec);
  if (!cv::solvePnP(object, pixels, K, cv::noArray(), rvec, tvec, true, cv::SOLVEPNP_ITERATIVE)) {
    out.message = "marker calibration: solvePnP failed; kept the installed camera";
    return out;
  }
  CameraModel refined = installed;
  refined.X_WC = FromOpenCv(rvec, tvec);
  out.rms_px = RmsReprojection(refined, object, pixels);
  out.moved_m = (refined.X_WC.translation() - installed.X_WC.translation()).norm();
  out.turned_rad = Eigen::AngleAxisd(refined.X_WC.linear() * installed.X_WC.linear().transpose()).angle();
  const std::string fit = Format("%g markers, corners RMS %.2f px: moved %.1f mm, turned %.2f deg",
                                 static_cast<double>(out.seen.size()), out.rms_px, 1000 * out.moved_m,
                                 out.turned_rad * 180 / M_PI);
  if (!(out.rms_px <= options.max_rms_px) || !(out.moved_m <= options.max_moved_m) ||
      !(out.turned_rad <= options.max_turned_rad) || !refined.IsValid(nullptr)) {
    out.message = "marker calibration refused (" + fit + Format("; allowed RMS %.2f px, %.0f mm, %.2f deg)",
                                                                 options.max_rms_px, 1000 * options.max_moved_m,
                                                                 options.max_turned_rad * 180 / M_PI) +
                  "; kept the installed camera";
    return out;
  }
  out.camera = refined;
  out.ok = true;
  out.message = "self-calibrated against " + fit;
  return out;
}

std::vector<unsigned char> MarkerTexture(int id) {
  const int side = static_cast<int>(std::lround(kMarkerSideFraction * kMarkerTexturePx));
  cv::Mat marker;
  cv::aruco::drawMarker(Dictionary(), id, side, marker, 1);
  cv::Mat texture(kMarkerTexturePx, kMarkerTexturePx, CV_8U, cv::Scalar(255));
  const int offset = (kMarkerTexturePx - side) / 2;
  marker.copyTo(texture(cv::Rect(offset, offset, side, side)));
  return std::vector<unsigned char>(texture.begin<unsigned char>(), texture.end<unsigned char>());
}

}  // namespace spatula::vision
