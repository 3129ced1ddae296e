#pragma once

#include <string>

#include "trials/flip_trial.h"
#include "vision/sensor_noise.h"

namespace spatula::trials {

/// The camera in the loop: renders the overhead camera of the true world
/// (where it truly is), adds the sensor's `noise`, and detects the burger
/// with the calibrated camera (the believed world's) and the believed grill
/// height and burger thickness; returns its bottom centre (x-y from the
/// image, z from the believed grill height). Writes overhead.png (the noisy
/// image the detector saw) and detection.png to `frames_dir` unless it is
/// empty.
BurgerLocator MakeCameraLocator(const std::string& frames_dir, const vision::SensorNoise& noise = {});

}  // namespace spatula::trials
