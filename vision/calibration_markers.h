#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "vision/camera_model.h"
#include "vision/image.h"

namespace spatula::vision {

/// Self-calibration of the fixed overhead camera against fiducial markers.
/// A camera calibrated once at installation is knocked and warmed through a
/// kitchen's day (about 4 mm and 0.4 degrees one sigma), which puts a patty
/// a centimetre or two off on the grill. The cell carries a few printed
/// ArUco markers (OpenCV's DICT_4X4_50) flat on the counter around the
/// grill, at surveyed positions; every look detects them (OpenCV's aruco,
/// corners refined to a fraction of a pixel) and re-solves the camera's
/// pose from their corners (cv::solvePnP from the installed pose), keeping
/// the installed intrinsics. The pose is refused, and the installed one
/// kept, if too few markers are seen or the corners do not fit.

/// A marker's texture is the marker (its black border's outer edge) on a
/// white quiet zone: the marker is this fraction of the texture's side,
/// which the geom's top face carries whole.
inline constexpr double kMarkerSideFraction = 0.75;
/// The texture's side, px.
inline constexpr int kMarkerTexturePx = 80;

/// One marker as surveyed: its id and the world corners of its black
/// square (m), in order around it (either way round).
struct CalibrationMarker {
  int id = 0;
  std::array<Eigen::Vector3d, 4> corners_W;
};

struct MarkerCalibrationOptions {
  /// Markers needed; each gives four corners.
  int min_markers = 2;
  /// Refuse the pose if the corners' RMS reprojection error exceeds this, px.
  double max_rms_px = 2.0;
  /// Refuse a correction larger than this: not a knock, a moved camera.
  double max_moved_m = 0.05;
  double max_turned_rad = 0.05;
  bool IsValid(std::string* error) const;
};

/// The outcome of CalibrateAgainstMarkers.
struct MarkerCalibration {
  bool ok = false;          ///< the refined camera is in `camera`
  CameraModel camera;       ///< refined if ok, else the installed one
  std::vector<int> seen;    ///< ids of the surveyed markers found
  double rms_px = 0;        ///< of the corners after the fit
  double moved_m = 0;       ///< |change of the camera's position|, m
  double turned_rad = 0;    ///< angle of the change of its rotation, rad
  std::string message;
};

/// Refines `installed` from the surveyed `markers` seen in `image`. Never
/// throws; without enough markers or a good fit, returns ok = false with
/// the installed camera and why.
MarkerCalibration CalibrateAgainstMarkers(const Image& image, const CameraModel& installed,
                                          const std::vector<CalibrationMarker>& markers,
                                          const MarkerCalibrationOptions& options);

/// The texture of marker `id` (kMarkerTexturePx square, grey, rows top-down,
/// the marker centred on white): what sim/models/marker_<id>.png holds.
std::vector<unsigned char> MarkerTexture(int id);

}  // namespace spatula::vision
