#pragma once

#include <string>

#include "sim/kitchen.h"
#include "trials/flip_trial.h"
#include "vision/burger_detector.h"
#include "vision/calibration_markers.h"
#include "vision/camera_model.h"
#include "vision/image.h"
#include "vision/sensor_noise.h"

namespace spatula::sim {
class Renderer;
}

namespace spatula::trials {

/// One look of the overhead camera.
struct OverheadLook {
  bool ok = false;              ///< rendered and detected (found may be empty)
  std::string message;          ///< why not, or the detector's message
  vision::Image image;          ///< the noisy frame the detector saw
  vision::CameraModel camera;   ///< the camera it was read with: self-calibrated if that took
  vision::MarkerCalibration calibration;  ///< the self-calibration against the markers
  vision::DetectionResult found;
};

/// The calibration markers of `model` as surveyed: its geoms named
/// marker_<id> (sim/models/kitchen.xml), each the black square of
/// vision::kMarkerSideFraction of its top face. Empty if it has none.
std::vector<vision::CalibrationMarker> SurveyedMarkers(const mjModel* model);

/// `installed` (the camera as calibrated) refined against the markers of
/// `believed` seen in `image` (vision/calibration_markers.h).
vision::MarkerCalibration CalibrateOverhead(const vision::Image& image, const vision::CameraModel& installed,
                                            const mjModel* believed);

/// Renders the overhead camera of the true world (`truth`, `truth_data`:
/// where it truly is, lit and coloured as drawn) with `renderer` (made for
/// `truth`), adds the sensor's `noise`, and finds the patties with what the
/// robot believes alone: the calibrated camera (the `believed` world's),
/// refined against the markers it sees (unless `self_calibrate` is false),
/// its grill's top face (`believed_layout`; the region to look in) and a patty
/// of `burger_thickness_m` lying on it.
OverheadLook LookFromAbove(sim::Renderer* renderer, const mjModel* truth, mjData* truth_data, const mjModel* believed,
                           const sim::KitchenLayout& believed_layout, double burger_thickness_m,
                           const vision::SensorNoise& noise, bool self_calibrate = true);
/// The detector's options for a patty of `burger_thickness_m` on the grill
/// of `layout` (its top face, 2 cm beyond each edge, the region to look in).
vision::DetectorOptions GrillDetectorOptions(const sim::KitchenLayout& layout, double burger_thickness_m);

/// The camera in the loop: renders the overhead camera of the true world
/// (where it truly is), adds the sensor's `noise`, and detects the burger
/// with the calibrated camera (the believed world's) and the believed grill
/// height and burger thickness; returns its bottom centre (x-y from the
/// image, z from the believed grill height). Writes overhead.png (the noisy
/// image the detector saw) and detection.png to `frames_dir` unless it is
/// empty.
/// `self_calibrate` false: the camera keeps its installed calibration (a
/// cell without markers, or to measure what they do).
BurgerLocator MakeCameraLocator(const std::string& frames_dir, const vision::SensorNoise& noise = {},
                                bool self_calibrate = true);

}  // namespace spatula::trials
