#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace spatula::vision {

/// A rendered or captured camera image: 8-bit RGB, rows top-down (row 0 is the
/// top of the picture, as a person sees it and as OpenCV stores it), plus an
/// optional depth map. Plain data, no OpenCV or MuJoCo types, so that sim/
/// can produce it and vision/ consume it.
struct Image {
  int width = 0;   ///< px
  int height = 0;  ///< px
  /// Colour, size 3 * width * height, row-major, interleaved R, G, B.
  std::vector<std::uint8_t> rgb;
  /// Depth per pixel, size width * height (row-major, rows top-down) or empty:
  /// distance from the camera's centre along its optical axis (the z of the
  /// camera frame C of CameraModel, not the Euclidean range), m. Pixels that
  /// see nothing hold the far clipping distance.
  std::vector<float> depth_m;

  bool empty() const { return width <= 0 || height <= 0 || rgb.empty(); }
  bool has_depth() const {
    return !depth_m.empty() &&
           depth_m.size() == static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  }
  /// Pointer to the R, G, B bytes of pixel column `u`, row `v` (0-based).
  const std::uint8_t* pixel(int u, int v) const {
    return rgb.data() + 3 * (static_cast<std::size_t>(v) * width + u);
  }
  /// Depth of pixel column `u`, row `v`, m; requires has_depth().
  float depth(int u, int v) const { return depth_m[static_cast<std::size_t>(v) * width + u]; }
};

}  // namespace spatula::vision
