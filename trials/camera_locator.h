#pragma once

#include <string>

#include "trials/flip_trial.h"

namespace spatula::trials {

/// The camera in the loop: renders the overhead camera, detects the burger
/// and returns its bottom centre (x-y from the image, z from the believed
/// grill height); writes overhead.png and detection.png to `frames_dir`
/// unless it is empty.
BurgerLocator MakeCameraLocator(const std::string& frames_dir);

}  // namespace spatula::trials
