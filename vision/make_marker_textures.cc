// Writes the calibration markers' textures, sim/models/marker_<id>.png, from
// vision::MarkerTexture (the committed files are its output):
//
//   build/release/vision/make_marker_textures sim/models 0 1 2 3
#include <cstdio>
#include <cstdlib>
#include <string>

#include <opencv2/imgcodecs.hpp>

#include "vision/calibration_markers.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s DIR ID...\n", argv[0]);
    return 2;
  }
  for (int i = 2; i < argc; ++i) {
    char* end = nullptr;
    const long id = std::strtol(argv[i], &end, 10);
    if (end == argv[i] || *end != '\0' || id < 0 || id >= 50) {
      std::fprintf(stderr, "marker id '%s' must be an integer in [0, 49]\n", argv[i]);
      return 2;
    }
    std::vector<unsigned char> pixels = spatula::vision::MarkerTexture(static_cast<int>(id));
    const cv::Mat image(spatula::vision::kMarkerTexturePx, spatula::vision::kMarkerTexturePx, CV_8U, pixels.data());
    const std::string path = std::string(argv[1]) + "/marker_" + std::to_string(id) + ".png";
    if (!cv::imwrite(path, image)) {
      std::fprintf(stderr, "cannot write %s\n", path.c_str());
      return 1;
    }
    std::printf("wrote %s\n", path.c_str());
  }
  return 0;
}
