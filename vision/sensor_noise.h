#pragma once

#include <cstdint>
#include <string>

#include "vision/image.h"

namespace spatula::vision {

/// What a real camera adds to the ideal picture: an exposure that differs
/// from shot to shot (a gain on every channel) and white read noise per
/// pixel and channel. Off by default.
struct SensorNoise {
  double exposure_gain = 1.0;  ///< multiplies every channel's value (1: as rendered)
  double noise_grey = 0.0;     ///< one sigma of the added noise, grey levels of 255
  uint64_t seed = 1;           ///< of the noise pattern
  bool IsValid(std::string* error) const;
};

/// Applies `noise` to the colour of `image` in place, rounding and clamping
/// each value to [0, 255]; the depth map is left alone. Deterministic in the
/// seed.
void ApplySensorNoise(const SensorNoise& noise, Image* image);

}  // namespace spatula::vision
