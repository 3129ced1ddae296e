#pragma once

#include <vector>

#include <Eigen/Core>

#include "vision/burger_detector.h"
#include "vision/camera_model.h"
#include "vision/image.h"

namespace spatula::vision {

/// A copy of `image` (RGB, rows top-down) with `detections` drawn on it, for
/// debugging PNGs: each detection's fitted top-face circle (projected through
/// `camera`, so an ellipse on an oblique view) in cyan, its centre as a cross
/// and its world position "x, y, z" in m; then each of `truths_W` (true
/// top-face centres, m, world; may be empty) as a small green circle, so that
/// a detection sits on its truth; and the detector's first message line at
/// the top.
Image OverlayDetections(const Image& image, const CameraModel& camera,
                        const DetectionResult& detections,
                        const std::vector<Eigen::Vector3d>& truths_W = {});

}  // namespace spatula::vision
