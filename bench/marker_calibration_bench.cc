// marker_calibration_bench [ROUNDS]: what the overhead camera's
// self-calibration against the markers (trials::CalibrateOverhead) costs a
// look, against what the look costs without it: rendering the overhead
// camera and finding the patty (vision::DetectBurgers), measured in the same
// run, interleaved round by round. Prints the medians of both, of the
// calibration alone, and the ratio. Figures, not a test.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "common/stats.h"
#include "sim/kitchen.h"
#include "sim/model_loader.h"
#include "sim/renderer.h"
#include "sim/track_and_judge.h"
#include "trials/camera_locator.h"
#include "vision/burger_detector.h"

namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

}  // namespace

int main(int argc, char** argv) {
  using namespace spatula;
  const int rounds = argc > 1 ? std::max(1, std::atoi(argv[1])) : 50;
  std::string error;
  sim::ModelPtr model = sim::LoadModelFromFile(sim::ResolveRepoPath(sim::kDefaultModelPath), &error);
  sim::KitchenLayout layout;
  if (!model || !sim::ResolveKitchenLayout(model.get(), sim::kDefaultModelPath, &layout, &error)) {
    std::fprintf(stderr, "marker_calibration_bench: %s\n", error.c_str());
    return 1;
  }
  sim::DataPtr data = sim::MakeData(model.get());
  mj_resetDataKeyframe(model.get(), data.get(), layout.home_key_id);
  sim::PlaceBurgerFlat(model.get(), data.get(), layout, Eigen::Vector3d(0.7, -0.2, layout.grill_height_m),
                       sim::BurgerFromModel(model.get()).thickness_m);
  mj_forward(model.get(), data.get());
  sim::RendererResult made = sim::Renderer::Create(model.get());
  if (!made.renderer) {
    std::fprintf(stderr, "marker_calibration_bench: %s\n", made.message.c_str());
    return 1;
  }
  const vision::DetectorOptions detector =
      trials::GrillDetectorOptions(layout, sim::BurgerFromModel(model.get()).thickness_m);
  std::vector<double> look_s, calibration_s;
  int calibrated = 0;
  for (int r = 0; r < rounds; ++r) {
    const Clock::time_point t0 = Clock::now();
    sim::RenderResult frame = made.renderer->Render(model.get(), data.get(), sim::kOverheadCameraName);
    const vision::DetectionResult found = vision::DetectBurgers(frame.image, frame.camera, detector);
    const Clock::time_point t1 = Clock::now();
    const vision::MarkerCalibration c = trials::CalibrateOverhead(frame.image, frame.camera, model.get());
    const Clock::time_point t2 = Clock::now();
    if (found.burgers.size() != 1) std::fprintf(stderr, "round %d: %s\n", r, found.message.c_str());
    calibrated += c.ok;
    look_s.push_back(Seconds(t0, t1));
    calibration_s.push_back(Seconds(t1, t2));
  }
  const double look = Quantile(look_s, 0.5), calibration = Quantile(calibration_s, 0.5);
  std::printf("%d rounds (640 x 480 overhead frame)\n", rounds);
  std::printf("render + detect, median      %8.2f ms\n", 1e3 * look);
  std::printf("self-calibration, median     %8.2f ms (%d of %d took)\n", 1e3 * calibration, calibrated, rounds);
  std::printf("calibration / look           %8.3f\n", calibration / look);
  return 0;
}
