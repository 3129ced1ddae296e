#include "vision/sensor_noise.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/random.h"

namespace spatula::vision {

bool SensorNoise::IsValid(std::string* error) const {
  std::ostringstream msg;
  if (!(exposure_gain >= 0.25 && exposure_gain <= 4)) {
    msg << "exposure_gain = " << exposure_gain << " must be in [0.25, 4]";
  } else if (!(noise_grey >= 0 && noise_grey <= 50)) {
    msg << "noise_grey = " << noise_grey << " grey levels must be in [0, 50]";
  }
  if (error) *error = msg.str();
  return msg.str().empty();
}

void ApplySensorNoise(const SensorNoise& noise, Image* image) {
  if (noise.exposure_gain == 1.0 && noise.noise_grey == 0.0) return;
  RandomStream random(MixSeed(noise.seed));
  for (std::uint8_t& value : image->rgb) {
    double v = noise.exposure_gain * value;
    if (noise.noise_grey > 0) v += noise.noise_grey * random.Normal();
    value = static_cast<std::uint8_t>(std::clamp(std::round(v), 0.0, 255.0));
  }
}

}  // namespace spatula::vision
