#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/proportion.h"
#include "trials/realism.h"

namespace spatula::trials {

/// Seeds the detector was tuned on (its thresholds were chosen looking at
/// these draws' images): realism seeds 1-200 (spatula detect --realism
/// industrial --seed N) and benchmark runs of 100 images from 1000000 and
/// from 2000000. Never the benchmark's.
inline constexpr uint64_t kVisionTuningSeedLo = 1, kVisionTuningSeedHi = 200;
inline constexpr uint64_t kVisionTuningRunSeeds[] = {1000000, 2000000};
inline constexpr uint64_t kVisionTuningRunImages = 100;
/// Where the benchmark's seeds start by default: clear of the tuning seeds.
inline constexpr uint64_t kVisionBenchFirstSeed = 5000000;

/// Options of RunVisionBench.
struct VisionBenchOptions {
  std::string model_path;      ///< the kitchen MJCF
  int images = 1000;           ///< how many to render
  uint64_t first_seed = kVisionBenchFirstSeed;  ///< image k uses seed first_seed + k
  /// What each image's scene, camera and patty are drawn from: the lights,
  /// the patty's shades and thickness, the camera's exposure and its
  /// calibration error (the detector keeps the calibrated pose).
  RealismProfile profile = IndustrialProfile();
  /// Read noise, one sigma, uniform in [0, this] grey levels: the profile's
  /// fixed value and beyond.
  double max_noise_grey = 10;
  /// Shares of the images: an empty grill, and a patty partly under the
  /// blade (the rest: a patty in the open); half the patties seared side up.
  double empty_fraction = 0.1;
  double occluded_fraction = 0.15;
  /// A detection within this of the true centre finds it, m.
  double found_within_m = 0.005;
  /// A detection farther than this from every patty is a false one, m.
  double false_beyond_m = 0.03;
  /// Also keep one record per image (RunVisionBench's `records`).
  bool keep_records = false;

  bool IsValid(std::string* error) const;
};

/// One rendered image of the benchmark.
struct VisionBenchRecord {
  uint64_t seed = 0;
  std::string kind;             ///< "open", "occluded" or "empty"
  bool seared_up = false;
  int detections = 0;           ///< patties the detector reported
  int false_detections = 0;     ///< of them, farther than false_beyond_m from the patty
  double error_m = -1;          ///< the nearest detection's distance, x-y, m; -1 none
  /// The same with the camera's true pose: the detector's own error,
  /// without the calibration's.
  double error_true_camera_m = -1;
  /// The same with the camera as installed, not refined against the markers.
  double error_installed_camera_m = -1;
  bool self_calibrated = false;  ///< the self-calibration against the markers took
  bool face_right = false;      ///< the nearest detection told the face up right
  double saturation = -1;       ///< the nearest detection's face saturation (-1: none)
  std::string message;          ///< the detector's
};

/// The outcome of RunVisionBench.
struct VisionBenchResult {
  bool ok = false;
  std::string message;          ///< why not, if not ok
  int images = 0, patty_images = 0, empty_images = 0, occluded_images = 0;
  Proportion detected;          ///< patty images with a detection within found_within_m
  Proportion detected_open, detected_occluded;
  /// With the camera's true pose: the detector's own rate, without the
  /// calibration's error.
  Proportion detected_true_camera;
  /// With the camera as installed (no self-calibration against the markers).
  Proportion detected_installed_camera;
  int self_calibrated = 0;      ///< images whose self-calibration took
  Proportion face_right;        ///< of the detected, the face up told right
  int false_detections = 0;     ///< over all images
  int false_on_empty = 0;       ///< on the empty-grill images
  /// Position error of the nearest detection (within false_beyond_m), m:
  /// 50th, 90th, 99th percentile and max; with the calibrated camera, and
  /// with the true camera (the detector's own).
  double error_p50_m = 0, error_p90_m = 0, error_p99_m = 0, error_max_m = 0;
  double true_camera_p50_m = 0, true_camera_p90_m = 0, true_camera_p99_m = 0, true_camera_max_m = 0;
  double installed_camera_p50_m = 0, installed_camera_p90_m = 0, installed_camera_p99_m = 0,
         installed_camera_max_m = 0;
  double seconds = 0;           ///< wall time
  std::vector<VisionBenchRecord> records;  ///< if keep_records
};

/// Renders `options.images` overhead images of the kitchen drawn across
/// the envelope and runs the detector on each with the robot's nominal
/// knowledge only (the calibrated camera refined against the markers it
/// sees, the nominal patty, the grill).
VisionBenchResult RunVisionBench(const VisionBenchOptions& options);

/// The result as JSON (every figure, the options, the records if kept).
nlohmann::json VisionBenchToJson(const VisionBenchOptions& options, const VisionBenchResult& result);

}  // namespace spatula::trials
