#include "vision/sensor_noise.h"

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace spatula::vision {
namespace {

using ::testing::HasSubstr;

Image Grey(int width, int height, std::uint8_t value) {
  Image image;
  image.width = width;
  image.height = height;
  image.rgb.assign(3 * static_cast<size_t>(width) * height, value);
  return image;
}

TEST(SensorNoiseTest, OffByDefaultLeavesTheImageAlone) {
  Image image = Grey(8, 8, 100);
  ApplySensorNoise(SensorNoise{}, &image);
  for (std::uint8_t v : image.rgb) EXPECT_EQ(v, 100);
}

TEST(SensorNoiseTest, ExposureScalesAndClamps) {
  SensorNoise noise;
  noise.exposure_gain = 1.15;
  Image image = Grey(4, 4, 100);
  ApplySensorNoise(noise, &image);
  EXPECT_EQ(image.rgb[0], 115);
  Image bright = Grey(4, 4, 240);
  ApplySensorNoise(noise, &bright);
  EXPECT_EQ(bright.rgb[0], 255);
}

TEST(SensorNoiseTest, NoiseHasItsSigmaAndIsFixedByTheSeed) {
  SensorNoise noise;
  noise.noise_grey = 2.0;
  noise.seed = 11;
  Image a = Grey(100, 100, 128), b = Grey(100, 100, 128);
  ApplySensorNoise(noise, &a);
  ApplySensorNoise(noise, &b);
  EXPECT_EQ(a.rgb, b.rgb);
  double sum = 0, sum_sq = 0;
  for (std::uint8_t v : a.rgb) {
    sum += v - 128.0;
    sum_sq += (v - 128.0) * (v - 128.0);
  }
  const double n = static_cast<double>(a.rgb.size());
  const double mean = sum / n, sigma = std::sqrt(sum_sq / n - mean * mean);
  // 30000 samples; rounding to whole grey levels adds 1/12 to the variance.
  EXPECT_NEAR(sigma, std::sqrt(4.0 + 1.0 / 12), 0.05);
  EXPECT_NEAR(mean, 0.0, 0.05);
  noise.seed = 12;
  Image c = Grey(100, 100, 128);
  ApplySensorNoise(noise, &c);
  EXPECT_NE(a.rgb, c.rgb);
}

TEST(SensorNoiseTest, BadSettingsAreRejectedWithTheValue) {
  SensorNoise noise;
  std::string error;
  noise.exposure_gain = 0;
  EXPECT_FALSE(noise.IsValid(&error));
  EXPECT_THAT(error, HasSubstr("exposure_gain = 0 must be in [0.25, 4]"));
}

}  // namespace
}  // namespace spatula::vision
